#include "sim/flight_state.h"

#include <algorithm>
#include <cmath>

#include "model/substeps.h"
#include "sim/aero_forces.h"
#include "sim/ode_world.h"

namespace flyer {
namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "; ") + l;
  return out;
}

// ODE aborts the process on non-finite or absurd forces, so every force is checked first.
constexpr double kLargestForce = 1e15;  // N or N m

bool usable(const Vec3& f) {
  // A NaN fails the comparison, an infinity too: no separate finiteness test needed.
  return f.squaredNorm() < kLargestForce * kLargestForce;
}

// Patch forces of one flat triangle (v0, v1, v2 with (v1 - v0) x (v2 - v0) the upper normal)
// owned by `body`, whose chord axis is `forward` made perpendicular to the normal. Adds force
// and torque about the body's centre of mass to `force`, `torque`; returns the force.
// `area` < 0 takes the triangle's own area.
Vec3 triangle_force(const BodyKinematics& body, const std::array<Vec3, 3>& v, const Vec3& forward,
                    double area, const std::vector<PatchShape>& patches,
                    const LiftDragCurves& curves, const Vec3& wind, Vec3& force, Vec3& torque,
                    bool& ok) {
  const Vec3 cross = (v[1] - v[0]).cross(v[2] - v[0]);
  const double norm = cross.norm();
  if (!std::isfinite(norm)) ok = false;
  if (!(norm > 0.0)) return Vec3::Zero();
  const Vec3 n = cross / norm;
  Vec3 c = forward - forward.dot(n) * n;
  const double cn = c.norm();
  if (!(cn > 1e-9)) return Vec3::Zero();
  c /= cn;
  const Vec3 span = n.cross(c);
  if (area < 0.0) area = 0.5 * norm;
  Vec3 total = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  for (const PatchShape& p : patches) {
    const Vec3 centre = p.weights[0] * v[0] + p.weights[1] * v[1] + p.weights[2] * v[2];
    const Vec3 air = wind - body.point_velocity(centre);
    const PatchAero a = patch_force(air, n, c, span, area * p.area_fraction, curves);
    total += a.force;
    moment += (centre - body.position).cross(a.force);
  }
  ok = ok && usable(total) && usable(moment);
  force += total;
  torque += moment;
  return total;
}

}  // namespace

FlightState::FlightState(const CreatureModel& model, const SimOptions& options)
    : dt_(model.species.time_step_s),
      substeps_(resolve_substeps(model, options)),
      terms_(options.resolved_terms()) {
  total_steps_ = std::max(0, options.step_count(dt_));
  dof_angles_.assign(model.dofs.size(), 0.0);
  dof_torques_.assign(model.dofs.size(), 0.0);
  abs_torque_sum_.assign(model.dofs.size(), 0.0);
  aero_forces_.assign(model.bodies.size(), Vec3::Zero());
  substep_aero_.assign(model.bodies.size(), Vec3::Zero());
  for (const BodyModel& b : model.bodies) masses_.push_back(b.mass);
  if (!model.viable) {
    ended_ = true;
    end_reason_ = EndReason::kNonviable;
    end_detail_ = join(model.problems);
    return;
  }
  const double altitude = options.start_altitude.value_or(model.morphometrics.start_altitude_m);
  const double speed = options.start_speed.value_or(model.morphometrics.v_mp_m_s);
  if (!std::isfinite(altitude) || !std::isfinite(speed)) {
    ended_ = true;
    end_reason_ = EndReason::kNonviable;
    end_detail_ = "launch altitude or speed is not finite";
    return;
  }
  ode_ = std::make_unique<OdeWorld>(model, options, Vec3(0, 0, altitude), Vec3(speed, 0, 0));
  forces_.assign(model.bodies.size(), Vec3::Zero());
  torques_.assign(model.bodies.size(), Vec3::Zero());
  previous_forces_.assign(model.bodies.size(), Vec3::Zero());
  previous_torques_.assign(model.bodies.size(), Vec3::Zero());
  read_bodies();
  update_observations();
  body_omega_ = bodies_[0].angular_velocity;
  if (total_steps_ == 0) ended_ = true;
}

FlightState::~FlightState() = default;

void FlightState::read_bodies() {
  bodies_.resize(ode_->body_count());
  for (int i = 0; i < ode_->body_count(); ++i) bodies_[i] = ode_->kinematics(i);
}

void FlightState::update_observations() {
  Vec3 c = Vec3::Zero(), v = Vec3::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    c += masses_[i] * bodies_[i].position;
    v += masses_[i] * bodies_[i].velocity;
    total += masses_[i];
  }
  com_ = c / total;
  com_velocity_ = v / total;
}

void FlightState::blow_up(std::string detail) {
  blew_up_ = true;
  end(EndReason::kNonviable, std::move(detail));
}

void FlightState::end(EndReason reason, std::string detail) {
  ended_ = true;
  end_reason_ = reason;
  end_detail_ = std::move(detail);
}

// Sub-step k (0-based) of the recorded step step_ + 1: motors, forces, one ODE step of dt / n.
// Returns false when the flight ended as non-viable.
bool FlightState::substep(const CreatureModel& model, const SimOptions& options, int k) {
  OdeWorld& ode = *ode_;
  const double h = physics_dt();
  // k * h is exactly 0 for the first sub-step, so one sub-step is today's step bit for bit.
  const double phase = (time() + k * h) / model.genome.cycle_period;

  // Controllers, eq. (1): the motor's desired velocity is proportional to the angle error,
  // d(angle)/dt = g (target - angle). Euler (the first runs) commands g (target - angle) from
  // the step's start, an error of order g h that coarse steps turned into lift; exact (ours,
  // the default) commands the velocity that solves the servo over the step towards the
  // mid-step target, (1 - exp(-g h)) / h (target - angle), the same servo as h -> 0
  // (docs/RESULTS.md, "Why coarse steps fly").
  const double g = model.species.motor_gain_per_s;
  const bool exact = options.servo == Servo::kExact;
  const double servo_phase = exact ? phase + 0.5 * h / model.genome.cycle_period : phase;
  const double servo_rate = exact ? -std::expm1(-g * h) / h : g;
  if (k == 0 || !options.hold_motors) {
    for (std::size_t i = 0; i < model.dofs.size(); ++i) {
      const DofModel& dof = model.dofs[i];
      const double target =
          dof.limits.clamp(model.species.joint_range_rad * dof.controller.value(servo_phase));
      if (options.motors) {
        ode.set_motor(dof, servo_rate * (target - dof_angles_[i]), model.motor_max_torque);
      } else {
        ode.set_motor(dof, 0.0, 0.0);
      }
    }
  }

  // Aerodynamics, SPEC section 6, from the state read after the last sub-step. The explicit
  // step applies them as they are, a force lagging its step by h/2; the midpoint step
  // extrapolates each body's force and torque to mid-step from the last sub-step's (the
  // flight's first sub-step has none and applies its own).
  bool ok = true;
  const BodyKinematics& body = bodies_[0];
  if (k == 0 || !options.hold_aero) {
    compute_aero(model, options, ok);
    if (terms_.midstep_forces) {
      const bool first = !has_previous_forces_;
      for (std::size_t i = 0; i < forces_.size(); ++i) {
        const Vec3 f = forces_[i], t = torques_[i];
        if (!first) {
          forces_[i] = 1.5 * f - 0.5 * previous_forces_[i];
          torques_[i] = 1.5 * t - 0.5 * previous_torques_[i];
          substep_aero_[i] = forces_[i];
        }
        previous_forces_[i] = f;
        previous_torques_[i] = t;
      }
      has_previous_forces_ = true;
    }
  }
  for (std::size_t i = 0; i < aero_forces_.size(); ++i) {
    aero_forces_[i] = k == 0 ? substep_aero_[i] : Vec3(aero_forces_[i] + substep_aero_[i]);
  }

  // Disturbances on the central body, during every sub-step of their recorded steps.
  Vec3 impulse_force = Vec3::Zero(), impulse_torque = Vec3::Zero();
  for (const Impulse& imp : options.impulses) {
    if (step_ < imp.start_step || step_ >= imp.start_step + imp.steps) continue;
    const Vec3 value = imp.body_frame ? Vec3(body.rotation * imp.value) : imp.value;
    ok = ok && usable(value);
    (imp.kind == Impulse::Kind::kTorque ? impulse_torque : impulse_force) += value;
  }

  if (!ok) {
    blow_up("a force became non-finite or too large in step " + std::to_string(step_ + 1));
    return false;
  }
  for (int i = 0; i < ode.body_count(); ++i) {
    ode.add_force(i, i == 0 ? Vec3(forces_[0] + impulse_force) : forces_[i]);
    ode.add_torque(i, i == 0 ? Vec3(torques_[0] + impulse_torque) : torques_[i]);
  }

  try {
    ode.step(h);
  } catch (const OdeFailure& e) {
    // The world is in an unknown state: drop it, keep the last good observations.
    blow_up(std::string(e.what()) + " in step " + std::to_string(step_ + 1));
    ode_.reset();
    return false;
  }
  read_bodies();
  // The end conditions of SPEC section 7 that make a state unusable, after every sub-step.
  double fastest = 0.0;
  for (const BodyKinematics& b : bodies_) {
    if (!(b.position.allFinite() && b.orientation.coeffs().allFinite() && b.velocity.allFinite() &&
          b.angular_velocity.allFinite())) {
      step_ += 1;
      blow_up("the state became non-finite at step " + std::to_string(step_));
      return false;
    }
    fastest = std::max(fastest, b.velocity.squaredNorm());
  }
  if (fastest > options.max_speed * options.max_speed) {
    step_ += 1;
    blow_up("a body exceeded " + format_number(options.max_speed) + " m/s at step " +
            std::to_string(step_));
    return false;
  }
  for (std::size_t i = 0; i < model.dofs.size(); ++i) {
    dof_angles_[i] = ode.dof_angle(model.dofs[i]);
    const double torque = ode.dof_torque(model.dofs[i]);
    dof_torques_[i] = k == 0 ? torque : dof_torques_[i] + torque;
    abs_torque_sum_[i] = k == 0 ? std::abs(torque) : abs_torque_sum_[i] + std::abs(torque);
  }
  return true;
}

void FlightState::compute_aero(const CreatureModel& model, const SimOptions& options, bool& ok) {
  const BodyKinematics& body = bodies_[0];
  std::fill(forces_.begin(), forces_.end(), Vec3::Zero());
  std::fill(torques_.begin(), torques_.end(), Vec3::Zero());
  std::fill(substep_aero_.begin(), substep_aero_.end(), Vec3::Zero());
  if (!options.aerodynamics) return;
  for (const MembraneModel& m : model.membranes) {
    std::array<Vec3, 3> v;
    for (int j = 0; j < 3; ++j) v[j] = point(m.vertices[j]);
    const BodyKinematics& owner = bodies_[m.owner];
    substep_aero_[m.owner] +=
        triangle_force(owner, v, owner.rotation.col(0), -1.0, model.patches, model.wing_curves,
                       options.wind, forces_[m.owner], torques_[m.owner], ok);
  }
  const Vec3 forward = body.rotation.col(0);
  if (model.tail.present) {
    std::array<Vec3, 3> v;
    for (int j = 0; j < 3; ++j) v[j] = body.point(model.tail.vertices[j]);
    substep_aero_[0] +=
        triangle_force(body, v, forward, model.tail.area, model.patches, model.tail_curves,
                       options.wind, forces_[0], torques_[0], ok);
  }
  const Vec3 drag = body_drag(body.velocity - options.wind, forward, model.genome.body_radius(),
                              model.genome.body_length);
  ok = ok && usable(drag);
  forces_[0] += drag;
  substep_aero_[0] += drag;
}

StepSample step_flight(const CreatureModel& model, const SimOptions& options, FlightState& s) {
  StepSample sample;
  sample.time = s.time();
  if (s.ended_) return sample;
  const Vec3 previous_velocity = s.com_velocity_;
  const Vec3 previous_omega = s.body_omega_;
  const int n = s.substeps_;
  for (int k = 0; k < n; ++k) {
    if (!s.substep(model, options, k)) return sample;
  }
  s.step_ += 1;
  sample.time = s.time();
  if (n > 1) {
    // Means over the sub-steps: the impulse-equivalent force and torque of the recorded step.
    for (Vec3& f : s.aero_forces_) f /= n;
    for (double& t : s.dof_torques_) t /= n;
    for (double& t : s.abs_torque_sum_) t /= n;
  }

  for (double t : s.abs_torque_sum_) sample.torque_sum += t;
  s.update_observations();
  const BodyKinematics& after = s.bodies_[0];
  s.body_omega_ = after.angular_velocity;
  sample.forward_speed = s.com_velocity_.x();
  sample.vertical_acceleration = (s.com_velocity_.z() - previous_velocity.z()) / s.dt_;
  sample.angular_acceleration = (s.body_omega_ - previous_omega).norm() / s.dt_;

  // Clapping: a segment's end point on the other side of the body's plane of symmetry.
  const Vec3 left_axis = after.rotation.col(1);
  for (int i = 1; i < s.body_count(); ++i) {
    const BodyModel& b = model.bodies[i];
    const double l = left_axis.dot(s.bodies_[i].point(b.capsules[0].end) - after.position);
    if ((b.side == Side::kRight && l > 0.0) || (b.side == Side::kLeft && l < 0.0)) {
      sample.clapping = true;
    }
  }

  if (!s.ended_) {
    if (after.position.z() <= 0.0) {
      s.end(EndReason::kCrashed, "reached the ground at step " + std::to_string(s.step_));
    } else if (s.step_ >= s.total_steps_) {
      s.ended_ = true;
    }
  }
  return sample;
}

}  // namespace flyer
