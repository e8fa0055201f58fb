// The convergence test of SPEC section 7: a flight counts only if flying it again with twice
// the physics sub-steps changes nothing that matters.
#pragma once

#include <string>
#include <vector>

#include "evolve/evaluation.h"
#include "model/genome.h"
#include "model/species.h"
#include "recording/flight_summary.h"

namespace flyer {

/// The tolerances of the criterion (SPEC section 7; the convergence issue).
struct ConvergenceTolerance {
  double flight_time = 0.05;      ///< Relative, when both crash (or both end non-viable).
  double mean_speed = 0.02;       ///< Relative.
  double altitude_m = 2.5;        ///< End altitude: at least this many metres ...
  double altitude_change = 0.20;  ///< ... or this fraction of the altitude change, if larger.
  double fitness = 0.02;          ///< Relative, eq. (12)-(13).
};

/// One flight of the test.
struct ConvergenceFlight {
  int substeps = 1;
  FlightSummary flight;
  EvalResult eval;  ///< Fitness over the flight (T_eval = its length, no early termination).
  /// The largest angle between the central body's up axis and the vertical over the flight
  /// (deg): over 90, the creature turned on its back or its nose went past the vertical.
  double max_tilt_deg = 0.0;
};

/// Flies `genome` for `seconds` with `substeps` (0: the automatic rule, with its flights flown
/// again on a blow-up; the result's substeps says the count kept) and evaluates it
/// with `how` (its stepper and servo; T_eval is `seconds`). `prefix`, when not null, receives
/// the flight of the first `prefix_seconds` (at most `seconds`), the same bits as flying that
/// long: one flight for two tests.
ConvergenceFlight fly_for_convergence(const Genome& genome, const Species& species, double seconds,
                                      int substeps, const EvalOptions& how = {},
                                      double prefix_seconds = 0.0,
                                      ConvergenceFlight* prefix = nullptr);

/// Whether `fine` (more sub-steps) confirms `coarse`: empty when it does, else one phrase per
/// quantity that differs, e.g. "mean speed 11.2 vs 10.1 m/s (10% > 2%)".
std::vector<std::string> convergence_differences(const ConvergenceFlight& coarse,
                                                 const ConvergenceFlight& fine,
                                                 const ConvergenceTolerance& tol = {});

/// The test as `flyer converge` runs it: the flight at its sub-steps, at twice and four times
/// them (at the automatic sub-steps, twice and four times the count the flight kept). Converged
/// when the first two agree (SPEC section 7); `fine_differences` says whether the second and third
/// agree too.
struct ConvergenceCheck {
  std::vector<ConvergenceFlight> flights;     ///< n, 2n, 4n (n and 2n when asked for two).
  std::vector<std::string> differences;       ///< n against 2n; empty: converged.
  std::vector<std::string> fine_differences;  ///< 2n against 4n.
  /// A check of one flight (a screen) tested nothing: it is not converged.
  bool converged() const { return flights.size() >= 2 && differences.empty(); }
};

ConvergenceCheck check_convergence(const Genome& genome, const Species& species, double seconds,
                                   int substeps, const EvalOptions& how = {});

/// check_convergence for several genomes, their 3 flights each spread over `threads` threads
/// (the results do not depend on the count). `flights` 2 flies n and 2n only (the verdict;
/// fine_differences stays empty), for a little under half the cost; 1 flies n alone, no test
/// at all (differences stay empty, and converged() is false). `prefix`, when not
/// null, receives the test over the flights' first `prefix_seconds` too (see fly_for_convergence).
std::vector<ConvergenceCheck> check_convergence(const std::vector<Genome>& genomes,
                                                const std::vector<Species>& species, double seconds,
                                                int substeps, int threads,
                                                const EvalOptions& how = {}, int flights = 3,
                                                double prefix_seconds = 0.0,
                                                std::vector<ConvergenceCheck>* prefix = nullptr);

}  // namespace flyer
