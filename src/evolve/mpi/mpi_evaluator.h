// The MPI evaluation backend (flyer_mpi): rank 0 runs the genetic algorithm and hands out
// evaluations; every other rank evaluates. Plugged in behind the Evaluator interface, so the
// algorithm does not know it is distributed, and bit-identical to the thread pool: messages
// carry the serialised context, genomes and results (doubles in shortest round-trip form).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "evolve/evaluator.h"

namespace flyer {

/// MPI_Init on construction, MPI_Finalize on destruction; errors return rather than abort,
/// so a lost rank ends the run with a message.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool master() const { return rank_ == 0; }
  /// Ends every rank now (after a fatal error), with `code`.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

/// The master's side. Work goes out one message at a time to whichever worker is free: a
/// worker with T threads is given T evaluations at once.
class MpiEvaluator : public Evaluator {
 public:
  explicit MpiEvaluator(MpiSession& session);
  ~MpiEvaluator() override;  // tells the workers to stop

  std::vector<EvalResult> evaluate(const EvalContext& context, const std::vector<EvalTask>& tasks,
                                   const EvalProgress& progress = nullptr) override;
  std::string describe() const override;

  /// Seconds of the master's own work per evaluation handed out (serialising, sending,
  /// receiving, parsing), in CPU time of the master thread, over every batch so far.
  double master_seconds_per_evaluation() const;

 private:
  void greet();
  MpiSession& session_;
  std::vector<int> slots_;                 // threads of each worker (index: rank)
  std::vector<std::string> sent_context_;  // the context each worker holds (index: rank)
  bool greeted_ = false;
  double master_seconds_ = 0.0;
  long long handed_out_ = 0;
};

/// A worker's whole life: announce its threads, evaluate what comes, until told to stop.
/// Returns 0 after a stop; throws std::runtime_error if the master is lost.
int run_mpi_worker(MpiSession& session, int threads);

}  // namespace flyer
