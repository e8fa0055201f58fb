#include <algorithm>
#include <cstdio>
#include <iostream>
#include <thread>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "evolve/convergence.h"
#include "model/genome_io.h"
#include "model/species.h"

namespace flyer::cli {
namespace {

Json flight_json(const ConvergenceFlight& f) {
  Json j = flight_summary_to_json(f.flight);
  j["substeps"] = f.substeps;
  j["fitness"] = f.eval.fitness;
  return j;
}

}  // namespace

OptionTable converge_options() {
  OptionTable table(
      "converge", "GENOME... [--substeps N] [--seconds S] [--threads T] [--json]",
      "Flies each creature at its physics sub-steps and at twice and four times them, and says "
      "whether the flight is converged (SPEC section 7): with twice the sub-steps it must end the "
      "same way (crash times within 5%), with mean speed within 2%, end altitude within "
      "max(2.5 m, 20% of the altitude change) and fitness within 2%. Exit 0 when every creature "
      "converges, 3 when one does not.");
  table.add({text_opt("substeps", "auto",
                      "Sub-steps of the flight under test: auto (the default rule) or 1 to 1000 "
                      "(1: the bare species step)"),
             real_opt("seconds", "45", 0.01, 1e5, "Seconds to fly"),
             int_opt("threads", nullptr, 1, 4096, "Flights at once (default: all cores)"),
             text_opt("servo", "exact",
                      "Joint servo integration: exact (the default) or euler (the first runs')"),
             text_opt("launch", "eq14",
                      "Launch altitude, as flyer evolve --launch: eq14 or fixed (the species' "
                      "start height)"),
             flag_opt("json", "Print one JSON array")});
  return table;
}

int run_converge(int argc, char** argv) {
  const OptionTable table = converge_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 100000, "GENOME... (genome files)");
  const int substeps = substeps_from(r);
  const double seconds = r.real("seconds");
  const int threads = r.given("threads")
                          ? static_cast<int>(r.integer("threads"))
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<Genome> genomes;
  std::vector<Species> species;
  for (const std::string& path : args) {
    genomes.push_back(read_genome_file(path));
    species.push_back(load_species(genomes.back().species));
  }
  EvalOptions how;
  how.servo = parse_servo(r.text("servo"));
  how.launch = enum_from_name(kLaunchNames, "--launch", r.text("launch"));
  const std::vector<ConvergenceCheck> checks =
      check_convergence(genomes, species, seconds, substeps, threads, how);

  bool all = true;
  Json out = Json::array();
  for (std::size_t g = 0; g < checks.size(); ++g) {
    const ConvergenceCheck& c = checks[g];
    all = all && c.converged();
    const std::string name = genomes[g].name.empty() ? args[g] : genomes[g].name;
    if (r.flag("json")) {
      Json j = {{"file", args[g]},
                {"name", genomes[g].name},
                {"species", species[g].name},
                {"seconds", seconds},
                {"substeps", c.flights[0].substeps},
                {"converged", c.converged()},
                {"differences", c.differences},
                {"fine_differences", c.fine_differences},
                {"flights", Json::array()}};
      for (const ConvergenceFlight& f : c.flights) j["flights"].push_back(flight_json(f));
      out.push_back(j);
      continue;
    }
    std::printf("%s (%s): %s at %d sub-steps", name.c_str(), species[g].name.c_str(),
                c.converged() ? "converged" : "NOT converged", c.flights[0].substeps);
    for (std::size_t k = 0; k < c.differences.size(); ++k) {
      std::printf("%s%s", k == 0 ? " (against twice them: " : "; ", c.differences[k].c_str());
    }
    std::printf("%s\n", c.differences.empty() ? "" : ")");
    std::printf("  %9s  %-9s %9s %11s %21s %9s\n", "sub-steps", "end", "time (s)", "speed (m/s)",
                "altitude (m)", "fitness");
    for (const ConvergenceFlight& f : c.flights) {
      std::printf("  %9d  %-9s %9.2f %11.3f %9.2f -> %8.2f %9.4f\n", f.substeps,
                  end_reason_name(f.flight.end_reason), f.flight.flight_time_s,
                  f.flight.mean_speed_m_s, f.flight.altitude_start_m, f.flight.altitude_end_m,
                  f.eval.fitness);
    }
    if (c.converged() && !c.fine_differences.empty()) {
      std::printf("  note: twice against four times the sub-steps differ too: ");
      for (std::size_t k = 0; k < c.fine_differences.size(); ++k) {
        std::printf("%s%s", k == 0 ? "" : "; ", c.fine_differences[k].c_str());
      }
      std::printf("\n");
    }
  }
  if (r.flag("json")) std::cout << out.dump(2) << "\n";
  return all ? 0 : 3;
}

}  // namespace flyer::cli
