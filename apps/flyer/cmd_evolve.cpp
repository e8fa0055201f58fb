#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "evolve/checkpoint.h"
#include "evolve/evolution.h"
#include "evolve/run.h"
#include "evolve/thread_pool_evaluator.h"
#include "model/species.h"
#include "progress.h"
#ifdef FLYER_HAVE_MPI
#include "evolve/mpi/mpi_evaluator.h"
#endif

namespace flyer::cli {

namespace {

int parse_count(const cxxopts::ParseResult& r, const char* name, int lo, int hi) {
  const long long v = r[name].as<long long>();
  if (v < lo || v > hi) {
    throw InputError(std::string("--") + name + ": " + std::to_string(v) + " is out of range [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

// "20x20" -> (20, 20).
std::pair<int, int> parse_grid(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 5 || h < 5 || w > 1000 || h > 1000) {
    throw InputError("--grid: \"" + text + "\" is not WxH with both sides from 5 to 1000");
  }
  return {w, h};
}

// The most nearly square grid of `population` cells with both sides >= 5.
std::pair<int, int> grid_for(int population) {
  for (int w = static_cast<int>(std::sqrt(static_cast<double>(population))); w >= 5; --w) {
    if (population % w == 0 && population / w >= 5) return {population / w, w};
  }
  throw InputError("--population: " + std::to_string(population) +
                   " cells do not form a grid with both sides at least 5 (give --grid WxH)");
}

// The settings of a new run from the options (ranges checked here, once).
EvolutionConfig config_from(const cxxopts::ParseResult& r) {
  EvolutionConfig c;
  c.species = load_species(r["species"].as<std::string>());
  int w = 20, h = 20;
  if (r.count("grid")) std::tie(w, h) = parse_grid(r["grid"].as<std::string>());
  if (r.count("population")) {
    const int p = parse_count(r, "population", 25, 1000000);
    if (r.count("grid") && p != w * h) {
      throw InputError("--population: " + std::to_string(p) + " does not fit the grid " +
                       std::to_string(w) + "x" + std::to_string(h) + " (" + std::to_string(w * h) +
                       " cells)");
    }
    if (!r.count("grid")) std::tie(w, h) = grid_for(p);
  }
  c.width = w;
  c.height = h;
  c.generations = parse_count(r, "generations", 1, 1000000);
  c.seed = r["seed"].as<unsigned long long>();
  if (r.count("matings")) c.matings = parse_count(r, "matings", 1, 1000000);
  c.eval.fitness.eval_seconds = r["eval-seconds"].as<double>();
  require_range("eval-seconds", c.eval.fitness.eval_seconds, 0.01, 100000);
  c.eval.fitness.morph_penalty = r["morph-penalty"].as<double>();
  require_range("morph-penalty", c.eval.fitness.morph_penalty, 0, 1e6);
  c.eval.fitness.target =
      enum_from_name(kTargetSpeedNames, "--target", r["target"].as<std::string>());
  c.eval.fitness.mean_over =
      enum_from_name(kFitnessMeanNames, "--fitness-mean", r["fitness-mean"].as<std::string>());
  c.eval.stepper = enum_from_name(kStepperNames, "--stepper", r["stepper"].as<std::string>());
  c.eval.substeps = parse_substeps(r["substeps"].as<std::string>());
  c.eval.servo = parse_servo(r["servo"].as<std::string>());
  const std::string picks = r["neighbour-picks"].as<std::string>();
  if (picks != "distinct" && picks != "independent") {
    throw InputError("--neighbour-picks: \"" + picks + "\" is not distinct or independent");
  }
  c.distinct_neighbours = picks == "distinct";
  c.eval.fitness.early_reference = enum_from_name(kEarlyReferenceOptionNames, "--early-reference",
                                                  r["early-reference"].as<std::string>());
  c.eval.fitness.early_percentile = r["early-percentile"].as<double>();
  require_range("early-percentile", c.eval.fitness.early_percentile, 0, 1);
  return c;
}

// Progress lines of a run on stderr.
struct ProgressObserver : RunObserver {
  Progress progress;
  void log(const std::string& line) override { progress.log(line); }
  void show(const std::string& line) override { progress.show(line); }
};

}  // namespace

int evolve_with(const cxxopts::ParseResult& r, Evaluator& evaluator, int threads);

int run_evolve(int argc, char** argv) {
  auto options = make_options(
      "evolve",
      "--species S [--population P] [--grid WxH] --generations G [--eval-seconds E] [--seed N] "
      "[--threads T] --out DIR\n  or: flyer evolve --resume DIR [--generations G] [--threads T]",
      "Evolves creatures with the cellular genetic algorithm of SPEC sections 9 and 10. DIR "
      "receives config.json, stats.csv, best/gen_NNNN.json, hall_of_fame.json and a checkpoint "
      "after every generation; a killed run continues with --resume.");
  options.add_options()("species", "small, medium, heavy or a species file",
                        cxxopts::value<std::string>())(
      "population", "Individuals (default: the grid's cells, 400)", cxxopts::value<long long>())(
      "grid", "Grid WxH, wrapping at the edges (default 20x20)", cxxopts::value<std::string>())(
      "generations", "Breeding generations after the initial population (total, with --resume)",
      cxxopts::value<long long>())("eval-seconds", "Evaluation time T_eval (s)",
                                   cxxopts::value<double>()->default_value("45"))(
      "seed", "Random seed", cxxopts::value<unsigned long long>()->default_value("1"))(
      "threads", "Evaluation threads (default: all cores)", cxxopts::value<long long>())(
      "matings", "Matings per generation (default: population / 2)", cxxopts::value<long long>())(
      "morph-penalty", "Penalty per unit of relative morphological deviation",
      cxxopts::value<double>()->default_value("1"))(
      "target", "Speed the fitness rewards: vmp or vobs",
      cxxopts::value<std::string>()->default_value("vmp"))(
      "fitness-mean",
      "Eq. (12)'s mean over all T_eval steps (evaluation) or the flown steps only (flown, "
      "the SPEC's choice; see docs/RESULTS.md)",
      cxxopts::value<std::string>()->default_value("evaluation"))(
      "stepper", "ODE stepper: world or quick",
      cxxopts::value<std::string>()->default_value("world"))(
      "substeps", "Physics sub-steps per species step: auto (the converged default) or 1 to 1000",
      cxxopts::value<std::string>()->default_value("auto"))(
      "servo", "Joint servo integration: exact (the default) or euler (the first runs')",
      cxxopts::value<std::string>()->default_value("exact"))(
      "neighbour-picks",
      "A mating's three neighbour picks: distinct cells (the default) or independent (the "
      "first runs', where the best could be replaced by its own child)",
      cxxopts::value<std::string>()->default_value("distinct"))(
      "early-reference",
      "Early termination compares against early-ratio times: percentile (of the previous "
      "generation's creatures without a morphological penalty; the default) or least (its "
      "least fitness, the SPEC's words, negative once a creature is penalised)",
      cxxopts::value<std::string>()->default_value("percentile"))(
      "early-percentile", "The percentile for --early-reference percentile (0-1)",
      cxxopts::value<double>()->default_value("0.5"))(
      "evaluator", "Where evaluations run: threads, or mpi (under mpirun or srun)",
      cxxopts::value<std::string>()->default_value("threads"))("out", "New run directory",
                                                               cxxopts::value<std::string>())(
      "resume", "Continue the run in this directory", cxxopts::value<std::string>());
  const auto r = parse(options, argc, argv);
  positionals(r, 0, 0, "no arguments");
  const std::string backend = r["evaluator"].as<std::string>();
  if (backend != "threads" && backend != "mpi") {
    throw InputError("--evaluator: \"" + backend + "\" is not threads or mpi");
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // Under MPI every rank is a process of its own: one thread each unless asked.
  const int threads = r.count("threads") ? parse_count(r, "threads", 1, 4096)
                      : backend == "mpi" ? 1
                                         : static_cast<int>(hw);
#ifdef FLYER_HAVE_MPI
  // Declared first, so destroyed last: the evaluator tells the workers to stop before
  // MPI_Finalize.
  std::unique_ptr<MpiSession> mpi;
#endif
  std::unique_ptr<Evaluator> evaluator_ptr;
#ifdef FLYER_HAVE_MPI
  if (backend == "mpi") {
    mpi = std::make_unique<MpiSession>(&argc, &argv);
    if (mpi->size() < 2) {
      throw InputError(
          "--evaluator mpi needs at least 2 ranks, a master and a worker: start it "
          "with mpirun -np N (N >= 2) or srun");
    }
    if (!mpi->master()) {
      try {
        return run_mpi_worker(*mpi, threads);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "flyer evolve: rank %d: %s\n", mpi->rank(), e.what());
        mpi->abort(1);
      }
    }
    evaluator_ptr = std::make_unique<MpiEvaluator>(*mpi);
  }
#else
  if (backend == "mpi") {
    throw InputError(
        "--evaluator mpi: this flyer was built without MPI (configure with "
        "-DFLYER_WITH_MPI=ON and OpenMPI installed)");
  }
#endif
  if (!evaluator_ptr) evaluator_ptr = std::make_unique<ThreadPoolEvaluator>(threads);
  try {
    return evolve_with(r, *evaluator_ptr, threads);
  } catch (const std::exception& e) {
#ifdef FLYER_HAVE_MPI
    if (mpi) {
      // The workers wait for work that will not come: end them all.
      std::fprintf(stderr, "flyer evolve: %s\n", e.what());
      mpi->abort(dynamic_cast<const InputError*>(&e) != nullptr ? 2 : 1);
    }
#endif
    throw;
  }
}

int evolve_with(const cxxopts::ParseResult& r, Evaluator& evaluator, int threads) {
  RunRequest req;
  req.threads = threads;
  if (r.count("resume")) {
    for (const char* k : {"species", "population", "grid", "eval-seconds", "seed", "matings",
                          "morph-penalty", "target", "fitness-mean", "stepper", "substeps", "servo",
                          "neighbour-picks", "early-reference", "early-percentile", "out"}) {
      // --evaluator may change on resume, like --threads.
      if (r.count(k)) {
        throw InputError(std::string("--") + k +
                         ": not allowed with --resume (the run keeps its settings; only "
                         "--generations, --threads and --evaluator may change)");
      }
    }
    req.dir = r["resume"].as<std::string>();
    if (r.count("generations")) req.generations = parse_count(r, "generations", 1, 1000000);
  } else {
    if (!r.count("out")) throw InputError("--out: required (a new run directory), or --resume DIR");
    if (!r.count("species")) throw InputError("--species: required (small, medium or heavy)");
    if (!r.count("generations")) throw InputError("--generations: required");
    req.dir = r["out"].as<std::string>();
    req.config = config_from(r);
  }
  ProgressObserver observer;
  const RunSummary s = run_evolution(req, evaluator, observer);
  observer.progress.finish();
  std::printf(
      "%s: %d generations, %lld evaluations; best fitness %.4f (flight %.1f s, V/V_mp %.2f)\n",
      s.dir.c_str(), s.generations, s.evaluations, s.best.result.fitness,
      s.best.result.flight_time_s, s.best.result.speed_ratio);
  std::printf("  stats: %s\n  best genomes: %s\n  hall of fame: %s\n",
              (s.dir / "stats.csv").c_str(), (s.dir / "best").c_str(),
              (s.dir / "hall_of_fame.json").c_str());
  return 0;
}

}  // namespace flyer::cli
