// Evaluation throughput of the thread-pool backend and the genetic algorithm's own cost.
//   bench_evolve RUN_DIR THREADS EVALS
// Evaluates the first EVALS individuals of the run's final population (real, evolved
// creatures, so flight lengths are those of a late generation) on THREADS threads; then runs
// one breeding generation of that population and splits its time into evaluation and the GA's
// bookkeeping (best of three passes for the evaluations); then one generation of the article's
// setting (a 20 x 20 grid, 200 matings) made of the same creatures tiled four times. Prints one
// JSON object.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "evolve/checkpoint.h"
#include "evolve/evolution.h"
#include "evolve/thread_pool_evaluator.h"

using namespace flyer;
using Clock = std::chrono::steady_clock;

namespace {

// Times the evaluations it forwards, so the rest of a generation is the GA's bookkeeping.
class TimedEvaluator : public Evaluator {
 public:
  explicit TimedEvaluator(Evaluator& inner) : inner_(inner) {}
  std::vector<EvalResult> evaluate(const EvalContext& c, const std::vector<EvalTask>& t,
                                   const EvalProgress& p) override {
    const auto t0 = Clock::now();
    auto r = inner_.evaluate(c, t, p);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  std::string describe() const override { return inner_.describe(); }
  double seconds = 0.0;

 private:
  Evaluator& inner_;
};

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_evolve RUN_DIR THREADS EVALS\n");
    return 2;
  }
  const EvolutionState run = read_checkpoint(argv[1]);
  const int threads = std::atoi(argv[2]);
  const int evals = std::min<int>(std::atoi(argv[3]), static_cast<int>(run.cells.size()));
  ThreadPoolEvaluator pool(threads);
  const EvalContext context{run.config.species, run.config.eval};

  std::vector<EvalTask> tasks;
  double flight = 0.0;
  for (int i = 0; i < evals; ++i) tasks.push_back({run.cells[i].genome});
  // The best of three passes: the machine's other work only ever slows a pass down.
  double eval_s = 1e300;
  std::vector<EvalResult> results;
  for (int pass = 0; pass < 3; ++pass) {
    const auto t0 = Clock::now();
    results = pool.evaluate(context, tasks);
    eval_s = std::min(eval_s, since(t0));
  }
  for (const auto& r : results) flight += r.flight_time_s;

  // One breeding generation of the run itself.
  EvolutionState state = run;
  TimedEvaluator timed(pool);
  auto t0 = Clock::now();
  run_generation(state, timed);
  const double generation_s = since(t0);

  // One generation of the article's setting: 400 creatures, 200 matings.
  EvolutionState big = run;
  big.config.width = 20;
  big.config.height = 20;
  big.config.matings = 0;
  big.cells.clear();
  for (int k = 0; k < 4; ++k) {
    for (const Individual& i : run.cells) big.cells.push_back(i);
  }
  TimedEvaluator big_timed(pool);
  t0 = Clock::now();
  run_generation(big, big_timed);
  const double big_s = since(t0);

  std::printf(
      "{\"species\": \"%s\", \"generation\": %d, \"threads\": %d, \"evals\": %d, "
      "\"evals_per_s\": %.3f, \"mean_flight_s\": %.2f, \"generation_s\": %.3f, "
      "\"generation_eval_s\": %.3f, \"bookkeeping_fraction\": %.5f, \"article_generation_s\": "
      "%.3f, "
      "\"article_generation_evals\": %d, \"article_ga_s\": %.5f}\n",
      run.config.species.name.c_str(), run.generation, threads, evals, evals / eval_s,
      flight / evals, generation_s, timed.seconds, (generation_s - timed.seconds) / generation_s,
      big_s, big.stats.back().generation_evaluations, big_s - big_timed.seconds);
  return 0;
}
