#include "evolve/evaluation.h"

#include <cmath>

#include "core/error.h"
#include "model/development.h"
#include "sim/flight.h"

namespace flyer {

Json eval_options_to_json(const EvalOptions& o) {
  Json j = {{"fitness", fitness_params_to_json(o.fitness)},
            {"stepper", enum_name(kStepperNames, o.stepper)}};
  put_step_fields(j, o.substeps, o.servo);  // absent in runs made before sub-steps
  // Absent for eq. (14), as in every run made before the choice.
  if (o.launch != Launch::kEq14) j["launch"] = enum_name(kLaunchNames, o.launch);
  return j;
}

EvalOptions eval_options_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  EvalOptions o;
  if (const Json* f = r.object(j, "", "fitness")) o.fitness = fitness_params_from_json(*f, source);
  if (auto s = r.choice(j, "", "stepper", kStepperNames)) o.stepper = *s;
  read_step_fields(r, j, o.substeps, o.servo);
  if (j.is_object() && j.contains("launch")) {
    if (auto l = r.choice(j, "", "launch", kLaunchNames)) o.launch = *l;
  }
  r.throw_if_problems();
  return o;
}

// The fields of EvalResult in the order checkpoints and MPI messages carry them (ordered
// JSON): X(kind, name) with kind number, flag or reason.
#define FLYER_EVAL_RESULT_FIELDS(X) \
  X(number, fitness)                \
  X(flag, viable)                   \
  X(reason, end_reason)             \
  X(number, flight_time_s)          \
  X(number, speed_term)             \
  X(number, equilibrium_term)       \
  X(number, moment_term)            \
  X(number, torque_term)            \
  X(number, speed_ratio)            \
  X(number, mean_speed_m_s)         \
  X(number, target_speed_m_s)       \
  X(number, morph_error)            \
  X(flag, clapping)                 \
  X(flag, early_terminated)

Json eval_result_to_json(const EvalResult& r) {
  Json j;
#define FLYER_EVAL_VALUE_number(name) r.name
#define FLYER_EVAL_VALUE_flag(name) r.name
#define FLYER_EVAL_VALUE_reason(name) end_reason_name(r.name)
#define FLYER_EVAL_PUT(kind, name) j[#name] = FLYER_EVAL_VALUE_##kind(name);
  FLYER_EVAL_RESULT_FIELDS(FLYER_EVAL_PUT)
#undef FLYER_EVAL_PUT
  return j;
}

EvalResult eval_result_from_json(const Json& j, const std::string& source) {
  FieldReader fr(source);
  EvalResult r;
  auto number = [&](const char* key) { return fr.number(j, "", key).value_or(0.0); };
  auto flag = [&](const char* key) {
    const Json* v = fr.member(j, "", key);
    if (v != nullptr && !v->is_boolean()) fr.problem(key, "expected true or false");
    return v != nullptr && v->is_boolean() && v->get<bool>();
  };
  auto reason = [&](const char* key) {
    return fr.choice(j, "", key, kEndReasonNames).value_or(EndReason::kNonviable);
  };
#define FLYER_EVAL_GET(kind, name) r.name = kind(#name);
  FLYER_EVAL_RESULT_FIELDS(FLYER_EVAL_GET)
#undef FLYER_EVAL_GET
  fr.throw_if_problems();
  return r;
}

EvalResult evaluate_genome(const Genome& genome, const Species& species, const EvalOptions& options,
                           double early_threshold, FlightSummary* flight,
                           const FlightWatcher& watch) {
  const CreatureModel model = develop(genome, species);
  EvalResult r;
  r.viable = model.viable;
  if (!model.viable) {
    if (flight != nullptr) *flight = simulate_flight(model, SimOptions{});  // ends at once
    return r;
  }
  const FitnessParams& p = options.fitness;
  const Morphometrics& mm = model.morphometrics;
  r.morph_error = morphological_error(mm, species);
  r.target_speed_m_s = target_speed(mm, p.target);

  SimOptions sim;
  sim.seconds = p.eval_seconds;
  sim.stepper = options.stepper;
  sim.substeps = options.substeps;
  sim.servo = options.servo;
  if (options.launch == Launch::kFixed) sim.start_altitude = species.start_height_m;
  const double dt = species.time_step_s;
  const int decision_step = static_cast<int>(std::llround(p.eval_seconds * p.early_fraction / dt));
  FitnessAccumulator acc(p, mm.mass_kg, r.target_speed_m_s, dt);
  double mean_speed_sum = 0.0;
  const FlightSummary summary =
      simulate_flight(model, sim, nullptr, [&](const FlightState& state, const StepSample& sample) {
        acc.add(sample);
        mean_speed_sum += sample.forward_speed;
        if (watch) watch(state);
        if (state.step() == decision_step && !state.ended() &&
            stops_early(acc, state.time(), r.morph_error, early_threshold, p)) {
          r.early_terminated = true;
          return false;
        }
        return true;
      });
  if (flight != nullptr) *flight = summary;
  r.end_reason = summary.end_reason;
  r.flight_time_s = acc.steps() * dt;
  r.speed_term = acc.mean_speed_term();
  r.equilibrium_term = acc.mean_equilibrium_term();
  r.moment_term = acc.mean_moment_term();
  r.torque_term = acc.mean_torque_term();
  r.speed_ratio = acc.mean_speed_ratio();
  r.mean_speed_m_s = acc.steps() > 0 ? mean_speed_sum / acc.steps() : 0.0;
  r.clapping = acc.clapped();
  r.fitness = total_fitness(acc.flight_fitness(r.flight_time_s), r.clapping, r.morph_error, p);
  return r;
}

}  // namespace flyer
