// The article's Tables 2 and 3 for runs and genome files (flyer table): which creatures, each
// flown and measured, optionally with the article's rows beside them.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "evolve/best_creatures.h"
#include "experiments/creature_table.h"

namespace flyer {

struct TableRequest {
  std::vector<std::filesystem::path> runs;       ///< flyer evolve run directories
  std::vector<std::filesystem::path> creatures;  ///< Genome files, after the runs' creatures
  CreaturePick pick;      ///< Which creatures of each run (named S1..., M1..., H1... per run).
  double seconds = 45.0;  ///< Each flight measured (s).
  int substeps = 0;       ///< 0: the automatic rule.
  bool article = false;   ///< The article's rows after each species' (read_article_creatures).
  /// Called with a line as each creature is flown; may be empty.
  std::function<void(const std::string&)> progress;
  /// Called with the run and each candidate pick.qualified skipped; may be empty.
  std::function<void(const std::filesystem::path&, const QualifiedCandidate&)> skipped;
};

/// The rows of both tables, runs first in the order given. InputError for a run or a genome
/// that cannot be read, or a non-viable genome.
std::vector<CreatureRow> creature_table_rows(const TableRequest& request);

}  // namespace flyer
