// The thread-pool evaluation backend: N worker threads take tasks one at a time from a shared
// counter, so long and short evaluations balance; results land at their task's index, so the
// outcome does not depend on N.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "evolve/evaluator.h"

namespace flyer {

class ThreadPoolEvaluator : public Evaluator {
 public:
  /// `threads` workers (at least 1).
  explicit ThreadPoolEvaluator(int threads);
  ~ThreadPoolEvaluator() override;

  std::vector<EvalResult> evaluate(const EvalContext& context, const std::vector<EvalTask>& tasks,
                                   const EvalProgress& progress = nullptr) override;
  std::string describe() const override;

 private:
  void work();

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> workers_;
  // The current batch (guarded by mutex_).
  const EvalContext* context_ = nullptr;
  const std::vector<EvalTask>* tasks_ = nullptr;
  std::vector<EvalResult>* results_ = nullptr;
  const EvalProgress* progress_ = nullptr;
  std::size_t next_ = 0, finished_ = 0;
  std::uint64_t batch_ = 0;
  std::exception_ptr error_;
  bool stop_ = false;
};

}  // namespace flyer
