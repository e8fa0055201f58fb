// The fitness of SPEC section 9, eqs. (12) and (13), accumulated step by step.
#pragma once

#include <vector>

#include "core/json_fields.h"
#include "model/creature_model.h"
#include "model/species.h"
#include "sim/flight_state.h"

namespace flyer {

/// The speed the fitness rewards: V_mp (default) or the bird regression's V_obs, eq. (11).
enum class TargetSpeed { kMinimumPower, kObserved };

/// What the mean of eq. (12) runs over.
enum class FitnessMean {
  kFlownSteps,       ///< The steps actually flown (SPEC section 9's choice; see below).
  kEvaluationSteps,  ///< All T_eval / dt steps, unflown ones counting zero: our default, as
                     ///< the SPEC's choice rewards short dives (docs/RESULTS.md).
};

/// What early termination compares the interim fitness against (SPEC section 9).
enum class EarlyReference {
  kLeast,  ///< The previous generation's least fitness (the SPEC's words). With morphological
           ///< penalties the least is negative, so the threshold is too and nothing stops.
  kPenaltyFreePercentile,  ///< Ours, the default: a percentile of the fitness of the previous
                           ///< generation's creatures without a morphological penalty.
};

/// Names in run files and options.
inline constexpr EnumName<TargetSpeed> kTargetSpeedNames[] = {{TargetSpeed::kMinimumPower, "vmp"},
                                                              {TargetSpeed::kObserved, "vobs"}};
inline constexpr EnumName<FitnessMean> kFitnessMeanNames[] = {
    {FitnessMean::kFlownSteps, "flown"}, {FitnessMean::kEvaluationSteps, "evaluation"}};
inline constexpr EnumName<EarlyReference> kEarlyReferenceNames[] = {
    {EarlyReference::kLeast, "least"},
    {EarlyReference::kPenaltyFreePercentile, "penalty_free_percentile"}};
/// The shorter spelling of --early-reference.
inline constexpr EnumName<EarlyReference> kEarlyReferenceOptionNames[] = {
    {EarlyReference::kPenaltyFreePercentile, "percentile"}, {EarlyReference::kLeast, "least"}};

/// Weights and constants of the fitness.
struct FitnessParams {
  double eval_seconds = 45.0;  ///< T_eval (s); ours: 45.
  double kb = 0.9;             ///< Weight of the flight-time term.
  double k1 = 1.2;             ///< Speed term.
  double k2 = 1.2;             ///< Equilibrium (vertical acceleration) term.
  double k3 = 1.2;             ///< Moment (angular acceleration) term.
  double k4 = 1.0;             ///< Torque term.
  double morph_penalty = 1.0;  ///< Penalty per unit of relative deviation from the ranges (ours).
  TargetSpeed target = TargetSpeed::kMinimumPower;
  FitnessMean mean_over = FitnessMean::kEvaluationSteps;
  double early_fraction = 0.25;  ///< Early termination is decided after this fraction of T_eval.
  double early_ratio =
      0.2;  ///< ... against this fraction of the previous generation's reference fitness.
  EarlyReference early_reference = EarlyReference::kPenaltyFreePercentile;
  double early_percentile = 0.5;  ///< For kPenaltyFreePercentile: 0.5 is the median.
};

/// Json of FitnessParams (every field) and back; throws InputError naming `source`.
Json fitness_params_to_json(const FitnessParams& p);
FitnessParams fitness_params_from_json(const Json& j, const std::string& source);

/// zeta(x) = x below 1, else 1: no reward above the target speed.
inline double zeta(double x) {
  return x < 1.0 ? x : 1.0;
}
/// R(x) = -2x for x < 0, else x: falling costs double.
inline double fall_cost(double x) {
  return x < 0.0 ? -2.0 * x : x;
}

/// The morphological error: the relative deviations of wing loading and aspect ratio outside
/// the species' ranges, added up (0 inside them).
double morphological_error(const Morphometrics& m, const Species& species);

/// The speed the fitness saturates at for this creature (m/s).
double target_speed(const Morphometrics& m, TargetSpeed target);

/// Sums the terms of eq. (13) over the flown steps.
class FitnessAccumulator {
 public:
  /// `mass` (kg), `target_speed` (m/s), `dt` (s).
  FitnessAccumulator(const FitnessParams& params, double mass, double target_speed, double dt);

  /// Adds one flown step.
  void add(const StepSample& s);

  int steps() const { return steps_; }
  /// Mean over flown steps of each term's value (each in [0, 1]) and of V / V_target.
  double mean_speed_term() const { return mean(speed_); }
  double mean_equilibrium_term() const { return mean(equilibrium_); }
  double mean_moment_term() const { return mean(moment_); }
  double mean_torque_term() const { return mean(torque_); }
  double mean_speed_ratio() const { return mean(ratio_); }
  bool clapped() const { return clapped_; }

  /// f_tot of eq. (12) for a flight of `flight_time` seconds, before the morphological penalty
  /// and clapping: k_b t_b / T_eval + (2 - k_b) (1 / sum k_i) mean f(t).
  double flight_fitness(double flight_time) const;

 private:
  double mean(double sum) const { return steps_ > 0 ? sum / steps_ : 0.0; }
  FitnessParams p_;
  double mass_, target_, dt_;
  int steps_ = 0;
  double speed_ = 0, equilibrium_ = 0, moment_ = 0, torque_ = 0, ratio_ = 0;
  bool clapped_ = false;
};

/// The early-termination threshold for a generation bred from a population whose fitness and
/// morphological errors are given: early_ratio times the reference of `params`. -infinity
/// (nothing stops) when the reference is not positive or there is no penalty-free creature.
double early_threshold(const std::vector<double>& fitness, const std::vector<double>& morph_error,
                       const FitnessParams& params);

/// Whether a flight stops early (SPEC section 9): at the decision step T_eval * early_fraction,
/// a flight still going whose interim total fitness is under `threshold`.
bool stops_early(const FitnessAccumulator& acc, double time_s, double morph_error, double threshold,
                 const FitnessParams& params);

/// The total: the flight part, halved when the wings clapped, plus the negative
/// morphological penalty (halving a negative score would reward it, so it is not halved).
double total_fitness(double flight_fitness, bool clapped, double morph_error,
                     const FitnessParams& params);

}  // namespace flyer
