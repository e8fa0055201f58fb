#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "jobs/figures.h"

namespace flyer::cli {

int run_figures(int argc, char** argv) {
  auto options =
      make_options("figures", "--runs RUN_DIR... --out FIG_DIR [--creatures GENOME...]",
                   "Every figure of SPEC section 11 as PNG and PDF: charts drawn by matplotlib "
                   "(tools/figures.py) "
                   "from CSV files written beside them in FIG_DIR/data, images from the renderer.");
  options.add_options()("runs", "Run directories of flyer evolve",
                        cxxopts::value<std::vector<std::string>>())(
      "creatures", "Genomes for the disturbance and sequence figures (default: the runs' best)",
      cxxopts::value<std::vector<std::string>>())("out", "Folder for the figures",
                                                  cxxopts::value<std::string>())(
      "top", "Creatures per run in tables and line-ups", cxxopts::value<int>()->default_value("4"));
  add_substeps_option(options);
  const auto r = parse(options, argc, argv);
  std::vector<std::string> runs;
  if (r.count("runs")) runs = r["runs"].as<std::vector<std::string>>();
  for (const auto& extra : positionals(r, 0, 100, "run directories")) runs.push_back(extra);
  if (runs.empty()) throw InputError("--runs: required (one or more flyer evolve run directories)");
  if (!r.count("out")) throw InputError("--out: required (a folder for the figures)");
  const int top = r["top"].as<int>();
  require_range("top", top, 1, 20);
  FiguresRequest req;
  req.runs.assign(runs.begin(), runs.end());
  if (r.count("creatures")) {
    for (const auto& c : r["creatures"].as<std::vector<std::string>>()) req.creatures.push_back(c);
  }
  req.out = r["out"].as<std::string>();
  req.top = top;
  req.substeps = substeps_from(r);
  const FiguresResult res = make_figures(req);
  std::printf("figures in %s (data in %s)\n", res.out.c_str(), res.data.c_str());
  return 0;
}

}  // namespace flyer::cli
