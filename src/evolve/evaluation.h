// One evaluation: a pure function of (genome, species, options, early-termination threshold)
// that gives the fitness and its sub-scores. Everything in and out serialises to JSON, so an
// evaluation can run in another thread, process or machine with the same result.
#pragma once

#include <functional>
#include <limits>
#include <string>

#include "core/json_fields.h"
#include "evolve/fitness.h"
#include "model/genome.h"
#include "model/sim_options.h"
#include "model/species.h"
#include "recording/flight_summary.h"

namespace flyer {

/// How creatures are evaluated.
struct EvalOptions {
  FitnessParams fitness;
  Stepper stepper = Stepper::kWorldStep;
  int substeps = 0;  ///< Physics sub-steps per species step; 0: the automatic rule (substeps.h).
  Servo servo = Servo::kExact;
  Integrator integrator = Integrator::kCorrected;
  /// The run's launch, which evolution writes into every genome it makes or reads back
  /// (evolution.h): a flight starts where its genome's launch says (development.h), so a
  /// creature's file flies as the run flew it.
  Launch launch = Launch::kEq14;
  /// Ours: every flight starts banked by this angle (degrees, SimOptions::start_bank_deg), so
  /// that the fitness sees a lateral mode that a symmetric launch never excites; 0: level.
  double launch_bank_deg = 0.0;
};

Json eval_options_to_json(const EvalOptions& o);
EvalOptions eval_options_from_json(const Json& j, const std::string& source);

/// The flight options of an evaluation under `options` (where it starts is the genome's).
SimOptions evaluation_sim_options(const EvalOptions& options);

/// The sub-steps the automatic rule gives `genome`'s flights under `options` (1 for a
/// creature that cannot fly), before any blow-up doubles them.
int automatic_substeps(const Genome& genome, const Species& species, const EvalOptions& options);

/// The fitness of one creature and its sub-scores (SPEC section 9).
struct EvalResult {
  double fitness = 0.0;
  bool viable = false;  ///< Developed into a viable creature.
  EndReason end_reason = EndReason::kNonviable;
  double flight_time_s = 0.0;     ///< t_b
  double speed_term = 0.0;        ///< Mean of zeta(V / V_target) over flown steps.
  double equilibrium_term = 0.0;  ///< Mean of 1 / (1 + R(a_v)).
  double moment_term = 0.0;       ///< Mean of 1 / (1 + |alpha|).
  double torque_term = 0.0;       ///< Mean of 1 / (1 + sum |Gamma| dt / m).
  double speed_ratio = 0.0;       ///< Mean of V / V_target.
  double mean_speed_m_s = 0.0;    ///< Mean forward speed.
  double target_speed_m_s = 0.0;  ///< V_mp (or V_obs).
  double morph_error = 0.0;       ///< Relative deviation from the wing-loading and AR ranges.
  bool clapping = false;          ///< The wings crossed the plane of symmetry (f halved).
  bool early_terminated = false;  ///< Stopped after T_eval/4 below the threshold.

  bool operator==(const EvalResult&) const = default;
};

Json eval_result_to_json(const EvalResult& r);
EvalResult eval_result_from_json(const Json& j, const std::string& source);

/// Sees the flight's state after each flown step, for what the fitness does not measure.
using FlightWatcher = std::function<void(const FlightState&)>;

/// The evaluation of a flight's first `seconds`, taken from a longer flight: the same bits as
/// evaluating with T_eval = `seconds`, since a flight does not depend on how long it was asked
/// to last (what flyer qualify uses to test the 45 s evaluation inside the 120 s flight).
struct EvalPrefix {
  double seconds = 0.0;  ///< In: the prefix's length (s), at most the flight's.
  EvalResult eval;       ///< Out.
  FlightSummary flight;  ///< Out.
};

/// Evaluates a genome. `early_threshold`: a creature whose interim fitness after
/// T_eval * early_fraction is below it stops there and keeps that fitness (-infinity: never).
/// `flight`, when not null, receives the flight's summary (end altitude, sub-steps, ...);
/// `watch`, when set, is called after every flown step; `prefix`, when not null, receives the
/// evaluation of the flight's first `prefix->seconds` (only without early termination).
EvalResult evaluate_genome(const Genome& genome, const Species& species, const EvalOptions& options,
                           double early_threshold = -std::numeric_limits<double>::infinity(),
                           FlightSummary* flight = nullptr, const FlightWatcher& watch = nullptr,
                           EvalPrefix* prefix = nullptr);

}  // namespace flyer
