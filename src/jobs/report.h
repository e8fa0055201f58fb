// An offline HTML report of evolution runs (issue 15): a static site that opens from the file
// system with no server and no network. index.html lists the runs; a page per run gives its
// settings, fitness and sub-score charts (tools/figures.py, Figs. 14-15) and Tables 2 and 3 of
// its best creatures; a page per creature its movie, still, film strip, power curve, Strouhal
// number and its flight in a WebGL viewer (three.js from Debian's libjs-three, copied beside).
// Re-running it renders and writes only what changed.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace flyer {

struct ReportRequest {
  std::vector<std::filesystem::path> runs;  ///< flyer evolve run directories
  std::filesystem::path out;
  int top = 4;            ///< Creatures per run.
  int jobs = 1;           ///< Creatures rendered at once.
  double seconds = 10.0;  ///< Flight shown in each movie (s); the viewer shows all 45 s.
  std::function<void(const std::string&)> progress;
};

struct ReportResult {
  std::filesystem::path index;  ///< OUT/index.html
  std::size_t creatures = 0, rendered = 0, up_to_date = 0;
  std::size_t files_written = 0, files_unchanged = 0;  ///< Pages, charts' data, scripts.
};

/// Builds or updates the report. InputError for a folder that is not a run, an output inside
/// an input, a missing libjs-three or matplotlib.
ReportResult make_report(const ReportRequest& request);

}  // namespace flyer
