// The figures of SPEC section 11 from evolution runs: CSV data in OUT/data, images from the
// renderer, and the charts and PDFs drawn by tools/figures.py (matplotlib).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "evolve/best_creatures.h"

namespace flyer {

struct FiguresRequest {
  std::vector<std::filesystem::path> runs;  ///< flyer evolve run directories
  /// Genomes standing in for the runs' creatures of their species in every figure (the first
  /// is the disturbances' subject).
  std::vector<std::filesystem::path> creatures;
  std::filesystem::path out;
  CreaturePick pick;  ///< Each run's creatures in tables and line-ups.
  int substeps = 0;   ///< Physics sub-steps of every flight (0: automatic).
  /// Called with a line as each piece is done (a flight, an experiment, the plots); may be empty.
  std::function<void(const std::string&)> progress;
  /// Called with the run and each candidate pick.qualified skipped; may be empty.
  std::function<void(const std::filesystem::path&, const QualifiedCandidate&)> skipped;
};

struct FiguresResult {
  std::filesystem::path out, data;
};

/// Writes every figure. InputError when matplotlib is missing, a run cannot be read, the
/// folder cannot be made, or tools/figures.py fails.
FiguresResult make_figures(const FiguresRequest& request);

/// Draws only the charts `only` names (comma-separated, e.g. "fig14,fig15") from the CSV files
/// in OUT/data with tools/figures.py, PNG only. InputError when matplotlib is missing or the
/// script fails.
void draw_figure_charts(const std::filesystem::path& out, const std::string& only);

/// InputError unless the Python that draws the charts has matplotlib (checked before a job
/// makes anything).
void require_figure_python();

}  // namespace flyer
