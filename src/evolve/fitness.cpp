#include "evolve/fitness.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "model/power_curve.h"

namespace flyer {

Json fitness_params_to_json(const FitnessParams& p) {
  return {{"eval_seconds", p.eval_seconds},
          {"kb", p.kb},
          {"k1", p.k1},
          {"k2", p.k2},
          {"k3", p.k3},
          {"k4", p.k4},
          {"morph_penalty", p.morph_penalty},
          {"target", enum_name(kTargetSpeedNames, p.target)},
          {"mean_over", enum_name(kFitnessMeanNames, p.mean_over)},
          {"early_fraction", p.early_fraction},
          {"early_ratio", p.early_ratio},
          {"early_reference", enum_name(kEarlyReferenceNames, p.early_reference)},
          {"early_percentile", p.early_percentile}};
}

FitnessParams fitness_params_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  FitnessParams p;
  auto get = [&](const char* key, double& out, Range range) {
    if (auto v = r.number_in(j, "", key, range)) out = *v;
  };
  get("eval_seconds", p.eval_seconds, {1e-6, 1e6});
  get("kb", p.kb, {0, 2});
  get("k1", p.k1, {0, 100});
  get("k2", p.k2, {0, 100});
  get("k3", p.k3, {0, 100});
  get("k4", p.k4, {0, 100});
  get("morph_penalty", p.morph_penalty, {0, 1e6});
  get("early_fraction", p.early_fraction, {0, 1});
  get("early_ratio", p.early_ratio, {0, 1e6});
  // Runs made before the reference was a choice used the SPEC's least fitness.
  p.early_reference = EarlyReference::kLeast;
  if (j.is_object() && j.contains("early_reference")) {
    if (auto e = r.choice(j, "", "early_reference", kEarlyReferenceNames)) p.early_reference = *e;
  }
  if (j.is_object() && j.contains("early_percentile")) {
    get("early_percentile", p.early_percentile, {0, 1});
  }
  if (auto t = r.choice(j, "", "target", kTargetSpeedNames)) p.target = *t;
  if (auto m = r.choice(j, "", "mean_over", kFitnessMeanNames)) p.mean_over = *m;
  r.throw_if_problems();
  return p;
}

double morphological_error(const Morphometrics& m, const Species& s) {
  return s.wing_loading_g_cm2.relative_deviation(m.wing_loading_g_cm2()) +
         s.aspect_ratio.relative_deviation(m.aspect_ratio);
}

double target_speed(const Morphometrics& m, TargetSpeed target) {
  return target == TargetSpeed::kObserved ? observed_speed_ratio(m.mass_kg) * m.v_mp_m_s
                                          : m.v_mp_m_s;
}

FitnessAccumulator::FitnessAccumulator(const FitnessParams& params, double mass,
                                       double target_speed, double dt)
    : p_(params), mass_(mass), target_(target_speed), dt_(dt) {}

void FitnessAccumulator::add(const StepSample& s) {
  const double ratio = s.forward_speed / target_;
  ratio_ += ratio;
  speed_ += zeta(ratio);
  equilibrium_ += 1.0 / (1.0 + fall_cost(s.vertical_acceleration));
  moment_ += 1.0 / (1.0 + std::abs(s.angular_acceleration));
  torque_ += 1.0 / (1.0 + s.torque_sum * dt_ / mass_);
  clapped_ = clapped_ || s.clapping;
  ++steps_;
}

double FitnessAccumulator::flight_fitness(double flight_time) const {
  const double ksum = p_.k1 + p_.k2 + p_.k3 + p_.k4;
  const double sum = p_.k1 * speed_ + p_.k2 * equilibrium_ + p_.k3 * moment_ + p_.k4 * torque_;
  const double steps = p_.mean_over == FitnessMean::kFlownSteps
                           ? static_cast<double>(steps_)
                           : std::max(1.0, std::round(p_.eval_seconds / dt_));
  const double f = steps_ > 0 ? sum / steps : 0.0;
  return p_.kb * flight_time / p_.eval_seconds + (2.0 - p_.kb) * f / ksum;
}

double early_threshold(const std::vector<double>& fitness, const std::vector<double>& morph_error,
                       const FitnessParams& params) {
  constexpr double kNever = -INFINITY;
  if (fitness.empty()) return kNever;
  double reference = 0.0;
  if (params.early_reference == EarlyReference::kLeast) {
    reference = *std::min_element(fitness.begin(), fitness.end());
    // The SPEC's rule as written, also when the least is negative (then nothing stops).
    return reference * params.early_ratio;
  }
  std::vector<double> clean;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    if (morph_error[i] == 0.0) clean.push_back(fitness[i]);
  }
  if (clean.empty()) return kNever;
  std::sort(clean.begin(), clean.end());
  const auto k = static_cast<std::size_t>(
      std::floor(params.early_percentile * static_cast<double>(clean.size() - 1)));
  reference = clean[k];
  return reference > 0.0 ? reference * params.early_ratio : kNever;
}

bool stops_early(const FitnessAccumulator& acc, double time_s, double morph_error, double threshold,
                 const FitnessParams& p) {
  const double interim = total_fitness(acc.flight_fitness(time_s), acc.clapped(), morph_error, p);
  return interim < threshold;
}

double total_fitness(double flight_fitness, bool clapped, double morph_error,
                     const FitnessParams& params) {
  return (clapped ? 0.5 : 1.0) * flight_fitness - params.morph_penalty * morph_error;
}

}  // namespace flyer
