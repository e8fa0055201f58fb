// Shared fixtures of the unit tests: shipped genomes and species, temporary directories.
#pragma once

#include <filesystem>
#include <string>

#include "model/creature_model.h"
#include "model/genome.h"
#include "model/species.h"

namespace flyer::test {

/// A shipped creature: assets/creatures/<species>/<name>.json.
std::filesystem::path creature_path(const std::string& species, const std::string& name);
/// Reads and develops a shipped creature.
CreatureModel shipped_creature(const std::string& species, const std::string& name);
/// A file under tests/data.
std::filesystem::path data_path(const std::string& relative);
/// The creature of a genome file under tests/data/genomes, e.g. "first_runs_M1.json".
CreatureModel data_creature(const std::string& genome_file);
/// A fresh empty directory for one test.
std::filesystem::path temp_dir(const std::string& name);

/// A small valid medium genome with two dihedral segments and two of the other kinds.
Genome sample_genome();

}  // namespace flyer::test
