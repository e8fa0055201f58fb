// The run directory of `flyer evolve`: config.json, stats.csv, best/gen_NNNN.json,
// hall_of_fame.json and checkpoint.json.
#pragma once

#include <filesystem>

#include "core/json_fields.h"
#include "evolve/evolution.h"

namespace flyer {

/// Creates a new run directory (it must not exist or be empty) with config.json holding
/// `config` (every option, the seed, the program version).
void create_run_dir(const std::filesystem::path& dir, const Json& config);

/// Saves a finished generation: the checkpoint first (atomically), then the files derived from
/// it, which a resumed run rewrites from the checkpoint: stats.csv, best/gen_NNNN.json of every
/// generation not written yet and hall_of_fame.json (best/ made when missing).
void save_generation(const std::filesystem::path& dir, const EvolutionState& state);

/// The genome file of an individual, its fitness and sub-scores under "meta" (and the run it
/// comes from as "run", when `run` is not empty).
std::string individual_genome_text(const Individual& individual, const std::string& name,
                                   const std::string& run = "");

}  // namespace flyer
