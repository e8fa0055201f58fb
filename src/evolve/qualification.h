// The rule a creature must meet before flyer ships it (the article-runs issue): its 45 s
// evaluation converges, it flies twice and more that long converged without crashing near its
// minimum-power speed, and its wings are inside the species' ranges.
#pragma once

#include <string>
#include <vector>

#include "evolve/convergence.h"

namespace flyer {

/// What qualifies a creature.
struct QualificationRule {
  double seconds = 45.0;          ///< The convergence test over the evaluation (s).
  double cruise_seconds = 120.0;  ///< The long flight, converged and completed (s).
  double min_speed_ratio = 0.8;   ///< Its mean speed at least this times V_mp.
  /// Ours: the long flight's central body never tilts further from upright (deg). A creature
  /// that tumbles can fly converged and fast and climb, but it does not cruise.
  double max_tilt_deg = 90.0;
  /// Ours: the cruise flown at twice the sub-steps too, its convergence tested. False: only
  /// the evaluation is flown at twice them and the cruise at the sub-steps alone (the
  /// article-runs issue's conditions as written): 120 + 2 x 45 instead of 3 x 120 flight-seconds
  /// at the sub-steps, 42% less, the cost that keeps the small creatures' check in CI.
  bool cruise_convergence = true;
  /// Ours (the robustness issue): the long flight flown again launched banked this much (deg,
  /// right wing down) at the sub-steps, which must complete too: a creature that spirals into
  /// the ground from a small bank is no flyer. 0: not flown (the default until the shipped
  /// creatures pass it; today's M1-M4 and H2 spiral in from 2 degrees).
  double banked_cruise_deg = 0.0;
};

/// One creature against the rule.
struct Qualification {
  bool viable = false;
  ConvergenceCheck evaluation;  ///< Over rule.seconds.
  ConvergenceCheck cruise;      ///< Over rule.cruise_seconds.
  /// The cruise launched banked rule.banked_cruise_deg, at the sub-steps (flown when that is
  /// not 0 and the creature is not screened out).
  ConvergenceFlight banked;
  bool banked_flown = false;
  double wing_loading_g_cm2 = 0.0;  ///< g/cm^2.
  double aspect_ratio = 0.0;
  double morph_error = 0.0;           ///< Relative deviation outside the loading and AR ranges.
  double speed_ratio = 0.0;           ///< Mean speed of the cruise at its sub-steps / V_mp.
  double max_tilt_deg = 0.0;          ///< The cruise's largest tilt from upright (deg).
  std::vector<std::string> failures;  ///< One phrase per broken condition; empty: qualifies.
  /// Failed by its flight at the sub-steps alone (qualify's `screen`): twice them were not
  /// flown, so evaluation and cruise hold that one flight and the failures leave out
  /// convergence, which was not tested.
  bool screened = false;
  /// The flights this verdict cost: 2 for the whole test (at the sub-steps and twice them, the
  /// evaluation read off the cruise's beginning; at twice them the evaluation alone without
  /// the rule's cruise_convergence), 1 for a creature screened out (twice as many where the
  /// evaluation is the longer flight).
  int flights_flown = 0;
  /// What those flights cost, in seconds flown at the sub-steps (one at twice them counts two):
  /// 3 x 120 for the whole test, 120 + 2 x 45 without the cruise's convergence.
  double cost_s = 0.0;
  bool qualifies() const { return failures.empty(); }
};

/// The conditions of `rule` that `q` (everything but its failures filled) breaks, one phrase
/// each, e.g. "120 s flight ends crashed at 49.9 s"; empty when it qualifies.
std::vector<std::string> qualification_failures(const Qualification& q, const Species& species,
                                                const QualificationRule& rule);

/// Checks every genome against `rule` (their flights spread over `threads` threads; the result
/// does not depend on the count). `substeps` 0 is the automatic rule. With `screen`, each
/// creature flies at the sub-steps first, and at twice them only if that flight does not
/// already fail it (by a crash, the speed, a tumble or the wings): who qualifies is the same,
/// a creature screened out (marked `screened`) costs a third of its test (4/7 without the
/// cruise's convergence) and one that passes the screen the whole test (its flight at the
/// sub-steps is the screen's). The flights at twice the sub-steps start as their screens pass,
/// ahead of the screens still waiting, so no thread waits for a phase to end: for a pool most
/// of whose creatures crash.
std::vector<Qualification> qualify(const std::vector<Genome>& genomes,
                                   const std::vector<Species>& species,
                                   const QualificationRule& rule, int substeps, int threads,
                                   const EvalOptions& how = {}, bool screen = false);

}  // namespace flyer
