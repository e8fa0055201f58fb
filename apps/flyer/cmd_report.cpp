#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "jobs/report.h"
#include "progress.h"

namespace flyer::cli {

OptionTable report_options() {
  OptionTable table("report",
                    "--runs DIR... --out REPORT_DIR [--top N] [--threads J] [--seconds S]",
                    "An offline HTML report of runs: index.html, a page per run (settings, "
                    "fitness charts, Tables 2 and 3) and per creature (movie, still, film strip, "
                    "power curve, Strouhal number, its flight in a 3D viewer). Opens from the "
                    "file system with no server; re-running it updates only what changed.");
  table.add({required(list_opt("runs", "Run directories of flyer evolve"),
                      "one or more flyer evolve run directories"),
             required(text_opt("out", nullptr, "Folder for the report"), "a folder for the report"),
             int_opt("top", "4", 1, 20, "Best distinct creatures per run"),
             renamed_from(int_opt("threads", "1", 1, 64, "Creatures rendered at once"), "jobs"),
             real_opt("seconds", "10", 0.1, 45.0, "Flight shown in each movie (s)"),
             quiet_option()});
  return table;
}

int run_report(int argc, char** argv) {
  const OptionTable table = report_options();
  const Args r = table.parse(argc, argv);
  ReportRequest req;
  req.runs = run_directories(r);
  r.require("out");
  req.out = r.text("out");
  req.top = static_cast<int>(r.integer("top"));
  req.jobs = static_cast<int>(r.integer("threads"));
  req.seconds = r.real("seconds");
  Progress progress(r.flag("quiet"));
  req.progress = [&](const std::string& line) { progress.log("report: " + line); };
  const ReportResult res = make_report(req);
  std::printf(
      "%s: %zu creatures (%zu rendered, %zu up to date), %zu files written, %zu unchanged\n",
      res.index.c_str(), res.creatures, res.rendered, res.up_to_date, res.files_written,
      res.files_unchanged);
  return 0;
}

}  // namespace flyer::cli
