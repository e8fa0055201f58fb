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

/// The automatic rule's bounds (ours, calibrated by the convergence study in
/// docs/RESULTS.md): the physics step h = dt / n is the largest that keeps all three.
struct SubstepRule {
  /// Fewest physics steps per wingbeat (the controller curve is sampled at least this often).
  double min_steps_per_wingbeat = 20.0;
  /// Largest physics step as a fraction of the shortest aerodynamic time constant.
  double max_step_per_time_constant = 0.5;
  /// Largest turn of a joint target in one physics step (rad), at the fastest controller rate.
  double max_joint_turn_rad = 0.05;
  /// How many times a flight at the rule's count that blows up (a non-finite state, a body
  /// past the speed limit, ODE's solver failing) is flown again from its launch at twice the
  /// count. A blow-up is the step being too coarse for that flight, never its physics.
  int blow_up_doublings = 0;
};

/// The rule each integrator's flights are calibrated for. The explicit step's is issue 10's,
/// unchanged, so that runs made with it resume with the sub-steps they had.
SubstepRule substep_rule(Integrator integrator);

/// The automatic rule's inputs and choice for `model` launched at `speed` (m/s; V_mp if < 0).
SubstepNeeds substep_needs(const CreatureModel& model, const SubstepRule& rule,
                           double speed = -1.0);
/// The same with the rule of `integrator` (the default's when not given).
SubstepNeeds substep_needs(const CreatureModel& model,
                           Integrator integrator = SimOptions{}.integrator, double speed = -1.0);

/// The sub-steps a flight of `model` under `options` takes: options.substeps when set, else
/// the automatic rule (1 for a creature that cannot fly).
int resolve_substeps(const CreatureModel& model, const SimOptions& options);

}  // namespace flyer
