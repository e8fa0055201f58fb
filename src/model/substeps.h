// How many physics sub-steps a flight takes per recorded (species) step (SPEC section 7,
// Convergence). The species step stays the recording step; the physics step is dt / n.
#pragma once

#include "model/creature_model.h"
#include "model/sim_options.h"

namespace flyer {

/// The quantities the automatic rule reads from a creature (ours; docs/RESULTS.md).
struct SubstepNeeds {
  double steps_per_wingbeat = 0.0;  ///< Recorded steps per wingbeat at the species step.
  /// The shortest aerodynamic time constant of a wing segment, m / (1/2 rho S V C_L,alpha),
  /// with S the membrane area the segment carries and V the launch speed (s).
  double aero_time_constant_s = 0.0;
  /// The fastest joint target rate of any controller, max |dU/dt| times the joint range
  /// (rad/s): how far a wing turns per step is what the coarse step gets wrong.
  double max_joint_rate_rad_s = 0.0;
  int substeps = 1;  ///< What the automatic rule chooses.
};

// The automatic rule (ours, from the convergence study in docs/RESULTS.md): the physics step
// h = dt / n is the largest that keeps all three bounds.
/// Fewest physics steps per wingbeat (the controller curve is sampled at least this often).
inline constexpr double kMinPhysicsStepsPerWingbeat = 20.0;
/// Largest physics step as a fraction of the shortest aerodynamic time constant.
inline constexpr double kMaxStepPerTimeConstant = 0.5;
/// Largest turn of a joint target in one physics step (rad), at the fastest controller rate.
inline constexpr double kMaxJointTurnPerStep = 0.05;

/// The automatic rule's inputs and choice for `model` launched at `speed` (m/s; V_mp if < 0).
SubstepNeeds substep_needs(const CreatureModel& model, double speed = -1.0);

/// The sub-steps a flight of `model` under `options` takes: options.substeps when set, else
/// the automatic rule (1 for a creature that cannot fly).
int resolve_substeps(const CreatureModel& model, const SimOptions& options);

}  // namespace flyer
