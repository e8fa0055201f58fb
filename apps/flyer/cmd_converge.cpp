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
OptionTable converge_options() {
  OptionTable table(
      "converge", "GENOME... [--substeps N] [--seconds S] [--flights 3] [--threads T] [--json]",
      "Flies each creature at its physics sub-steps and at twice and four times them, and says "
      "whether the flight is converged (SPEC section 7): with twice the sub-steps it must end the "
      "same way (crash times within 5%), with mean speed within 2%, end altitude within "
      "max(2.5 m, 20% of the altitude change) and fitness within 2%. --flights 2 leaves out "
      "the four-times flight (the verdict needs n and 2n). Exit 0 when every creature "
      "converges, 3 when one does not.");
  table.add(convergence_test_options());
  table.add({real_opt("seconds", "45", 0.01, 1e5, "Seconds to fly"),
             int_opt("flights", "3", 2, 3,
                     "Flights per creature: 2 (n and 2n sub-steps, the verdict) or 3 (also 4n)"),
             flag_opt("json", "Print one JSON array")});
  return table;
}

int run_converge(int argc, char** argv) {
  const OptionTable table = converge_options();
  const Args r = table.parse(argc, argv);
  const GenomeFiles in = genome_files_from(r);
  const auto& args = in.paths;
  const auto& genomes = in.genomes;
  const auto& species = in.species;
  const int substeps = substeps_from(r);
  const int flights = static_cast<int>(r.integer("flights"));
  // The finest flight takes 2^(flights-1) times the count: it too stays within the most.
  const int factor = 1 << (flights - 1);
  if (substeps * factor > kMaxSubsteps) {
    throw InputError("--substeps: " + std::to_string(substeps) + " is over " +
                     std::to_string(kMaxSubsteps / factor) + ": converge flies " +
                     std::to_string(factor) + " times it, and " + std::to_string(kMaxSubsteps) +
                     " is the most");
  }
  const double seconds = r.real("seconds");
  const int threads = convergence_threads_from(r);
  const EvalOptions how = convergence_eval_options_from(r);
  const std::vector<ConvergenceCheck> checks =
      check_convergence(genomes, species, seconds, substeps, threads, how, flights);

  bool all = true;
  Json out = Json::array();
  for (std::size_t g = 0; g < checks.size(); ++g) {
    const ConvergenceCheck& c = checks[g];
    all = all && c.converged();
    const std::string name = genomes[g].name.empty() ? args[g] : genomes[g].name;
    if (r.flag("json")) {
      Json j = convergence_check_json(c);
      j["file"] = args[g];
      j["name"] = genomes[g].name;
      j["species"] = species[g].name;
      j["seconds"] = seconds;
      j["substeps"] = c.flights[0].substeps;
      j["integrator"] = enum_name(kIntegratorNames, how.integrator);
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
