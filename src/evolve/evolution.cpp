#include "evolve/evolution.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string_view>

#include "core/error.h"
#include "core/hash.h"
#include "evolve/genetics.h"
#include "evolve/grid.h"
#include "evolve/selection.h"
#include "model/genome_io.h"

namespace flyer {
namespace {

constexpr double kRateStep = 0.001;     // adaptive mutation-rate step (SPEC section 10)
constexpr double kRateThreshold = 0.7;  // child beats 70% of the parents' mean fitness

std::vector<double> fitness_of(const std::vector<Individual>& cells) {
  std::vector<double> f;
  f.reserve(cells.size());
  for (const auto& c : cells) f.push_back(c.result.fitness);
  return f;
}

// Identity of a genome for the hall of fame: everything but its name and mutation rate.
std::uint64_t genome_key(const Genome& g) {
  Genome k = g;
  k.name.clear();
  k.mutation_rate = 0.0;
  return fnv1a(genome_to_text(k));
}

void add_to_hall(EvolutionState& s, const std::vector<Individual>& candidates) {
  auto& hall = s.hall_of_fame;
  // Keys once per genome: serialising is the costly part of this bookkeeping.
  std::vector<std::uint64_t> keys;
  keys.reserve(hall.size() + candidates.size());
  for (const Individual& h : hall) keys.push_back(genome_key(h.genome));
  // The list is sorted: when full, a candidate below its last entry can never make it.
  const bool full = static_cast<int>(hall.size()) >= s.config.hall_of_fame_size;
  const double worst = full ? hall.back().result.fitness : 0.0;
  for (const Individual& c : candidates) {
    if (!c.result.viable || (full && c.result.fitness < worst)) continue;
    const std::uint64_t key = genome_key(c.genome);
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    keys.push_back(key);
    hall.push_back(c);
  }
  std::stable_sort(hall.begin(), hall.end(), fitter);
  if (static_cast<int>(hall.size()) > s.config.hall_of_fame_size) {
    hall.resize(s.config.hall_of_fame_size);
  }
}

GenerationStats summarise(const EvolutionState& s, const std::vector<EvalResult>& evaluated,
                          int nonviable, double wall) {
  GenerationStats st;
  st.generation = s.generation;
  st.evaluations = s.evaluations;
  st.generation_evaluations = static_cast<int>(evaluated.size());
  const double n = static_cast<double>(s.cells.size());
  for (const Individual& c : s.cells) {
    st.mean_fitness += c.result.fitness / n;
    st.mean_flight_time_s += c.result.flight_time_s / n;
    st.mean_speed_ratio += c.result.speed_ratio / n;
    st.mean_equilibrium += c.result.equilibrium_term / n;
    st.mean_moment += c.result.moment_term / n;
    st.mean_torque += c.result.torque_term / n;
    st.mean_mutation_rate += c.genome.mutation_rate / n;
  }
  const Individual& best = s.best();
  st.best_fitness = best.result.fitness;
  st.best_flight_time_s = best.result.flight_time_s;
  st.best_speed_ratio = best.result.speed_ratio;
  for (const EvalResult& r : evaluated) {
    st.morph_errors += r.morph_error > 0.0;
    st.clapping += r.clapping;
    st.early_terminated += r.early_terminated;
  }
  st.nonviable_replaced = nonviable;
  st.wall_s = wall;
  return st;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

const Individual& EvolutionState::best() const {
  const int c = best_cell(fitness_of(cells));
  return cells[c];
}

EvolutionState start_evolution(const EvolutionConfig& config, Evaluator& evaluator,
                               const EvalProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  EvolutionState s;
  s.config = config;
  s.rng = Random(config.seed);
  const EvalContext context{config.species, config.eval};
  std::vector<EvalTask> tasks;
  for (int i = 0; i < config.population(); ++i) {
    Individual ind;
    ind.id = s.next_id++;
    ind.born = 0;
    ind.genome = random_viable_genome(config.species, s.rng);
    ind.genome.launch = config.eval.launch;  // so that its files fly it as the run does
    s.cells.push_back(ind);
    tasks.push_back({ind.genome});
  }
  const std::vector<EvalResult> results = evaluator.evaluate(context, tasks, progress);
  for (std::size_t i = 0; i < results.size(); ++i) s.cells[i].result = results[i];
  s.evaluations = static_cast<long long>(results.size());
  s.generation = 0;
  add_to_hall(s, s.cells);
  s.stats.push_back(summarise(s, results, 0, seconds_since(t0)));
  return s;
}

void run_generation(EvolutionState& s, Evaluator& evaluator, const EvalProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const EvolutionConfig& cfg = s.config;
  const Grid grid(cfg.width, cfg.height);
  const std::vector<double> fitness = fitness_of(s.cells);
  const int best = best_cell(fitness);
  std::vector<double> morph;
  for (const Individual& c : s.cells) morph.push_back(c.result.morph_error);
  const double threshold = early_threshold(fitness, morph, cfg.eval.fitness);

  // Draw every mating and child first, from the run's stream, in order.
  struct Mating {
    MatingCells cells;
    std::uint64_t parent1_id, parent2_id;
    double parents_mean;
  };
  std::vector<Mating> matings;
  std::vector<Individual> children;
  std::vector<EvalTask> tasks;
  int nonviable = 0;
  for (int k = 0; k < cfg.matings_per_generation(); ++k) {
    const MatingCells mc = draw_mating(grid, fitness, best, s.rng, cfg.distinct_neighbours);
    const Individual& p1 = s.cells[mc.parent1];
    const Individual& p2 = s.cells[mc.parent2];
    Genome child = s.rng.chance(0.5) ? crossover(p1.genome, p2.genome, cfg.species, s.rng)
                                     : graft(p1.genome, p2.genome, cfg.species, s.rng);
    const double rate = 0.5 * (p1.genome.mutation_rate + p2.genome.mutation_rate);
    child.mutation_rate = rate;
    mutate(child, cfg.species, s.rng);
    if (!is_viable(child, cfg.species)) {
      child = random_viable_genome(cfg.species, s.rng);
      child.mutation_rate = rate;
      ++nonviable;
    }
    child.launch = cfg.eval.launch;
    matings.push_back({mc, p1.id, p2.id, 0.5 * (p1.result.fitness + p2.result.fitness)});
    Individual ind;
    ind.id = s.next_id++;
    ind.born = s.generation + 1;
    ind.genome = child;
    children.push_back(ind);
    tasks.push_back({child, threshold});
  }

  const std::vector<EvalResult> results =
      evaluator.evaluate({cfg.species, cfg.eval}, tasks, progress);
  for (std::size_t k = 0; k < results.size(); ++k) children[k].result = results[k];

  // Apply in the order drawn: the parents' rates move, then the child takes its cell.
  for (std::size_t k = 0; k < matings.size(); ++k) {
    const Mating& m = matings[k];
    const double delta =
        children[k].result.fitness > kRateThreshold * m.parents_mean ? kRateStep : -kRateStep;
    for (auto [cell, id] :
         {std::pair{m.cells.parent1, m.parent1_id}, std::pair{m.cells.parent2, m.parent2_id}}) {
      Individual& p = s.cells[cell];
      if (p.id == id) p.genome.mutation_rate = std::clamp(p.genome.mutation_rate + delta, 0.0, 1.0);
    }
    s.cells[m.cells.replaced] = children[k];
  }
  s.evaluations += static_cast<long long>(results.size());
  s.generation += 1;
  add_to_hall(s, children);
  s.stats.push_back(summarise(s, results, nonviable, seconds_since(t0)));
}

// --- serialisation ---------------------------------------------------------------------

Json evolution_config_to_json(const EvolutionConfig& c) {
  Json j = {{"species", species_to_text(c.species)},
            {"width", c.width},
            {"height", c.height},
            {"population", c.population()},
            {"generations", c.generations},
            {"seed", c.seed},
            {"matings_per_generation", c.matings_per_generation()},
            {"eval", eval_options_to_json(c.eval)},
            {"hall_of_fame_size", c.hall_of_fame_size},
            {"distinct_neighbours", c.distinct_neighbours}};
  // Only for a species read from a file, so the config of a built-in species keeps its bytes.
  if (!c.species.file.empty()) j["species_file"] = c.species.file;
  return j;
}

EvolutionConfig evolution_config_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  EvolutionConfig c;
  const auto species = r.string(j, "", "species");
  c.width = static_cast<int>(r.integer(j, "", "width").value_or(0));
  c.height = static_cast<int>(r.integer(j, "", "height").value_or(0));
  c.generations = static_cast<int>(r.integer(j, "", "generations").value_or(0));
  const Json* seed = r.member(j, "", "seed");
  if (seed != nullptr && !seed->is_number_unsigned()) r.problem("seed", "expected an integer >= 0");
  c.matings = static_cast<int>(r.integer(j, "", "matings_per_generation").value_or(0));
  c.hall_of_fame_size = static_cast<int>(r.integer(j, "", "hall_of_fame_size").value_or(20));
  const Json* eval = r.object(j, "", "eval");
  // Runs made before this was a choice drew the neighbour picks independently.
  c.distinct_neighbours = false;
  if (j.is_object() && j.contains("distinct_neighbours")) {
    const Json& d = j["distinct_neighbours"];
    if (!d.is_boolean()) r.problem("distinct_neighbours", "expected true or false");
    c.distinct_neighbours = d.is_boolean() && d.get<bool>();
  }
  if (c.width < 5 || c.height < 5) r.problem("width", "the grid must be at least 5 x 5");
  r.throw_if_problems();
  c.seed = seed->get<std::uint64_t>();
  c.species = parse_species(*species, source + " (species)");
  if (j.contains("species_file")) {
    const auto file = r.string(j, "", "species_file");
    r.throw_if_problems();
    c.species.file = file.value_or("");
  }
  c.eval = eval_options_from_json(*eval, source + " (eval)");
  return c;
}

bool fitter(const Individual& a, const Individual& b) {
  if (a.result.fitness != b.result.fitness) return a.result.fitness > b.result.fitness;
  return a.id < b.id;
}

Json individual_to_json(const Individual& i) {
  return {{"id", i.id},
          {"born", i.born},
          {"result", eval_result_to_json(i.result)},
          {"genome", genome_to_json(i.genome)}};
}

Individual individual_from_json(const Json& j, const Species& species, const std::string& source) {
  FieldReader r(source);
  Individual i;
  const Json* id = r.member(j, "", "id");
  if (id != nullptr && !id->is_number_unsigned()) r.problem("id", "expected an integer >= 0");
  i.born = static_cast<int>(r.integer(j, "", "born").value_or(0));
  const Json* result = r.object(j, "", "result");
  const Json* genome = r.object(j, "", "genome");
  r.throw_if_problems();
  i.id = id->get<std::uint64_t>();
  i.result = eval_result_from_json(*result, source + " (result)");
  i.genome = parse_genome(genome->dump(), source + " (genome)", species);
  return i;
}

namespace {

void read_stat(FieldReader& r, const Json& j, const char* key, int& out) {
  out = static_cast<int>(r.integer(j, "", key).value_or(0));
}
void read_stat(FieldReader& r, const Json& j, const char* key, long long& out) {
  out = r.integer(j, "", key).value_or(0);
}
void read_stat(FieldReader& r, const Json& j, const char* key, double& out) {
  out = r.number(j, "", key).value_or(0.0);
}

}  // namespace

std::string stats_csv_header() {
  std::string h;
#define FLYER_STATS_NAME(type, name, format, doc) h += (h.empty() ? "" : ",") + std::string(#name);
  FLYER_GENERATION_STATS_FIELDS(FLYER_STATS_NAME)
#undef FLYER_STATS_NAME
  return h + "\n";
}

std::string stats_csv_row(const GenerationStats& s, bool with_wall) {
  std::string row;
  char buf[64];
#define FLYER_STATS_CELL(type, name, format, doc)         \
  if (!row.empty()) row += ",";                           \
  if (std::string_view(#name) != "wall_s" || with_wall) { \
    std::snprintf(buf, sizeof buf, format, s.name);       \
    row += buf;                                           \
  }
  FLYER_GENERATION_STATS_FIELDS(FLYER_STATS_CELL)
#undef FLYER_STATS_CELL
  return row + "\n";
}

Json generation_stats_to_json(const GenerationStats& s) {
  Json j = Json::object();
#define FLYER_STATS_JSON(type, name, format, doc) j[#name] = s.name;
  FLYER_GENERATION_STATS_FIELDS(FLYER_STATS_JSON)
#undef FLYER_STATS_JSON
  return j;
}

GenerationStats generation_stats_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  GenerationStats s;
#define FLYER_STATS_READ(type, name, format, doc) read_stat(r, j, #name, s.name);
  FLYER_GENERATION_STATS_FIELDS(FLYER_STATS_READ)
#undef FLYER_STATS_READ
  r.throw_if_problems();
  return s;
}

Json hall_of_fame_to_json(const EvolutionState& s) {
  Json list = Json::array();
  int rank = 1;
  for (const Individual& i : s.hall_of_fame) {
    Json j = individual_to_json(i);
    j["rank"] = rank++;
    list.push_back(j);
  }
  return {{"format", "flyer-hall-of-fame"},
          {"version", 1},
          {"species", s.config.species.name},
          {"generation", s.generation},
          {"individuals", list}};
}

std::uint64_t state_fingerprint(const EvolutionState& s) {
  Fnv1a h;
  for (const GenerationStats& st : s.stats) h.add(stats_csv_row(st, false));
  h.add(hall_of_fame_to_json(s).dump());
  for (const Individual& i : s.cells) h.add(individual_to_json(i).dump());
  h.add(s.rng.state());
  return h.value();
}

}  // namespace flyer
