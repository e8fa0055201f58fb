// A run of `flyer evolve` from start to finish: a new run directory or a resumed one, its
// generations, a checkpoint after each, and what it reports on the way. The command only
// parses options into a RunRequest and prints the RunSummary.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "evolve/evaluator.h"
#include "evolve/evolution.h"

namespace flyer {

/// What to run: a new run (`config` set) into `dir`, or the run in `dir` resumed.
struct RunRequest {
  std::filesystem::path dir;
  std::optional<EvolutionConfig> config;  ///< A new run: its settings. Empty: resume `dir`.
  std::optional<int> generations;         ///< Resume only: a new total of generations.
  int threads = 1;  ///< Recorded in config.json (results do not depend on it).
};

/// Where a run reports: permanent lines, and a status line redrawn while a generation runs.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void log(const std::string& line) = 0;
  virtual void show(const std::string& line) = 0;
};

struct RunSummary {
  std::filesystem::path dir;
  int generations = 0;
  long long evaluations = 0;
  Individual best;
};

/// Seconds until generation `target`, with `fraction` of the next generation done: the mean wall
/// time of the last ten generations (fewer in a young run; the initial population does not
/// count) times the generations left. Flights lengthen as a population learns to fly, so recent
/// generations foretell the next ones better than the mean since the run started (at each of
/// generations 10-149 of the six runs that reached 150 in docs/results/article/*/stats.csv, 1.78
/// times too long or short on geometric average, against 2.11). Negative before any generation.
double estimate_seconds_left(const std::vector<GenerationStats>& stats, int target,
                             double fraction = 0.0);

/// Generation 0's seconds until generation `generations`, with no generation to go by: the
/// initial population's `evaluations` took `seconds`, and each generation evaluates `matings`
/// children at that rate.
double initial_seconds_left(long long evaluations, double seconds, int generations, int matings);

/// Runs the request to its last generation, saving every generation (SPEC section 10).
/// InputError for a directory that is not a run, or settings that do not fit it.
RunSummary run_evolution(const RunRequest& request, Evaluator& evaluator, RunObserver& observer);

}  // namespace flyer
