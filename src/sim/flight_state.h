// The mutable state of one simulated flight, stepped by step_flight() with its immutable
// CreatureModel and SimOptions (the mjModel / mjData split). ODE stays behind this interface.
#pragma once

#include <memory>
#include <vector>

#include "core/math.h"
#include "model/creature_model.h"
#include "model/sim_options.h"
#include "recording/flight_summary.h"

namespace flyer {

/// What one step produced: the quantities the fitness of SPEC section 9 is built from.
struct StepSample {
  double time = 0.0;                   ///< Time after the step (s).
  double forward_speed = 0.0;          ///< Centre-of-mass velocity along +x (m/s).
  double vertical_acceleration = 0.0;  ///< Of the centre of mass over the step (m/s^2).
  double angular_acceleration = 0.0;   ///< |d omega / dt| of the central body (rad/s^2).
  double torque_sum = 0.0;             ///< Sum over DOFs of |motor torque| (N m).
  bool clapping = false;               ///< A wing crossed the body's plane of symmetry.
};

/// A rigid body's pose.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

/// A rigid body's state as read from ODE once per step (world frame).
struct BodyKinematics {
  Vec3 position = Vec3::Zero();  ///< Centre of mass (m).
  Quat orientation = Quat::Identity();
  Mat3 rotation = Mat3::Identity();      ///< Body frame to world frame.
  Vec3 velocity = Vec3::Zero();          ///< m/s
  Vec3 angular_velocity = Vec3::Zero();  ///< rad/s

  /// World position of a point given in the body frame.
  Vec3 point(const Vec3& local) const { return position + rotation * local; }
  /// Velocity of the body-fixed point now at world position `p`.
  Vec3 point_velocity(const Vec3& p) const {
    return velocity + angular_velocity.cross(p - position);
  }
};

class OdeWorld;  // ode_world.h: the ODE objects of one flight.

/// One flight in progress. Create it from a model and options (the launch state of SPEC
/// section 7), step it with step_flight() until ended(). Thread-safe across instances: every
/// flight owns its own ODE world and threading implementation.
class FlightState {
 public:
  FlightState(const CreatureModel& model, const SimOptions& options);
  ~FlightState();
  FlightState(const FlightState&) = delete;
  FlightState& operator=(const FlightState&) = delete;

  int step() const { return step_; }
  double time() const { return step_ * dt_; }
  /// The recorded step (s): the species' step, one frame of a recording.
  double dt() const { return dt_; }
  /// How each sub-step is integrated (SimOptions::resolved_terms).
  const StepTerms& terms() const { return terms_; }
  /// Physics sub-steps per recorded step (resolved: never 0) and the physics step dt / n (s).
  int substeps() const { return substeps_; }
  double physics_dt() const { return dt_ / substeps_; }
  bool ended() const { return ended_; }
  EndReason end_reason() const { return end_reason_; }
  const std::string& end_detail() const { return end_detail_; }
  /// The flight ended in a sub-step: its state became unusable (non-finite, a body past
  /// max_speed, ODE's solver failing, a force out of bounds). A step too coarse for the
  /// motion does this; so can a creature that tumbles at any step.
  bool blew_up() const { return blew_up_; }

  int body_count() const { return static_cast<int>(bodies_.size()); }
  /// The state of every body after the last step (empty for a creature that never flew).
  const std::vector<BodyKinematics>& bodies() const { return bodies_; }
  Pose body_pose(int body) const { return {bodies_[body].position, bodies_[body].orientation}; }
  /// World position of a body-fixed point.
  Vec3 point(const BodyPoint& p) const { return bodies_[p.body].point(p.local); }
  /// Whole-creature centre of mass and its velocity.
  Vec3 com() const { return com_; }
  Vec3 com_velocity() const { return com_velocity_; }
  /// Angle from neutral of each DOF (rad) and its motor torque during the last step (N m; the
  /// mean over its sub-steps).
  const std::vector<double>& dof_angles() const { return dof_angles_; }
  const std::vector<double>& dof_torques() const { return dof_torques_; }
  /// Aerodynamic force on each body during the last step (N; the mean over its sub-steps).
  const std::vector<Vec3>& aero_forces() const { return aero_forces_; }

 private:
  friend StepSample step_flight(const CreatureModel&, const SimOptions&, FlightState&);
  void read_bodies();
  void update_observations();
  bool substep(const CreatureModel& model, const SimOptions& options, int k);
  void compute_aero(const CreatureModel& model, const SimOptions& options, bool& ok);
  void end(EndReason reason, std::string detail);
  void blow_up(std::string detail);  // end as non-viable, in a sub-step

  std::unique_ptr<OdeWorld> ode_;
  double dt_;
  int substeps_ = 1;
  StepTerms terms_;
  int step_ = 0;
  int total_steps_ = 0;
  bool ended_ = false;
  bool blew_up_ = false;
  EndReason end_reason_ = EndReason::kCompleted;
  std::string end_detail_;
  Vec3 com_ = Vec3::Zero();
  Vec3 com_velocity_ = Vec3::Zero();
  Vec3 body_omega_ = Vec3::Zero();
  std::vector<BodyKinematics> bodies_;
  std::vector<Vec3> forces_;           // per body, this step's external force (N) ...
  std::vector<Vec3> torques_;          // ... and torque about its centre of mass (N m)
  std::vector<Vec3> previous_forces_;  // the last sub-step's, as computed (midstep_forces)
  std::vector<Vec3> previous_torques_;
  bool has_previous_forces_ = false;
  std::vector<double> masses_;
  std::vector<double> dof_angles_;
  std::vector<double> dof_torques_;
  std::vector<Vec3> aero_forces_;
  std::vector<Vec3> substep_aero_;      // this sub-step's aerodynamic force per body (N)
  std::vector<double> abs_torque_sum_;  // per DOF, sum over sub-steps of |torque| (N m)
};

/// Advances the flight by one recorded step of the species' dt, taken as substeps() physics
/// steps of dt / n: in each, controllers set the motors, the aerodynamics of SPEC section 6 and
/// any impulses apply their forces, and ODE steps. The end conditions of SPEC section 7 are
/// checked after the recorded step (non-finite states after every sub-step). The sample's
/// accelerations are taken over the whole recorded step and its torque sum is the sub-steps'
/// mean, so fitness is measured the same way whatever n is. A flight that has ended is left as
/// it is.
StepSample step_flight(const CreatureModel& model, const SimOptions& options, FlightState& state);

}  // namespace flyer
