#include "evolve/evaluation.h"

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "model/development.h"
#include "model/substeps.h"
#include "sim/flight.h"

namespace flyer {

Json eval_options_to_json(const EvalOptions& o) {
  Json j = {{"fitness", fitness_params_to_json(o.fitness)},
            {"stepper", enum_name(kStepperNames, o.stepper)}};
  put_step_fields(j, {o.substeps, o.servo, o.integrator});  // absent in runs made before them
  // Absent for eq. (14), as in every run made before the choice.
  if (o.launch != Launch::kEq14) j["launch"] = enum_name(kLaunchNames, o.launch);
  if (o.launch_bank_deg != 0.0) j["launch_bank_deg"] = o.launch_bank_deg;  // absent: level
  return j;
}

EvalOptions eval_options_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  EvalOptions o;
  if (const Json* f = r.object(j, "", "fitness")) o.fitness = fitness_params_from_json(*f, source);
  if (auto s = r.choice(j, "", "stepper", kStepperNames)) o.stepper = *s;
  const StepFields step = read_step_fields(r, j);
  o.substeps = step.substeps;
  o.servo = step.servo;
  o.integrator = step.integrator;
  if (j.is_object() && j.contains("launch")) {
    if (auto l = r.choice(j, "", "launch", kLaunchNames)) o.launch = *l;
  }
  if (j.is_object() && j.contains("launch_bank_deg")) {
    o.launch_bank_deg = r.number_in(j, "", "launch_bank_deg", {-90.0, 90.0}).value_or(0.0);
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

namespace {

// What the fitness adds up over a flight of T_eval `params.eval_seconds`.
struct FitnessTally {
  FitnessTally(const FitnessParams& params, const EvalResult& start, double mass, double dt)
      : p(params), acc(params, mass, start.target_speed_m_s, dt), r(start), dt(dt) {}

  void add(const StepSample& sample) {
    acc.add(sample);
    speed_sum += sample.forward_speed;
  }

  // The result for a flight that ended as `summary` says.
  EvalResult result(const FlightSummary& summary) const {
    EvalResult out = r;
    out.end_reason = summary.end_reason;
    out.flight_time_s = acc.steps() * dt;
    out.speed_term = acc.mean_speed_term();
    out.equilibrium_term = acc.mean_equilibrium_term();
    out.moment_term = acc.mean_moment_term();
    out.torque_term = acc.mean_torque_term();
    out.speed_ratio = acc.mean_speed_ratio();
    out.mean_speed_m_s = acc.steps() > 0 ? speed_sum / acc.steps() : 0.0;
    out.clapping = acc.clapped();
    out.fitness =
        total_fitness(acc.flight_fitness(out.flight_time_s), out.clapping, out.morph_error, p);
    return out;
  }

  FitnessParams p;
  FitnessAccumulator acc;
  EvalResult r;  // what is known before the flight (and whether it stopped early)
  double dt;
  double speed_sum = 0.0;
};

}  // namespace

SimOptions evaluation_sim_options(const EvalOptions& options) {
  SimOptions sim;
  sim.seconds = options.fitness.eval_seconds;
  sim.stepper = options.stepper;
  sim.substeps = options.substeps;
  sim.servo = options.servo;
  sim.integrator = options.integrator;
  sim.start_bank_deg = options.launch_bank_deg;
  return sim;
}

int automatic_substeps(const Genome& genome, const Species& species, const EvalOptions& options) {
  SimOptions sim = evaluation_sim_options(options);
  sim.substeps = 0;
  return resolve_substeps(develop(genome, species), sim);
}

EvalResult evaluate_genome(const Genome& genome, const Species& species, const EvalOptions& options,
                           double early_threshold, FlightSummary* flight,
                           const FlightWatcher& watch, EvalPrefix* prefix) {
  const CreatureModel model = develop(genome, species);
  EvalResult r;
  r.viable = model.viable;
  if (!model.viable) {
    const FlightSummary none = simulate_flight(model, SimOptions{});  // ends at once
    if (flight != nullptr) *flight = none;
    if (prefix != nullptr) *prefix = {prefix->seconds, r, none};
    return r;
  }
  const FitnessParams& p = options.fitness;
  const Morphometrics& mm = model.morphometrics;
  r.morph_error = morphological_error(mm, species);
  r.target_speed_m_s = target_speed(mm, p.target);

  const SimOptions sim = evaluation_sim_options(options);
  const double dt = species.time_step_s;
  const int decision_step = static_cast<int>(std::llround(p.eval_seconds * p.early_fraction / dt));
  FitnessTally tally(p, r, mm.mass_kg, dt);
  // The prefix's own tally (its T_eval is shorter) and the step it ends at.
  FitnessParams prefix_params = p;
  SimOptions prefix_sim = sim;
  if (prefix != nullptr) {
    if (!(prefix->seconds <= p.eval_seconds) || std::isfinite(early_threshold)) {
      throw std::invalid_argument(
          "evaluate_genome: a prefix longer than the flight, or with early termination");
    }
    prefix_params.eval_seconds = prefix_sim.seconds = prefix->seconds;
  }
  FitnessTally prefix_tally(prefix_params, r, mm.mass_kg, dt);
  const int prefix_step = prefix != nullptr ? prefix_sim.step_count(dt) : -1;
  bool prefix_taken = false;
  const FlightSummary summary = simulate_flight(
      model, sim, nullptr,
      [&](const FlightState& state, const StepSample& sample, const FlightTally& so_far) {
        if (state.step() == 1) {  // the first step, or a flight flown again from its launch
          tally = FitnessTally(p, r, mm.mass_kg, dt);
          prefix_tally = FitnessTally(prefix_params, r, mm.mass_kg, dt);
          prefix_taken = false;
        }
        tally.add(sample);
        if (watch) watch(state);
        if (state.step() <= prefix_step) {
          prefix_tally.add(sample);
          if (state.step() == prefix_step) {
            prefix->flight = so_far.summary(state);
            prefix->eval = prefix_tally.result(prefix->flight);
            prefix_taken = true;
          }
        }
        if (state.step() == decision_step && !state.ended() &&
            stops_early(tally.acc, state.time(), r.morph_error, early_threshold, p)) {
          tally.r.early_terminated = true;
          return false;
        }
        return true;
      });
  if (flight != nullptr) *flight = summary;
  if (prefix != nullptr && !prefix_taken) {  // the flight ended before the prefix did
    prefix->flight = summary;
    prefix->eval = prefix_tally.result(summary);
  }
  return tally.result(summary);
}

}  // namespace flyer
