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
#include "evolve/mpi/mpi_run.h"
#endif

namespace flyer::cli {

namespace {

// --seed: any 64-bit number (too wide for the table's numbers, which are doubles).
std::uint64_t parse_seed(const std::string& text) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || text[0] == '-') {
    throw InputError("--seed: \"" + text + "\" is not a whole number from 0 to 2^64 - 1");
  }
  return v;
}

// "20x20" -> (20, 20).
std::pair<int, int> parse_population_grid(const std::string& text) {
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
EvolutionConfig config_from(const Args& r) {
  EvolutionConfig c;
  c.species = load_species(r.text("species"));
  int w = 20, h = 20;
  if (r.given("grid")) std::tie(w, h) = parse_population_grid(r.text("grid"));
  if (r.given("population")) {
    const int p = static_cast<int>(r.integer("population"));
    if (r.given("grid") && p != w * h) {
      throw InputError("--population: " + std::to_string(p) + " does not fit the grid " +
                       std::to_string(w) + "x" + std::to_string(h) + " (" + std::to_string(w * h) +
                       " cells)");
    }
    if (!r.given("grid")) std::tie(w, h) = grid_for(p);
  }
  c.width = w;
  c.height = h;
  c.generations = static_cast<int>(r.integer("generations"));
  c.seed = parse_seed(r.text("seed"));
  if (r.given("matings")) c.matings = static_cast<int>(r.integer("matings"));
  c.eval.fitness.eval_seconds = r.real("eval-seconds");
  c.eval.fitness.morph_penalty = r.real("morph-penalty");
  c.eval.fitness.target = enum_from_name(kTargetSpeedNames, "--target", r.text("target"));
  c.eval.fitness.mean_over =
      enum_from_name(kFitnessMeanNames, "--fitness-mean", r.text("fitness-mean"));
  c.eval.stepper = enum_from_name(kStepperNames, "--stepper", r.text("stepper"));
  c.eval.substeps = substeps_from(r);
  c.eval.servo = parse_servo(r.text("servo"));
  c.eval.integrator = parse_integrator(r.text("integrator"));
  const std::string picks = r.text("neighbour-picks");
  if (picks != "distinct" && picks != "independent") {
    throw InputError("--neighbour-picks: \"" + picks + "\" is not distinct or independent");
  }
  c.distinct_neighbours = picks == "distinct";
  c.eval.fitness.early_reference =
      enum_from_name(kEarlyReferenceOptionNames, "--early-reference", r.text("early-reference"));
  c.eval.fitness.early_percentile = r.real("early-percentile");
  c.eval.launch = enum_from_name(kLaunchNames, "--launch", r.text("launch"));
  c.eval.launch_bank_deg = r.real("launch-bank");
  return c;
}

// Progress lines of a run on stderr.
struct ProgressObserver : RunObserver {
  explicit ProgressObserver(bool quiet) : progress(quiet) {}
  Progress progress;
  void log(const std::string& line) override { progress.log(line); }
  void show(const std::string& line) override { progress.show(line); }
};

}  // namespace

int evolve_with(const Args& r, Evaluator& evaluator, int threads);

OptionTable evolve_options() {
  OptionTable table(
      "evolve",
      "--species S [--population P] [--grid WxH] --generations G [--eval-seconds E] [--seed N] "
      "[--threads T] --out DIR\n  or: flyer evolve --resume DIR [--generations G] [--threads T]",
      "Evolves creatures with the cellular genetic algorithm of SPEC sections 9 and 10. DIR "
      "receives config.json, stats.csv, best/gen_NNNN.json, hall_of_fame.json and a checkpoint "
      "after every generation; a killed run continues with --resume.");
  table.add(
      {required(text_opt("species", nullptr, "small, medium, heavy or a species file"),
                "small, medium or heavy"),
       int_opt("population", nullptr, 25, 1000000, "Individuals (default: the grid's cells, 400)"),
       text_opt("grid", nullptr, "Grid WxH, wrapping at the edges (default: 20x20)"),
       required(int_opt("generations", nullptr, 1, 1000000,
                        "Breeding generations after the initial population (total, with --resume)"),
                "the breeding generations"),
       real_opt("eval-seconds", "45", 0.01, 100000, "Evaluation time T_eval (s)"),
       text_opt("seed", "1", "Random seed"),
       int_opt("threads", nullptr, 1, 4096, "Evaluation threads (default: all cores)"),
       int_opt("matings", nullptr, 1, 1000000, "Matings per generation (default: population / 2)"),
       real_opt("morph-penalty", "1", 0, 1e6,
                "Penalty per unit of relative morphological deviation"),
       text_opt("target", "vmp", "Speed the fitness rewards: vmp or vobs"),
       text_opt(
           "fitness-mean", "evaluation",
           "Eq. (12)'s mean over all T_eval steps (evaluation) or the flown steps only (flown, "
           "the SPEC's choice; see docs/RESULTS.md)"),
       text_opt("stepper", "world", "ODE stepper: world or quick"),
       substeps_option(),
       servo_option(),
       integrator_option(),
       text_opt("neighbour-picks", "distinct",
                "A mating's three neighbour picks: distinct cells, or independent "
                "(the first runs', where the best could be replaced by its own child)"),
       text_opt("early-reference", "percentile",
                "Early termination compares against early-ratio times: percentile (of the "
                "previous generation's creatures without a morphological penalty), or "
                "least (its least fitness, the SPEC's words, negative once a creature is "
                "penalised)"),
       real_opt("early-percentile", "0.5", 0, 1,
                "The percentile for --early-reference percentile (0-1)"),
       text_opt("launch", "eq14",
                "Launch altitude: eq14 (eq. (14), higher for heavier wing loading, the "
                "article's) or fixed (the species' start_height_m for every creature; ours: "
                "at the article's setting it breeds creatures twice as heavy, docs/RESULTS.md). "
                "A fixed run's creatures keep it in their genome files"),
       evolve_launch_bank_option(),
       text_opt("evaluator", "threads",
                "Where evaluations run: threads, or mpi (under mpirun or srun)"),
       required(text_opt("out", nullptr, "New run directory"),
                "a new run directory, or --resume DIR"),
       text_opt("resume", nullptr, "Continue the run in this directory"),
       quiet_option()});
  return table;
}

int run_evolve(int argc, char** argv) {
  const OptionTable table = evolve_options();
  const Args r = table.parse(argc, argv);
  r.positionals(0, 0, "no arguments");
  const std::string backend = r.text("evaluator");
  if (backend != "threads" && backend != "mpi") {
    throw InputError("--evaluator: \"" + backend + "\" is not threads or mpi");
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // Under MPI every rank is a process of its own: one thread each unless asked.
  const int threads = r.given("threads") ? static_cast<int>(r.integer("threads"))
                      : backend == "mpi" ? 1
                                         : static_cast<int>(hw);
  const auto evolve = [&](Evaluator& evaluator) { return evolve_with(r, evaluator, threads); };
  if (backend == "mpi") {
#ifdef FLYER_HAVE_MPI
    return run_under_mpi(&argc, &argv, threads, "flyer evolve", evolve);
#else
    throw InputError(
        "--evaluator mpi: this flyer was built without MPI (configure with "
        "-DFLYER_WITH_MPI=ON and OpenMPI installed)");
#endif
  }
  ThreadPoolEvaluator pool(threads);
  return evolve(pool);
}

int evolve_with(const Args& r, Evaluator& evaluator, int threads) {
  RunRequest req;
  req.threads = threads;
  if (r.given("resume")) {
    // --evaluator may change on resume, like --threads.
    r.forbid(
        {"species", "population", "grid", "eval-seconds", "seed", "matings", "morph-penalty",
         "target", "fitness-mean", "stepper", "substeps", "servo", "integrator", "neighbour-picks",
         "early-reference", "early-percentile", "launch", "launch-bank", "out"},
        "with --resume (the run keeps its settings; only --generations, --threads and "
        "--evaluator may change)");
    req.dir = r.text("resume");
    if (r.given("generations")) req.generations = static_cast<int>(r.integer("generations"));
  } else {
    for (const char* k : {"out", "species", "generations"}) r.require(k);
    req.dir = r.text("out");
    req.config = config_from(r);
  }
  ProgressObserver observer(r.flag("quiet"));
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
