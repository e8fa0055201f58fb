// The MPI backend against the thread pool, and the measured spread of evaluation times that
// the speed-up model of docs/PERFORMANCE.md uses. Run under mpirun:
//   mpirun -np 3 bench_mpi RUN_DIR EVALS
// Rank 0 evaluates the first EVALS individuals of the run's final population through the
// MPI evaluator (best of three passes) and prints one JSON object with the rate, the master's
// own seconds per evaluation handed out, and every single evaluation's time measured alone.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "evolve/checkpoint.h"
#include "evolve/mpi/mpi_evaluator.h"

using namespace flyer;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  MpiSession session(&argc, &argv);
  if (!session.master()) return run_mpi_worker(session, 1);
  if (argc < 3) {
    std::fprintf(stderr, "usage: mpirun -np N bench_mpi RUN_DIR EVALS\n");
    session.abort(2);
  }
  const EvolutionState run = read_checkpoint(argv[1]);
  const int evals = std::min<int>(std::atoi(argv[2]), static_cast<int>(run.cells.size()));
  const EvalContext context{run.config.species, run.config.eval};
  std::vector<EvalTask> tasks;
  for (int i = 0; i < evals; ++i) tasks.push_back({run.cells[i].genome});
  double best = 1e300;
  {
    MpiEvaluator mpi(session);
    for (int pass = 0; pass < 3; ++pass) {
      const auto t0 = Clock::now();
      mpi.evaluate(context, tasks);
      best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::printf(
        "{\"species\": \"%s\", \"ranks\": %d, \"evals\": %d, \"evals_per_s\": %.3f, "
        "\"master_s_per_eval\": %.3e, \"durations_s\": [",
        run.config.species.name.c_str(), session.size(), evals, evals / best,
        mpi.master_seconds_per_evaluation());
  }
  // Every individual of the population evaluated alone, on the master (the workers are idle).
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const auto t0 = Clock::now();
    run_task(context, {run.cells[i].genome});
    std::printf("%s%.5f", i ? ", " : "", std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::printf("]}\n");
  return 0;
}
