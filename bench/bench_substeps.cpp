// The cost of converged flights (docs/PERFORMANCE.md, "Converged flights"): a run's final
// population evaluated for 45 s (no early termination) three ways, in one run: *bare* (one
// sub-step, the Euler servo, the explicit step: the first runs' physics), *explicit* (issue
// 10's default: the exact servo, the explicit step at its automatic sub-steps) and *default*
// (the corrected step at its automatic sub-steps). Evaluations per second, mean sub-steps and
// mean flight time of each, as one JSON line.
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
  for (const Individual& i : run.cells) tasks.push_back({i.genome});
  std::printf("{\"species\": \"%s\", \"threads\": %s, \"creatures\": %zu",
              run.config.species.name.c_str(), argv[2], tasks.size());
  struct Way {
    const char* name;
    int substeps;
    Servo servo;
    Integrator integrator;
  };
  for (const Way& w : {Way{"bare", 1, Servo::kEuler, Integrator::kExplicit},
                       Way{"explicit", 0, Servo::kExact, Integrator::kExplicit},
                       Way{"default", 0, Servo::kExact, Integrator::kCorrected}}) {
    EvalOptions o = run.config.eval;
    o.fitness.eval_seconds = 45.0;
    o.substeps = w.substeps;
    o.servo = w.servo;
    o.integrator = w.integrator;
    double substeps = 0.0;
    for (const EvalTask& t : tasks) {
      substeps += w.substeps > 0 ? w.substeps : automatic_substeps(t.genome, run.config.species, o);
    }
    double best = 1e300, flight = 0.0;
    for (int pass = 0; pass < 2; ++pass) {  // the best of two: other work only slows a pass
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<EvalResult> results = pool.evaluate({run.config.species, o}, tasks);
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      flight = 0.0;
      for (const EvalResult& r : results) flight += r.flight_time_s;
    }
    std::printf(
        ", \"%s_mean_substeps\": %.2f, \"%s_evals_per_s\": %.3f, \"%s_mean_flight_s\": %.2f",
        w.name, substeps / tasks.size(), w.name, tasks.size() / best, w.name,
        flight / tasks.size());
  }
  std::printf("}\n");
  return 0;
}
