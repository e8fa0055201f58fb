// The figures of SPEC section 11 from evolution runs: CSV data in OUT/data, images from the
// renderer, and the charts and PDFs drawn by tools/figures.py (matplotlib).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace flyer {

struct FiguresRequest {
  std::vector<std::filesystem::path> runs;       ///< flyer evolve run directories
  std::vector<std::filesystem::path> creatures;  ///< Genomes standing in for the runs' best
  std::filesystem::path out;
  int top = 4;       ///< Creatures per run in tables and line-ups.
  int substeps = 0;  ///< Physics sub-steps of every flight (0: automatic).
  /// Called with a line as each piece is done (a flight, an experiment, the plots); may be empty.
  std::function<void(const std::string&)> progress;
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
