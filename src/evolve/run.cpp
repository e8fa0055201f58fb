#include "evolve/run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/format.h"
#include "core/version.h"
#include "evolve/checkpoint.h"
#include "evolve/run_dir.h"

namespace flyer {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string status_line(const EvolutionState& s, int target, double rate, double eta) {
  const GenerationStats& g = s.stats.back();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "gen %d/%d  evals %lld  %.1f evals/s  ETA %s  best %.4f  mean %.4f  "
                "best flight %.1f s",
                s.generation, target, s.evaluations, rate, format_duration(eta).c_str(),
                g.best_fitness, g.mean_fitness, g.best_flight_time_s);
  return buf;
}

// config.json of a new run: the settings a reader looks for first, then the whole config.
Json new_config_file(const EvolutionConfig& c, int threads, const Evaluator& evaluator) {
  return {{"format", "flyer-run-config"},
          {"version", 1},
          {"program", std::string("flyer ") + flyer_version()},
          {"species", c.species.name},
          {"population", c.population()},
          {"grid", std::to_string(c.width) + "x" + std::to_string(c.height)},
          {"generations", c.generations},
          {"eval_seconds", c.eval.fitness.eval_seconds},
          {"substeps", c.eval.substeps == 0 ? Json("auto") : Json(c.eval.substeps)},
          {"integrator", enum_name(kIntegratorNames, c.eval.integrator)},
          {"seed", c.seed},
          {"threads", threads},
          {"evaluator", evaluator.describe()},
          {"run", evolution_config_to_json(c)}};
}

EvolutionState start_new(const RunRequest& req, Evaluator& evaluator, RunObserver& observer) {
  const EvolutionConfig& c = *req.config;
  create_run_dir(req.dir, new_config_file(c, req.threads, evaluator));
  observer.log("evolving " + std::to_string(c.population()) + " " + c.species.name +
               " creatures on a " + std::to_string(c.width) + "x" + std::to_string(c.height) +
               " grid for " + std::to_string(c.generations) + " generations, " +
               std::to_string(req.threads) + " threads, into " + req.dir.string());
  const auto t0 = Clock::now();
  EvolutionState state = start_evolution(c, evaluator, [&](int done, int total) {
    observer.show("initial population: " + std::to_string(done) + "/" + std::to_string(total) +
                  " evaluated");
  });
  save_generation(req.dir, state);
  const double seconds = std::max(seconds_since(t0), 1e-9);
  observer.log(status_line(
      state, c.generations, state.evaluations / seconds,
      initial_seconds_left(state.evaluations, seconds, c.generations, c.matings_per_generation())));
  return state;
}

EvolutionState resume(const RunRequest& req, Evaluator& evaluator, RunObserver& observer) {
  // A run killed while writing left its files under temporary names.
  remove_stale_temporaries(req.dir);
  remove_stale_temporaries(req.dir / "best");
  const auto config_path = req.dir / "config.json";
  Json config_file = parse_json(read_file(config_path), config_path.string());
  EvolutionState state;
  std::error_code ec;
  if (std::filesystem::exists(req.dir / "checkpoint.json", ec)) {
    state = read_checkpoint(req.dir);
  } else {
    // Killed before its first checkpoint: start again from the settings in config.json.
    if (!config_file.is_object() || !config_file.contains("run")) {
      throw InputError(config_path.string() +
                       ": field run: missing (not a flyer evolve run directory)");
    }
    const EvolutionConfig c = evolution_config_from_json(config_file["run"], config_path.string());
    observer.log("no checkpoint yet in " + req.dir.string() + ": starting the run again");
    state = start_evolution(c, evaluator);
  }
  if (req.generations) {
    if (*req.generations < state.generation) {
      throw InputError("--generations: " + std::to_string(*req.generations) + " is below the " +
                       std::to_string(state.generation) + " generations already run");
    }
    state.config.generations = *req.generations;
  }
  observer.log("resuming " + req.dir.string() + " at generation " +
               std::to_string(state.generation) + " of " +
               std::to_string(state.config.generations));
  // Files derived from the checkpoint may be a generation ahead of it, or missing (a run kept
  // as config.json and checkpoint.json alone, as docs/results/ keeps them): rewrite them.
  save_generation(req.dir, state);
  config_file["generations"] = state.config.generations;
  config_file["threads"] = req.threads;
  config_file["evaluator"] = evaluator.describe();
  if (!config_file.contains("resumed")) config_file["resumed"] = Json::array();
  config_file["resumed"].push_back(
      {{"at_generation", state.generation}, {"evaluator", evaluator.describe()}});
  write_file_atomically(config_path, config_file.dump(2) + "\n");
  return state;
}

}  // namespace

double estimate_seconds_left(const std::vector<GenerationStats>& stats, int target,
                             double fraction) {
  constexpr int kWindow = 10;
  double sum = 0.0;
  int n = 0;
  for (auto it = stats.rbegin(); it != stats.rend() && n < kWindow && it->generation > 0; ++it) {
    sum += it->wall_s;
    ++n;
  }
  if (n == 0) return -1.0;
  const double left = std::max(0.0, target - stats.back().generation - fraction);
  return sum / n * left;
}

double initial_seconds_left(long long evaluations, double seconds, int generations, int matings) {
  if (evaluations <= 0) return -1.0;
  return seconds / static_cast<double>(evaluations) * generations * static_cast<double>(matings);
}

RunSummary run_evolution(const RunRequest& req, Evaluator& evaluator, RunObserver& observer) {
  EvolutionState state =
      req.config ? start_new(req, evaluator, observer) : resume(req, evaluator, observer);
  const int target = state.config.generations;
  const auto run_start = Clock::now();
  const long long evals_start = state.evaluations;
  while (state.generation < target) {
    const int per_gen = state.config.matings_per_generation();
    run_generation(state, evaluator, [&](int done, int total) {
      const double rate =
          (state.evaluations - evals_start + done) / std::max(seconds_since(run_start), 1e-9);
      double eta = estimate_seconds_left(state.stats, target, done / double(std::max(total, 1)));
      if (eta < 0) {  // no generation to go by yet: this one's rate so far
        const double left = (target - state.generation - 1) * double(per_gen) + (total - done);
        eta = left / std::max(rate, 1e-9);
      }
      char buf[200];
      std::snprintf(buf, sizeof buf, "gen %d/%d  [%d/%d]  %.1f evals/s  ETA %s  best %.4f",
                    state.generation + 1, target, done, total, rate, format_duration(eta).c_str(),
                    state.stats.back().best_fitness);
      observer.show(buf);
    });
    save_generation(req.dir, state);
    const double el = seconds_since(run_start);
    const double rate = (state.evaluations - evals_start) / std::max(el, 1e-9);
    observer.log(status_line(state, target, rate,
                             std::max(0.0, estimate_seconds_left(state.stats, target))));
  }
  return {req.dir, state.generation, state.evaluations, state.best()};
}

}  // namespace flyer
