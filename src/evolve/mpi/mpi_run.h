// A whole MPI run in one call: the session, the worker ranks' service, and the master's
// evaluator, so a command only picks the backend.
#pragma once

#include <functional>

#include "evolve/evaluator.h"

namespace flyer {

/// Runs `master` on rank 0 with an MpiEvaluator over the other ranks, each of which evaluates
/// with `threads` threads until the master is done; returns the rank's exit status. Throws
/// InputError with fewer than 2 ranks. An error on any rank ends every rank (exit 2 for an
/// InputError on the master, 1 otherwise) after printing it with `program`'s name, since the
/// other ranks would wait for messages that will not come.
int run_under_mpi(int* argc, char*** argv, int threads, const char* program,
                  const std::function<int(Evaluator&)>& master);

}  // namespace flyer
