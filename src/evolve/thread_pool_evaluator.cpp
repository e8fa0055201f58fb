#include "evolve/thread_pool_evaluator.h"

#include <algorithm>

namespace flyer {

ThreadPoolEvaluator::ThreadPoolEvaluator(int threads) {
  for (int i = 0; i < std::max(1, threads); ++i) workers_.emplace_back([this] { work(); });
}

ThreadPoolEvaluator::~ThreadPoolEvaluator() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

std::string ThreadPoolEvaluator::describe() const {
  return "threads:" + std::to_string(workers_.size());
}

std::vector<EvalResult> ThreadPoolEvaluator::evaluate(const EvalContext& context,
                                                      const std::vector<EvalTask>& tasks,
                                                      const EvalProgress& progress) {
  std::vector<EvalResult> results(tasks.size());
  if (tasks.empty()) return results;
  std::unique_lock lock(mutex_);
  context_ = &context;
  tasks_ = &tasks;
  results_ = &results;
  progress_ = &progress;
  next_ = 0;
  finished_ = 0;
  error_ = nullptr;
  ++batch_;
  wake_.notify_all();
  done_.wait(lock, [&] { return finished_ == tasks.size(); });
  tasks_ = nullptr;
  if (error_) std::rethrow_exception(error_);
  return results;
}

void ThreadPoolEvaluator::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (tasks_ != nullptr && next_ < tasks_->size()); });
    if (stop_) return;
    const std::size_t i = next_++;
    const EvalContext& context = *context_;
    const EvalTask& task = (*tasks_)[i];
    lock.unlock();
    EvalResult r;
    std::exception_ptr error;
    try {
      r = run_task(context, task);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    (*results_)[i] = r;
    if (error && !error_) error_ = error;
    ++finished_;
    if (*progress_) (*progress_)(static_cast<int>(finished_), static_cast<int>(tasks_->size()));
    if (finished_ == tasks_->size()) done_.notify_all();
  }
}

}  // namespace flyer
