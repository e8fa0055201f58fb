#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "evolve/run_dir.h"
#include "model/development.h"
#include "model/species.h"

namespace flyer::cli {

OptionTable best_options() {
  OptionTable table(
      "best",
      "RUN_DIR... [--top N] [--designs size|skeleton] [--qualified [--candidates C]] "
      "[--also CHECKPOINT]... [--out DIR --prefix P] [--json]",
      "The best distinct creatures of an evolution run, or of several runs of one species (two "
      "seeds, say: each run's picks, then the fittest of them, one of each design first) "
      "(hall of fame and final population; "
      "designs differing by under 2% in mass, span, wing area and frequency count once). "
      "--qualified keeps only those that meet the shipping rule of flyer qualify (flown as the "
      "run evaluated them, but launched level, as flyer qualify flies a genome), looking at up to "
      "--candidates of them in order of fitness and "
      "saying why each one it skips fails (one that fails at the run's sub-steps is not flown "
      "at twice them). --designs skeleton counts another segment count or "
      "joint type as another design instead; --also adds the creatures of an earlier "
      "checkpoint of the run of its seed. --out writes them as genome files P1.json ... PN.json "
      "(with "
      "several runs, each names its run in meta.run).");
  table.add({text_opt("runs", nullptr, "The run directory (or give it as RUN_DIR)"),
             text_opt("out", nullptr, "Folder for the genome files"),
             text_opt("prefix", nullptr,
                      "File and creature name prefix (default: S, M or H by "
                      "species)"),
             list_opt("also",
                      "An earlier checkpoint of a run given (a copy of its checkpoint.json; "
                      "repeat for more): its population and hall of fame are candidates of the "
                      "run of its species and seed"),
             flag_opt("json", "Print a JSON array")});
  table.add(creature_pick_options(1000));
  return table;
}

int run_best(int argc, char** argv) {
  const OptionTable table = best_options();
  const Args r = table.parse(argc, argv);
  std::vector<std::string> args =
      r.positionals(0, 1000, "RUN_DIR... (flyer evolve run directories)");
  if (r.given("runs")) {
    if (!args.empty()) throw InputError("--runs: give the run directory once");
    args.push_back(r.text("runs"));
  }
  if (args.empty()) throw InputError("missing RUN_DIR (a flyer evolve run directory)");
  const std::vector<std::string> also = r.list("also");
  const std::vector<EvolutionState> states = read_runs_of_one_species(args);
  const Species& species = states[0].config.species;
  const bool several = states.size() > 1;
  const std::string prefix = r.given("prefix") ? r.text("prefix") : species_prefix(species.name);
  std::filesystem::path out;
  if (r.given("out")) {
    out = r.text("out");
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out)) {
      throw InputError("--out: cannot create the folder " + out.string());
    }
  }
  CreaturePick pick = creature_pick_from(r);
  const std::vector<std::vector<Individual>> earlier =
      read_earlier_individuals_of_runs(states, args, {also.begin(), also.end()});
  const std::vector<RunPick> best = pick_creatures_from_runs(
      states, pick,
      [&](std::size_t run, const QualifiedCandidate& c) {
        report_skipped("best", c, several ? args[run] : "");
      },
      earlier);
  Json list = Json::array();
  if (!r.flag("json")) {
    // One run: "RUN: generation G, N distinct creatures"; several: a line each, then the count.
    for (std::size_t k = 0; k < states.size(); ++k) {
      std::printf("%s: generation %d%s", args[k].c_str(), states[k].generation,
                  several ? "\n" : ", ");
    }
    std::printf("%zu distinct creatures%s\n", best.size(),
                r.flag("qualified") ? " that meet the shipping rule" : "");
    std::printf("%-5s %7s %6s %8s %8s %7s %9s %8s %9s %7s%s\n", "name", "id", "born", "fitness",
                "flight_s", "V/Vmp", "mass_kg", "span_m", "WL_g/cm2", "AR", several ? " run" : "");
  }
  for (std::size_t k = 0; k < best.size(); ++k) {
    const Individual& i = best[k].individual;
    const std::string& run = args[best[k].run];
    const std::string name = prefix + std::to_string(k + 1);
    const Morphometrics m = develop(i.genome, species).morphometrics;
    if (!out.empty()) {
      write_file_atomically(out / (name + ".json"),
                            individual_genome_text(i, name, several ? run : ""));
    }
    if (r.flag("json")) {
      Json j = individual_to_json(i);
      j["name"] = name;
      j["run"] = run;
      j["morphometrics"] = morphometrics_to_json(m);
      list.push_back(j);
    } else {
      std::printf("%-5s %7llu %6d %8.4f %8.2f %7.3f %9.4f %8.3f %9.3f %7.2f%s%s\n", name.c_str(),
                  static_cast<unsigned long long>(i.id), i.born, i.result.fitness,
                  i.result.flight_time_s, i.result.speed_ratio, m.mass_kg, 2 * m.half_span_m,
                  m.wing_loading_g_cm2(), m.aspect_ratio, several ? " " : "",
                  several ? run.c_str() : "");
    }
  }
  if (r.flag("json")) std::cout << list.dump(2) << "\n";
  if (!out.empty() && !r.flag("json"))
    std::printf("wrote %zu genomes to %s\n", best.size(), out.c_str());
  return 0;
}

}  // namespace flyer::cli
