// The ODE objects of one flight: world, rigid bodies, joints and their feedback. The only
// place that talks to ODE; everything else sees Vec3 and Pose.
#pragma once

#include <ode/ode.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "model/creature_model.h"
#include "model/sim_options.h"
#include "sim/flight_state.h"

namespace flyer {

/// ODE reported an internal error (a failed assertion in its solver, usually a degenerate
/// constraint matrix). ODE would abort the process; our handlers throw this instead, and the
/// flight ends as non-viable.
class OdeFailure : public std::runtime_error {
 public:
  explicit OdeFailure(const std::string& what) : std::runtime_error(what) {}
};

/// Owns an ODE world built from a creature model, with its own threading implementation so
/// that worlds in different threads never share state.
class OdeWorld {
 public:
  /// Builds the bodies and joints at the neutral pose with the creature frame's origin at
  /// `origin`, every body moving with `velocity`.
  OdeWorld(const CreatureModel& model, const SimOptions& options, const Vec3& origin,
           const Vec3& velocity);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  int body_count() const { return static_cast<int>(bodies_.size()); }
  /// The state of body `body`.
  BodyKinematics kinematics(int body) const;
  void add_force(int body, const Vec3& force);
  void add_torque(int body, const Vec3& torque);

  /// The angle (rad) of a degree of freedom from its neutral value.
  double dof_angle(const DofModel& dof) const;
  /// Drives a degree of freedom towards `velocity` (rad/s) with at most `max_torque` (N m).
  void set_motor(const DofModel& dof, double velocity, double max_torque);
  /// The motor torque (N m) about the DOF's axis during the last step, from joint feedback:
  /// axis . (t1 + (p1 - anchor) x f1), body 1 being the segment.
  double dof_torque(const DofModel& dof) const;

  /// One step of `dt` seconds. Throws OdeFailure if ODE's solver fails; the world is then
  /// unusable and is never freed.
  void step(double dt);

 private:
  Vec3 dof_axis(const DofModel& dof) const;
  Vec3 joint_anchor(int joint) const;

  const CreatureModel& model_;
  Stepper stepper_;
  bool broken_ = false;
  bool project_joints_ = false;
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  std::vector<dBodyID> bodies_;
  std::vector<dJointID> joints_;
  std::vector<dJointFeedback> feedback_;
};

}  // namespace flyer
