#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "experiments/creature_table.h"
#include "progress.h"

namespace flyer::cli {

namespace {

std::vector<CreatureRow> best_rows(const std::vector<std::string>& runs, int top, double seconds,
                                   int substeps, Progress& progress) {
  std::vector<CreatureRow> rows;
  for (const auto& dir : runs) {
    const EvolutionState state = read_checkpoint(dir);
    const std::string prefix = species_prefix(state.config.species.name);
    int k = 0;
    for (const Individual& i : best_distinct(state, top)) {
      Genome g = i.genome;
      g.name = prefix + std::to_string(++k);
      CreatureRow row =
          measure_creature(g, state.config.species, g.name, seconds, nullptr, substeps);
      row.source = dir;
      row.fitness = i.result.fitness;
      rows.push_back(row);
      char line[256];
      std::snprintf(line, sizeof line, "table: %s %s flown (%.1f s, %s)", dir.c_str(),
                    g.name.c_str(), row.flight.flight_time_s,
                    end_reason_name(row.flight.end_reason));
      progress.log(line);
    }
  }
  return rows;
}

}  // namespace

OptionTable table_options() {
  OptionTable table(
      "table", "RUN_DIR... [--top 4] [--csv OUT] [--markdown OUT]",
      "The article's Table 2 (mass, wing area, half span, wing loading, AR, frequency, average "
      "speed, V_mp) and Table 3 (frequency, amplitude, speed, St) for the best distinct creatures "
      "of each run, named H1..., M1..., S1..., each flown for 45 s.");
  table.add({list_opt("runs", "Run directories (or give them as RUN_DIR...)"),
             int_opt("top", "4", 1, 100, "Creatures per run"),
             real_opt("seconds", "45", 1, 1e4, "Flight time measured (s)"),
             text_opt("csv", nullptr, "Write both tables as one CSV ('-' for stdout)"),
             text_opt("markdown", nullptr, "Write both tables as Markdown ('-' for stdout)"),
             substeps_option(), quiet_option()});
  return table;
}

int run_table(int argc, char** argv) {
  const OptionTable table = table_options();
  const Args r = table.parse(argc, argv);
  std::vector<std::string> runs = r.list("runs");
  for (const auto& extra : r.positionals(0, 100, "RUN_DIR... (flyer evolve run directories)"))
    runs.push_back(extra);
  if (runs.empty()) throw InputError("missing RUN_DIR... (flyer evolve run directories)");
  const int top = static_cast<int>(r.integer("top"));
  const double seconds = r.real("seconds");
  for (const char* k : {"csv", "markdown"}) {
    if (r.given(k) && r.text(k) != "-") require_writable_parent(r.text(k), std::string("--") + k);
  }
  Progress progress(r.flag("quiet"));
  const std::vector<CreatureRow> rows = best_rows(runs, top, seconds, substeps_from(r), progress);
  if (r.given("csv")) write_output(r.text("csv"), creature_table_csv(rows));
  if (r.given("markdown")) write_output(r.text("markdown"), creature_table_markdown(rows));
  if (!r.given("csv") && !r.given("markdown")) std::cout << creature_table_markdown(rows);
  return 0;
}

}  // namespace flyer::cli
