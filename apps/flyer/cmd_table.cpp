#include <filesystem>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "jobs/table.h"
#include "progress.h"

namespace flyer::cli {

OptionTable table_options() {
  OptionTable table(
      "table",
      "RUN_DIR... GENOME... [--top 4] [--qualified] [--article] [--csv OUT] "
      "[--markdown OUT]",
      "The article's Table 2 (mass, wing area, half span, wing loading, AR, frequency, average "
      "speed, V_mp) and Table 3 (frequency, amplitude, speed, St) for the best distinct creatures "
      "of each run, named H1..., M1..., S1..., then for each genome file, each flown for 45 s. "
      "--qualified takes only creatures that meet the shipping rule of flyer qualify (its "
      "evaluation is --seconds long); --article puts the article's creatures after each "
      "species' rows.");
  table.add({list_opt("runs", "Run directories (or give them as RUN_DIR...)"),
             list_opt("creatures",
                      "Genome files, each a row after the runs' (or give them as GENOME...)"),
             real_opt("seconds", "45", 1, 1e4,
                      "Flight time measured (s); with --qualified also the rule's evaluation"),
             flag_opt("article",
                      "The article's rows (assets/data/article_creatures.csv) after "
                      "each species' rows"),
             text_opt("csv", nullptr, "Write both tables as one CSV ('-' for stdout)"),
             text_opt("markdown", nullptr, "Write both tables as Markdown ('-' for stdout)"),
             substeps_option(), quiet_option()});
  table.add(creature_pick_options(100, false));
  return table;
}

int run_table(int argc, char** argv) {
  const OptionTable table = table_options();
  const Args r = table.parse(argc, argv);
  TableRequest req;
  for (const auto& d : r.list("runs")) req.runs.emplace_back(d);
  for (const auto& c : r.list("creatures")) req.creatures.emplace_back(c);
  // A positional that is a file is a genome; anything else is taken for a run directory.
  for (const auto& p :
       r.positionals(0, 1000, "RUN_DIR... or GENOME... (run directories, genome files)")) {
    std::error_code ec;
    (std::filesystem::is_regular_file(p, ec) ? req.creatures : req.runs).emplace_back(p);
  }
  if (req.runs.empty() && req.creatures.empty())
    throw InputError(
        "missing RUN_DIR... or GENOME... (flyer evolve run directories, genome files)");
  for (const char* k : {"csv", "markdown"}) {
    if (r.given(k) && r.text(k) != "-") require_writable_parent(r.text(k), std::string("--") + k);
  }
  req.pick = creature_pick_from(r);
  req.seconds = r.real("seconds");
  req.substeps = substeps_from(r);
  req.article = r.flag("article");
  Progress progress(r.flag("quiet"));
  req.progress = [&](const std::string& line) { progress.log("table: " + line); };
  req.skipped = [](const std::filesystem::path& run, const QualifiedCandidate& c) {
    report_skipped("table", c, run.string());
  };
  const std::vector<CreatureRow> rows = creature_table_rows(req);
  if (r.given("csv")) write_output(r.text("csv"), creature_table_csv(rows));
  if (r.given("markdown")) write_output(r.text("markdown"), creature_table_markdown(rows));
  if (!r.given("csv") && !r.given("markdown")) std::cout << creature_table_markdown(rows);
  return 0;
}

}  // namespace flyer::cli
