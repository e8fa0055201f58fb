#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "jobs/figures.h"
#include "progress.h"

namespace flyer::cli {

OptionTable figures_options() {
  OptionTable table("figures", "--runs RUN_DIR... --out FIG_DIR [--creatures GENOME...]",
                    "Every figure of SPEC section 11 as PNG and PDF: charts drawn by matplotlib "
                    "(tools/figures.py) from CSV files written beside them in FIG_DIR/data, "
                    "images from the renderer.");
  table.add(
      {required(list_opt("runs",
                         "Run directories of flyer evolve (or give them as "
                         "RUN_DIR...)"),
                "one or more flyer evolve run directories"),
       list_opt("creatures",
                "Genomes for the disturbance and sequence figures (default: the runs' best)"),
       required(text_opt("out", nullptr, "Folder for the figures"), "a folder for the figures"),
       int_opt("top", "4", 1, 20, "Creatures per run in tables and line-ups"), substeps_option(),
       quiet_option()});
  return table;
}

int run_figures(int argc, char** argv) {
  const OptionTable table = figures_options();
  const Args r = table.parse(argc, argv);
  FiguresRequest req;
  req.runs = run_directories(r);
  r.require("out");
  for (const auto& c : r.list("creatures")) req.creatures.push_back(c);
  req.out = r.text("out");
  req.top = static_cast<int>(r.integer("top"));
  req.substeps = substeps_from(r);
  Progress progress(r.flag("quiet"));
  req.progress = [&](const std::string& line) { progress.log("figures: " + line); };
  const FiguresResult res = make_figures(req);
  std::printf("figures in %s (data in %s)\n", res.out.c_str(), res.data.c_str());
  return 0;
}

}  // namespace flyer::cli
