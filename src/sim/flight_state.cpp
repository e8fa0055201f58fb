#include "flight_state.h"

#include <algorithm>
#include <cmath>

#include "aero_forces.h"
#include "ode_world.h"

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
    : dt_(model.species.time_step_s) {
  total_steps_ = std::max(0, options.step_count(dt_));
  dof_angles_.assign(model.dofs.size(), 0.0);
  dof_torques_.assign(model.dofs.size(), 0.0);
  aero_forces_.assign(model.bodies.size(), Vec3::Zero());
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

StepSample step_flight(const CreatureModel& model, const SimOptions& options, FlightState& s) {
  StepSample sample;
  sample.time = s.time();
  if (s.ended_) return sample;
  OdeWorld& ode = *s.ode_;
  const double dt = s.dt_;
  const double phase = s.time() / model.genome.cycle_period;

  // Controllers, eq. (1): the motor's desired velocity is proportional to the angle error.
  for (std::size_t i = 0; i < model.dofs.size(); ++i) {
    const DofModel& dof = model.dofs[i];
    const double target =
        dof.limits.clamp(model.species.joint_range_rad * dof.controller.value(phase));
    if (options.motors) {
      ode.set_motor(dof, model.species.motor_gain_per_s * (target - s.dof_angles_[i]),
                    model.motor_max_torque);
    } else {
      ode.set_motor(dof, 0.0, 0.0);
    }
  }

  // Aerodynamics, SPEC section 6, from the state read after the last step.
  bool ok = true;
  std::fill(s.forces_.begin(), s.forces_.end(), Vec3::Zero());
  std::fill(s.torques_.begin(), s.torques_.end(), Vec3::Zero());
  std::fill(s.aero_forces_.begin(), s.aero_forces_.end(), Vec3::Zero());
  const BodyKinematics& body = s.bodies_[0];
  if (options.aerodynamics) {
    for (const MembraneModel& m : model.membranes) {
      std::array<Vec3, 3> v;
      for (int k = 0; k < 3; ++k) v[k] = s.point(m.vertices[k]);
      const BodyKinematics& owner = s.bodies_[m.owner];
      s.aero_forces_[m.owner] +=
          triangle_force(owner, v, owner.rotation.col(0), -1.0, model.patches, model.wing_curves,
                         options.wind, s.forces_[m.owner], s.torques_[m.owner], ok);
    }
    const Vec3 forward = body.rotation.col(0);
    if (model.tail.present) {
      std::array<Vec3, 3> v;
      for (int k = 0; k < 3; ++k) v[k] = body.point(model.tail.vertices[k]);
      s.aero_forces_[0] +=
          triangle_force(body, v, forward, model.tail.area, model.patches, model.tail_curves,
                         options.wind, s.forces_[0], s.torques_[0], ok);
    }
    const Vec3 drag = body_drag(body.velocity - options.wind, forward, model.genome.body_radius(),
                                model.genome.body_length);
    ok = ok && usable(drag);
    s.forces_[0] += drag;
    s.aero_forces_[0] += drag;
  }

  // Disturbances on the central body.
  for (const Impulse& imp : options.impulses) {
    if (s.step_ < imp.start_step || s.step_ >= imp.start_step + imp.steps) continue;
    const Vec3 value = imp.body_frame ? Vec3(body.rotation * imp.value) : imp.value;
    ok = ok && usable(value);
    (imp.kind == Impulse::Kind::kTorque ? s.torques_[0] : s.forces_[0]) += value;
  }

  if (!ok) {
    s.ended_ = true;
    s.end_reason_ = EndReason::kNonviable;
    s.end_detail_ = "a force became non-finite or too large in step " + std::to_string(s.step_ + 1);
    return sample;
  }
  for (int i = 0; i < ode.body_count(); ++i) {
    ode.add_force(i, s.forces_[i]);
    ode.add_torque(i, s.torques_[i]);
  }

  const Vec3 previous_velocity = s.com_velocity_;
  const Vec3 previous_omega = s.body_omega_;
  try {
    ode.step(dt);
  } catch (const OdeFailure& e) {
    // The world is in an unknown state: drop it, keep the last good observations.
    s.ended_ = true;
    s.end_reason_ = EndReason::kNonviable;
    s.end_detail_ = std::string(e.what()) + " in step " + std::to_string(s.step_ + 1);
    s.ode_.reset();
    return sample;
  }
  s.step_ += 1;
  s.read_bodies();
  sample.time = s.time();

  // The end conditions of SPEC section 7, before anything reads a broken state.
  double fastest = 0.0;
  bool finite = true;
  for (const BodyKinematics& b : s.bodies_) {
    finite = finite && b.position.allFinite() && b.orientation.coeffs().allFinite() &&
             b.velocity.allFinite() && b.angular_velocity.allFinite();
    fastest = std::max(fastest, b.velocity.squaredNorm());
  }
  if (!finite) {
    s.ended_ = true;
    s.end_reason_ = EndReason::kNonviable;
    s.end_detail_ = "the state became non-finite at step " + std::to_string(s.step_);
    return sample;
  }
  if (fastest > options.max_speed * options.max_speed) {
    s.ended_ = true;
    s.end_reason_ = EndReason::kNonviable;
    s.end_detail_ = "a body exceeded " + format_number(options.max_speed) + " m/s at step " +
                    std::to_string(s.step_);
  }

  for (std::size_t i = 0; i < model.dofs.size(); ++i) {
    s.dof_angles_[i] = ode.dof_angle(model.dofs[i]);
    s.dof_torques_[i] = ode.dof_torque(model.dofs[i]);
    sample.torque_sum += std::abs(s.dof_torques_[i]);
  }
  s.update_observations();
  const BodyKinematics& after = s.bodies_[0];
  s.body_omega_ = after.angular_velocity;
  sample.forward_speed = s.com_velocity_.x();
  sample.vertical_acceleration = (s.com_velocity_.z() - previous_velocity.z()) / dt;
  sample.angular_acceleration = (s.body_omega_ - previous_omega).norm() / dt;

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
      s.ended_ = true;
      s.end_reason_ = EndReason::kCrashed;
      s.end_detail_ = "reached the ground at step " + std::to_string(s.step_);
    } else if (s.step_ >= s.total_steps_) {
      s.ended_ = true;
    }
  }
  return sample;
}

}  // namespace flyer
