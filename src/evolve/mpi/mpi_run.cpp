#include "evolve/mpi/mpi_run.h"

#include <cstdio>
#include <exception>

#include "core/error.h"
#include "evolve/mpi/mpi_evaluator.h"

namespace flyer {

int run_under_mpi(int* argc, char*** argv, int threads, const char* program,
                  const std::function<int(Evaluator&)>& master) {
  MpiSession session(argc, argv);
  if (session.size() < 2) {
    throw InputError(
        "--evaluator mpi needs at least 2 ranks, a master and a worker: start it "
        "with mpirun -np N (N >= 2) or srun");
  }
  if (!session.master()) {
    try {
      return run_mpi_worker(session, threads);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: rank %d: %s\n", program, session.rank(), e.what());
      session.abort(1);
    }
  }
  // Destroyed before the session: it tells the workers to stop before MPI_Finalize.
  MpiEvaluator evaluator(session);
  try {
    return master(evaluator);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    session.abort(dynamic_cast<const InputError*>(&e) != nullptr ? 2 : 1);
  }
}

}  // namespace flyer
