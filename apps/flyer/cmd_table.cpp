#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "experiments/creature_table.h"

namespace flyer::cli {

namespace {

std::vector<CreatureRow> best_rows(const std::vector<std::string>& runs, int top, double seconds,
                                   int substeps) {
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
    }
  }
  return rows;
}

}  // namespace

int run_table(int argc, char** argv) {
  auto options = make_options(
      "table", "RUN_DIR... [--top 4] [--csv OUT] [--markdown OUT]",
      "The article's Table 2 (mass, wing area, half span, wing loading, AR, frequency, average "
      "speed, V_mp) and Table 3 (frequency, amplitude, speed, St) for the best distinct creatures "
      "of each run, named H1..., M1..., S1..., each flown for 45 s.");
  options.add_options()("top", "Creatures per run", cxxopts::value<int>()->default_value("4"))(
      "seconds", "Flight time measured (s)", cxxopts::value<double>()->default_value("45"))(
      "csv", "Write both tables as one CSV", cxxopts::value<std::string>())(
      "markdown", "Write both tables as Markdown", cxxopts::value<std::string>());
  add_substeps_option(options);
  const auto r = parse(options, argc, argv);
  const auto runs = positionals(r, 1, 100, "RUN_DIR... (flyer evolve run directories)");
  const int top = r["top"].as<int>();
  require_range("top", top, 1, 100);
  const double seconds = r["seconds"].as<double>();
  require_range("seconds", seconds, 1, 1e4);
  for (const char* k : {"csv", "markdown"}) {
    if (r.count(k)) require_writable_parent(r[k].as<std::string>(), std::string("--") + k);
  }
  const std::vector<CreatureRow> rows = best_rows(runs, top, seconds, substeps_from(r));
  if (r.count("csv")) write_output(r["csv"].as<std::string>(), creature_table_csv(rows));
  if (r.count("markdown"))
    write_output(r["markdown"].as<std::string>(), creature_table_markdown(rows));
  if (!r.count("csv") && !r.count("markdown")) std::cout << creature_table_markdown(rows);
  return 0;
}

}  // namespace flyer::cli
