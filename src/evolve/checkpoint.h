// The checkpoint of a run: its whole state (population, hall of fame, statistics, the random
// stream's state) as one JSON document, written atomically after every generation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/json_fields.h"
#include "evolve/evolution.h"

namespace flyer {

/// The checkpoint document ("format": "flyer-checkpoint", "version": 1).
Json checkpoint_to_json(const EvolutionState& state);
/// Restores a state; throws InputError naming `source` for a foreign or damaged document.
EvolutionState checkpoint_from_json(const Json& json, const std::string& source);

/// Writes `dir`/checkpoint.json atomically.
void write_checkpoint(const std::filesystem::path& dir, const EvolutionState& state);
/// Reads `dir`/checkpoint.json.
EvolutionState read_checkpoint(const std::filesystem::path& dir);

/// The checkpoints of `dirs`, runs picked together (flyer best over two seeds, say): InputError
/// naming the first and the odd one out when they are not all of one species.
std::vector<EvolutionState> read_runs_of_one_species(const std::vector<std::string>& dirs);

/// The hall of fame and population of each of `files`, checkpoints of `run` from earlier
/// generations (a copy of its checkpoint.json then: flyer best --also). InputError for a
/// missing file or one of another run (another species or seed).
std::vector<Individual> read_earlier_individuals(const EvolutionState& run,
                                                 const std::vector<std::filesystem::path>& files);

/// The same over several runs (flyer best over two seeds with --also): each file's creatures
/// go to the run among `runs` (named `names` in messages) of its species and seed, one list
/// per run. InputError for a missing file, one of none of the runs, or one of two of them (a
/// seed flown twice: give one). One run: read_earlier_individuals, its messages included.
std::vector<std::vector<Individual>> read_earlier_individuals_of_runs(
    const std::vector<EvolutionState>& runs, const std::vector<std::string>& names,
    const std::vector<std::filesystem::path>& files);

}  // namespace flyer
