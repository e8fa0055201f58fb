#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "jobs/figures.h"
#include "progress.h"

namespace flyer::cli {

OptionTable figures_options() {
  OptionTable table(
      "figures", "--runs RUN_DIR... --out FIG_DIR [--creatures GENOME...] [--top 4] [--qualified]",
      "Every figure of SPEC section 11 as PNG and PDF: charts drawn by matplotlib "
      "(tools/figures.py) from CSV files written beside them in FIG_DIR/data, "
      "images from the renderer.");
  table.add(
      {required(list_opt("runs",
                         "Run directories of flyer evolve (or give them as "
                         "RUN_DIR...)"),
                "one or more flyer evolve run directories"),
       list_opt("creatures",
                "Genomes standing in for the runs' creatures of their species in every figure "
                "(the first is the disturbances' subject; default: the runs' best); repeat it for "
                "more"),
       required(text_opt("out", nullptr, "Folder for the figures"), "a folder for the figures"),
       substeps_option(), quiet_option()});
  table.add(creature_pick_options(20));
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
  req.pick = creature_pick_from(r);
  req.substeps = substeps_from(r);
  Progress progress(r.flag("quiet"));
  req.progress = [&](const std::string& line) { progress.log("figures: " + line); };
  req.skipped = [](const std::filesystem::path& run, const QualifiedCandidate& c) {
    report_skipped("figures", c, run.string());
  };
  const FiguresResult res = make_figures(req);
  std::printf("figures in %s (data in %s)\n", res.out.c_str(), res.data.c_str());
  return 0;
}

}  // namespace flyer::cli
