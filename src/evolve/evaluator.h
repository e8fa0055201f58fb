// Where evaluations run. The genetic algorithm hands a batch of tasks to an Evaluator and gets
// the results back in the same order; it never knows whether they ran in threads, processes
// or on other machines.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/json_fields.h"
#include "evolve/evaluation.h"
#include "model/genome.h"
#include "model/species.h"

namespace flyer {

/// What every evaluation of a run shares.
struct EvalContext {
  Species species;
  EvalOptions options;
};

/// One evaluation to do.
struct EvalTask {
  Genome genome;
  double early_threshold = -std::numeric_limits<double>::infinity();
};

/// The wire forms of contexts, tasks and results (what a distributed evaluator sends).
Json eval_context_to_json(const EvalContext& c);
EvalContext eval_context_from_json(const Json& j, const std::string& source);
Json eval_task_to_json(const EvalTask& t);
EvalTask eval_task_from_json(const Json& j, const Species& species, const std::string& source);

/// Runs a task in this process: the reference every backend must match bit for bit.
EvalResult run_task(const EvalContext& context, const EvalTask& task);

/// Called after each finished evaluation with the number finished so far in the batch; may be
/// called from any thread, one call at a time.
using EvalProgress = std::function<void(int done, int total)>;

/// A backend for evaluations.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  /// Evaluates every task under `context`; result i belongs to task i.
  virtual std::vector<EvalResult> evaluate(const EvalContext& context,
                                           const std::vector<EvalTask>& tasks,
                                           const EvalProgress& progress = nullptr) = 0;
  /// A short description ("threads:2").
  virtual std::string describe() const = 0;
};

}  // namespace flyer
