#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "experiments/strouhal.h"

namespace flyer::cli {

int run_strouhal(int argc, char** argv) {
  auto options = make_options("strouhal", "(FLIGHT.rec | GENOME.json) [--skip S] [--json]",
                              "The Strouhal number St = f A / U of a flight (SPEC section 11): "
                              "f = 1/T, A the wingtip's vertical peak-to-peak excursion about the "
                              "centre of mass, U the mean forward speed, over steady cruise.");
  options.add_options()("skip", "Seconds of launch transient to leave out",
                        cxxopts::value<double>()->default_value("3"))(
      "seconds", "Seconds to simulate when given a genome",
      cxxopts::value<double>()->default_value("45"))("json", "Print one JSON object");
  add_sim_options(options);
  const auto r = parse(options, argc, argv);
  const auto args = positionals(r, 1, 1, "FLIGHT.rec or GENOME.json");
  const double skip = r["skip"].as<double>();
  require_range("skip", skip, 0, 1e5);
  const double seconds = r["seconds"].as<double>();
  require_range("seconds", seconds, 1e-3, 1e5);
  const FlightRecording rec = recording_or_simulation(args[0], r, seconds);
  const StrouhalResult s = strouhal_number(rec, skip);
  if (r.count("json")) {
    Json j = {{"name", rec.name},
              {"species", rec.species},
              {"frequency_hz", s.frequency_hz},
              {"amplitude_m", s.amplitude_m},
              {"speed_m_s", s.speed_m_s},
              {"st", s.st},
              {"from_s", s.from_s},
              {"to_s", s.to_s},
              {"cycles", s.cycles}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("f = %.4g Hz, A = %.4g m, U = %.4g m/s: St = %.4g (%d cycles, %.2f to %.2f s)\n",
                s.frequency_hz, s.amplitude_m, s.speed_m_s, s.st, s.cycles, s.from_s, s.to_s);
  }
  return 0;
}

}  // namespace flyer::cli
