#include "evolve/checkpoint.h"

#include "core/atomic_file.h"
#include "core/error.h"

namespace flyer {

Json checkpoint_to_json(const EvolutionState& s) {
  Json cells = Json::array(), hall = Json::array(), stats = Json::array();
  for (const Individual& i : s.cells) cells.push_back(individual_to_json(i));
  for (const Individual& i : s.hall_of_fame) hall.push_back(individual_to_json(i));
  for (const GenerationStats& g : s.stats) stats.push_back(generation_stats_to_json(g));
  return {{"format", "flyer-checkpoint"},
          {"version", 1},
          {"config", evolution_config_to_json(s.config)},
          {"generation", s.generation},
          {"next_id", s.next_id},
          {"evaluations", s.evaluations},
          {"random_state", s.rng.state()},
          {"population", cells},
          {"hall_of_fame", hall},
          {"stats", stats}};
}

EvolutionState checkpoint_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  r.expect_format(j, "flyer-checkpoint", 1);
  r.throw_if_problems();
  EvolutionState s;
  const Json* config = r.object(j, "", "config");
  s.generation = static_cast<int>(r.integer(j, "", "generation").value_or(-1));
  const Json* next_id = r.member(j, "", "next_id");
  s.evaluations = r.integer(j, "", "evaluations").value_or(0);
  const auto rng = r.string(j, "", "random_state");
  const Json* cells = r.member(j, "", "population");
  const Json* hall = r.member(j, "", "hall_of_fame");
  const Json* stats = r.member(j, "", "stats");
  for (const auto& [key, v] : {std::pair{"population", cells}, std::pair{"hall_of_fame", hall},
                               std::pair{"stats", stats}}) {
    if (v != nullptr && !v->is_array()) r.problem(key, "expected an array");
  }
  if (next_id != nullptr && !next_id->is_number_unsigned())
    r.problem("next_id", "expected an integer");
  if (rng && !s.rng.set_state(*rng)) r.problem("random_state", "expected four 64-bit words");
  r.throw_if_problems();
  s.config = evolution_config_from_json(*config, source + " (config)");
  s.next_id = next_id->get<std::uint64_t>();
  for (std::size_t i = 0; i < cells->size(); ++i) {
    s.cells.push_back(individual_from_json((*cells)[i], s.config.species,
                                           source + " (population[" + std::to_string(i) + "])"));
  }
  for (std::size_t i = 0; i < hall->size(); ++i) {
    s.hall_of_fame.push_back(individual_from_json(
        (*hall)[i], s.config.species, source + " (hall_of_fame[" + std::to_string(i) + "])"));
  }
  // A run's creatures start as it launches them; checkpoints from before genomes carried
  // their launch hold eq14 ones.
  for (auto* list : {&s.cells, &s.hall_of_fame}) {
    for (Individual& i : *list) i.genome.launch = s.config.eval.launch;
  }
  for (std::size_t i = 0; i < stats->size(); ++i) {
    s.stats.push_back(
        generation_stats_from_json((*stats)[i], source + " (stats[" + std::to_string(i) + "])"));
  }
  if (static_cast<int>(s.cells.size()) != s.config.population()) {
    throw InputError(source + ": field population: " + std::to_string(s.cells.size()) +
                     " individuals, the grid has " + std::to_string(s.config.population()));
  }
  if (static_cast<int>(s.stats.size()) != s.generation + 1) {
    throw InputError(source + ": field stats: " + std::to_string(s.stats.size()) +
                     " rows for generation " + std::to_string(s.generation));
  }
  return s;
}

void write_checkpoint(const std::filesystem::path& dir, const EvolutionState& state) {
  write_file_atomically(dir / "checkpoint.json", checkpoint_to_json(state).dump() + "\n");
}

EvolutionState read_checkpoint(const std::filesystem::path& dir) {
  const auto path = dir / "checkpoint.json";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path.string() + ": no checkpoint (is " + dir.string() +
                     " a run directory of flyer evolve?)");
  }
  const std::string text = read_file(path);
  return checkpoint_from_json(parse_json(text, path.string()), path.string());
}

std::vector<EvolutionState> read_runs_of_one_species(const std::vector<std::string>& dirs) {
  std::vector<EvolutionState> states;
  for (const std::string& dir : dirs) states.push_back(read_checkpoint(dir));
  for (std::size_t k = 1; k < states.size(); ++k) {
    const std::string& species = states[0].config.species.name;
    if (states[k].config.species.name != species) {
      throw InputError(dirs[k] + ": a run of species " + states[k].config.species.name + ", " +
                       dirs[0] + " of " + species + ": runs picked together share one");
    }
  }
  return states;
}

namespace {

EvolutionState read_earlier_checkpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file.string() +
                     ": no such checkpoint file (a copy of a run's checkpoint.json)");
  }
  return checkpoint_from_json(parse_json(read_file(file), file.string()), file.string());
}

bool same_run(const EvolutionState& a, const EvolutionState& b) {
  return a.config.species.name == b.config.species.name && a.config.seed == b.config.seed;
}

void add_candidates(const EvolutionState& s, std::vector<Individual>& out) {
  out.insert(out.end(), s.hall_of_fame.begin(), s.hall_of_fame.end());
  out.insert(out.end(), s.cells.begin(), s.cells.end());
}

}  // namespace

std::vector<Individual> read_earlier_individuals(const EvolutionState& run,
                                                 const std::vector<std::filesystem::path>& files) {
  std::vector<Individual> out;
  for (const std::filesystem::path& file : files) {
    const EvolutionState s = read_earlier_checkpoint(file);
    if (!same_run(s, run)) {
      throw InputError(file.string() + ": a checkpoint of another run (species " +
                       s.config.species.name + ", seed " + std::to_string(s.config.seed) +
                       "; expected species " + run.config.species.name + ", seed " +
                       std::to_string(run.config.seed) + ")");
    }
    add_candidates(s, out);
  }
  return out;
}

std::vector<std::vector<Individual>> read_earlier_individuals_of_runs(
    const std::vector<EvolutionState>& runs, const std::vector<std::string>& names,
    const std::vector<std::filesystem::path>& files) {
  if (runs.size() == 1) return {read_earlier_individuals(runs[0], files)};  // its message
  std::vector<std::vector<Individual>> out(runs.size());
  for (const std::filesystem::path& file : files) {
    const EvolutionState s = read_earlier_checkpoint(file);
    std::vector<std::size_t> matches;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (same_run(s, runs[r])) matches.push_back(r);
    }
    const std::string what =
        "species " + s.config.species.name + ", seed " + std::to_string(s.config.seed);
    if (matches.empty()) {
      throw InputError(file.string() + ": a checkpoint of none of the runs given (" + what + ")");
    }
    if (matches.size() > 1) {
      throw InputError(file.string() + ": a checkpoint of " + what + ", as both " +
                       names[matches[0]] + " and " + names[matches[1]] + " are: give one of them");
    }
    add_candidates(s, out[matches[0]]);
  }
  return out;
}

}  // namespace flyer
