#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "experiments/strouhal.h"

namespace flyer::cli {

OptionTable strouhal_options() {
  OptionTable table("strouhal", "(FLIGHT.rec | GENOME.json) [--skip S] [--json]",
                    "The Strouhal number St = f A / U of a flight (SPEC section 11): f = 1/T, A "
                    "the wingtip's vertical peak-to-peak excursion about the centre of mass, U "
                    "the mean forward speed, over steady cruise.");
  table
      .add({real_opt("skip", "3", 0, 1e5, "Seconds of launch transient to leave out"),
            acts_in(real_opt("seconds", "45", 1e-3, 1e5, "Seconds to simulate when given a genome"),
                    "genome"),
            flag_opt("json", "Print one JSON object")})
      .add(flight_options());
  return table;
}

int run_strouhal(int argc, char** argv) {
  const OptionTable table = strouhal_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 1, "FLIGHT.rec or GENOME.json");
  const double skip = r.real("skip");
  const double seconds = r.real("seconds");
  r.act_in({is_recording_file(args[0]) ? "recording" : "genome"});
  const FlightRecording rec = recording_or_simulation(args[0], r, seconds);
  const StrouhalResult s = strouhal_number(rec, skip);
  if (r.flag("json")) {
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
