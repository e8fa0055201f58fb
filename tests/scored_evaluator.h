// An evaluator that flies nothing: each genome's fitness is a fixed function of its genes, so
// the tests of a run's bookkeeping (selection, checkpoints, resumes, files) take milliseconds
// and still see fitter and weaker creatures.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "evolve/evaluator.h"

namespace flyer::test {

class ScoredEvaluator : public Evaluator {
 public:
  std::vector<EvalResult> evaluate(const EvalContext& context, const std::vector<EvalTask>& tasks,
                                   const EvalProgress& progress) override {
    std::vector<EvalResult> out(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const Genome& g = tasks[i].genome;
      EvalResult& r = out[i];
      r.viable = true;
      r.end_reason = EndReason::kCompleted;
      r.flight_time_s = context.options.fitness.eval_seconds;
      // Smooth in the genes, with a peak inside their ranges: a fitter child is possible.
      r.fitness = 2.0 - std::abs(g.body_length - 0.45) - std::abs(g.cycle_period - 0.4) +
                  0.01 * static_cast<double>(g.segments.size());
      if (progress) progress(static_cast<int>(i + 1), static_cast<int>(tasks.size()));
    }
    return out;
  }
  std::string describe() const override { return "scored"; }
};

}  // namespace flyer::test
