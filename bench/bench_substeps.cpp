// The cost of converged flights (docs/PERFORMANCE.md, "Converged flights"): a run's final
// population evaluated for 45 s (no early termination) at the bare species step with the Euler
// servo, and at the default (the exact servo and the automatic sub-steps); evaluations per
// second, mean sub-steps and mean flight time of each, as one JSON line.
//   bench_substeps RUN_DIR THREADS
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "evolve/checkpoint.h"
#include "evolve/thread_pool_evaluator.h"
#include "model/development.h"
#include "model/substeps.h"

using namespace flyer;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_substeps RUN_DIR THREADS\n");
    return 2;
  }
  const EvolutionState run = read_checkpoint(argv[1]);
  ThreadPoolEvaluator pool(std::atoi(argv[2]));
  std::vector<EvalTask> tasks;
  double substeps = 0.0;
  for (const Individual& i : run.cells) {
    tasks.push_back({i.genome});
    substeps += resolve_substeps(develop(i.genome, run.config.species), SimOptions{});
  }
  std::printf("{\"species\": \"%s\", \"threads\": %s, \"creatures\": %zu, \"mean_substeps\": %.2f",
              run.config.species.name.c_str(), argv[2], tasks.size(), substeps / tasks.size());
  for (const bool bare : {true, false}) {
    EvalOptions o = run.config.eval;
    o.fitness.eval_seconds = 45.0;
    o.substeps = bare ? 1 : 0;
    o.servo = bare ? Servo::kEuler : Servo::kExact;
    double best = 1e300, flight = 0.0;
    for (int pass = 0; pass < 2; ++pass) {  // the best of two: other work only slows a pass
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<EvalResult> results = pool.evaluate({run.config.species, o}, tasks);
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      flight = 0.0;
      for (const EvalResult& r : results) flight += r.flight_time_s;
    }
    std::printf(", \"%s_evals_per_s\": %.3f, \"%s_mean_flight_s\": %.2f", bare ? "bare" : "default",
                tasks.size() / best, bare ? "bare" : "default", flight / tasks.size());
  }
  std::printf("}\n");
  return 0;
}
