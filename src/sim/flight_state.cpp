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

bool usable(const Vec3& f) { return f.allFinite() && f.norm() < kLargestForce; }

// Patch forces of one flat triangle (v0, v1, v2 with (v1 - v0) x (v2 - v0) the upper normal)
// owned by `body`, whose chord axis is `forward` made perpendicular to the normal.
Vec3 apply_triangle(OdeWorld& ode, int body, const std::array<Vec3, 3>& v, const Vec3& forward,
                    double area, const std::vector<PatchShape>& patches,
                    const LiftDragCurves& curves, const Vec3& wind, bool& ok) {
  const Vec3 cross = (v[1] - v[0]).cross(v[2] - v[0]);
  const double norm = cross.norm();
  if (!std::isfinite(norm)) ok = false;
  if (!(norm > 0.0)) return Vec3::Zero();
  const Vec3 n = cross / norm;
  Vec3 c = forward - forward.dot(n) * n;
  const double cn = c.norm();
  if (!(cn > 1e-9)) return Vec3::Zero();
  c /= cn;
  Vec3 total = Vec3::Zero();
  for (const PatchShape& p : patches) {
    const Vec3 centre = p.weights[0] * v[0] + p.weights[1] * v[1] + p.weights[2] * v[2];
    const Vec3 air = wind - ode.point_velocity(body, centre);
    const PatchAero a = patch_force(air, n, c, area * p.area_fraction, curves);
    if (!usable(a.force)) {
      ok = false;
      continue;
    }
    ode.add_force_at(body, a.force, centre);
    total += a.force;
  }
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
  update_observations();
  body_omega_ = ode_->angular_velocity(0);
  if (total_steps_ == 0) ended_ = true;
}

FlightState::~FlightState() = default;

int FlightState::body_count() const { return ode_ ? ode_->body_count() : 0; }
Pose FlightState::body_pose(int body) const { return ode_->pose(body); }
Vec3 FlightState::body_velocity(int body) const { return ode_->velocity(body); }
Vec3 FlightState::body_angular_velocity(int body) const { return ode_->angular_velocity(body); }

Vec3 FlightState::point(const BodyPoint& p) const {
  const Pose pose = ode_->pose(p.body);
  return pose.position + pose.orientation * p.local;
}

void FlightState::update_observations() {
  Vec3 c = Vec3::Zero(), v = Vec3::Zero();
  double total = 0.0;
  for (int i = 0; i < ode_->body_count(); ++i) {
    c += masses_[i] * ode_->pose(i).position;
    v += masses_[i] * ode_->velocity(i);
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
    const double angle = ode.dof_angle(dof);
    const double target =
        dof.limits.clamp(model.species.joint_range_rad * dof.controller.value(phase));
    if (options.motors) {
      ode.set_motor(dof, model.species.motor_gain_per_s * (target - angle),
                    model.motor_max_torque);
    } else {
      ode.set_motor(dof, 0.0, 0.0);
    }
  }

  // Aerodynamics, SPEC section 6.
  bool forces_ok = true;
  std::fill(s.aero_forces_.begin(), s.aero_forces_.end(), Vec3::Zero());
  if (options.aerodynamics) {
    for (const MembraneModel& m : model.membranes) {
      std::array<Vec3, 3> v;
      for (int k = 0; k < 3; ++k) v[k] = s.point(m.vertices[k]);
      const Pose owner = ode.pose(m.owner);
      const double area = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
      s.aero_forces_[m.owner] += apply_triangle(ode, m.owner, v, owner.orientation * Vec3::UnitX(),
                                                area, model.patches, model.wing_curves,
                                                options.wind, forces_ok);
    }
    const Pose body = ode.pose(0);
    const Vec3 forward = body.orientation * Vec3::UnitX();
    if (model.tail.present) {
      std::array<Vec3, 3> v;
      for (int k = 0; k < 3; ++k) v[k] = body.position + body.orientation * model.tail.vertices[k];
      s.aero_forces_[0] += apply_triangle(ode, 0, v, forward, model.tail.area, model.patches,
                                          model.tail_curves, options.wind, forces_ok);
    }
    const Vec3 drag = body_drag(ode.velocity(0) - options.wind, forward, model.genome.body_radius(),
                                model.genome.body_length);
    if (usable(drag)) {
      ode.add_force(0, drag);
    } else {
      forces_ok = false;
    }
    s.aero_forces_[0] += drag;
  }

  // Disturbances.
  for (const Impulse& imp : options.impulses) {
    if (s.step_ < imp.start_step || s.step_ >= imp.start_step + imp.steps) continue;
    const Vec3 value = imp.body_frame ? Vec3(ode.pose(0).orientation * imp.value) : imp.value;
    if (!usable(value)) {
      forces_ok = false;
      continue;
    }
    if (imp.kind == Impulse::Kind::kTorque) {
      ode.add_torque(0, value);
    } else {
      ode.add_force(0, value);
    }
  }

  if (!forces_ok) {
    s.ended_ = true;
    s.end_reason_ = EndReason::kNonviable;
    s.end_detail_ =
        "a force became non-finite or too large in step " + std::to_string(s.step_ + 1);
    return sample;
  }

  const Vec3 previous_velocity = s.com_velocity_;
  const Vec3 previous_omega = s.body_omega_;
  ode.step(dt);
  s.step_ += 1;

  // The end conditions of SPEC section 7, before anything reads a broken state.
  double fastest = 0.0;
  bool finite = true;
  for (int i = 0; i < ode.body_count(); ++i) {
    const Pose p = ode.pose(i);
    const Vec3 v = ode.velocity(i), w = ode.angular_velocity(i);
    finite = finite && p.position.allFinite() && p.orientation.coeffs().allFinite() &&
             v.allFinite() && w.allFinite();
    fastest = std::max(fastest, v.norm());
  }
  sample.time = s.time();
  if (!finite) {
    s.ended_ = true;
    s.end_reason_ = EndReason::kNonviable;
    s.end_detail_ = "the state became non-finite at step " + std::to_string(s.step_);
    return sample;
  }
  if (fastest > options.max_speed) {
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
  s.body_omega_ = ode.angular_velocity(0);
  sample.forward_speed = s.com_velocity_.x();
  sample.vertical_acceleration = (s.com_velocity_.z() - previous_velocity.z()) / dt;
  sample.angular_acceleration = (s.body_omega_ - previous_omega).norm() / dt;

  // Clapping: a segment's end point on the other side of the body's plane of symmetry.
  const Pose body = ode.pose(0);
  const Quat to_body = body.orientation.conjugate();
  for (int i = 1; i < ode.body_count(); ++i) {
    const BodyModel& b = model.bodies[i];
    const Vec3 end = s.point({i, b.capsules[0].end});
    const double l = (to_body * (end - body.position)).y();
    if ((b.side == Side::kRight && l > 0.0) || (b.side == Side::kLeft && l < 0.0)) {
      sample.clapping = true;
    }
  }

  if (!s.ended_) {
    if (body.position.z() <= 0.0) {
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
