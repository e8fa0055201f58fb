#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "recording/recording_csv.h"
#include "sim/flight.h"

namespace flyer::cli {

OptionTable simulate_options() {
  OptionTable table(
      "simulate", "GENOME [--seconds S] [--out FLIGHT.rec] [--csv TRAJ.csv] [--json]",
      "Simulates a creature's flight (SPEC section 7) and records it for rendering and analysis.");
  table
      .add({real_opt("seconds", "10", 1e-9, 1e5, "Simulated time (s)"),
            text_opt("out", nullptr, "Write the flight recording here"),
            text_opt("csv", nullptr, "Write the trajectories as CSV here ('-' for stdout)"),
            flag_opt("json", "Print the summary as one JSON object")})
      .add(flight_options());
  return table;
}

int run_simulate(int argc, char** argv) {
  const OptionTable table = simulate_options();
  const Args result = table.parse(argc, argv);
  const auto args = result.positionals(1, 1, "GENOME (a genome file)");
  SimOptions sim = sim_options_from(result);
  sim.seconds = result.real("seconds");
  const std::string out = result.given("out") ? result.text("out") : "";
  const std::string csv = result.given("csv") ? result.text("csv") : "";
  if (!out.empty()) require_writable_parent(out, "--out");
  if (!csv.empty() && csv != "-") require_writable_parent(csv, "--csv");

  const CreatureModel model = load_creature(args[0]);
  require_flight(sim, model);
  FlightRecording recording;
  const bool record = !out.empty() || !csv.empty();
  const FlightSummary summary = simulate_flight(model, sim, record ? &recording : nullptr);
  if (!out.empty()) write_recording_file(out, recording);
  if (!csv.empty()) write_output(csv, recording_to_csv(recording));

  if (result.flag("json")) {
    Json j = flight_summary_to_json(summary);
    j["name"] = model.genome.name;
    j["species"] = model.species.name;
    j["seconds_requested"] = sim.seconds;
    j["substeps"] = summary.substeps;
    j["integrator"] = enum_name(kIntegratorNames, sim.integrator);
    if (!out.empty()) j["recording"] = out;
    if (!csv.empty()) j["csv"] = csv;
    std::cout << j.dump(2) << "\n";
  } else {
    // Standard output holds only the data asked for: with --csv - the summary goes to stderr.
    std::FILE* say = csv == "-" ? stderr : stdout;
    std::fprintf(say, "%s: %s after %.3f s of %.3f s (%d steps, %d %s sub-steps each)%s%s\n",
                 model.genome.name.empty() ? args[0].c_str() : model.genome.name.c_str(),
                 end_reason_name(summary.end_reason), summary.flight_time_s, sim.seconds,
                 summary.steps, summary.substeps, enum_name(kIntegratorNames, sim.integrator),
                 summary.detail.empty() ? "" : ": ", summary.detail.c_str());
    std::fprintf(say, "  mean forward speed %.3f m/s (V_mp %.3f m/s, ratio %.3f)\n",
                 summary.mean_speed_m_s, summary.v_mp_m_s,
                 summary.v_mp_m_s > 0 ? summary.mean_speed_m_s / summary.v_mp_m_s : 0.0);
    if (summary.end_reason == EndReason::kNonviable) {
      // A non-viable state has no altitude to report: its last step is not physics.
      std::fprintf(say, "  altitude %.3f m at launch (lowest %.3f m before it went non-viable)\n",
                   summary.altitude_start_m, summary.altitude_min_m);
    } else {
      std::fprintf(say, "  altitude %.3f m -> %.3f m (lowest %.3f m), %.2f m flown forward\n",
                   summary.altitude_start_m, summary.altitude_end_m, summary.altitude_min_m,
                   summary.distance_m);
    }
    if (!out.empty()) std::fprintf(say, "  recording: %s\n", out.c_str());
    if (!csv.empty() && csv != "-") std::fprintf(say, "  trajectories: %s\n", csv.c_str());
  }
  return 0;
}

}  // namespace flyer::cli
