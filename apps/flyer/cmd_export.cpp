#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "recording/recording.h"
#include "recording/recording_csv.h"

namespace flyer::cli {

int run_export(int argc, char** argv) {
  auto options = make_options("export", "FLIGHT.rec --csv OUT.csv",
                              "Writes a recording's trajectories (centre of mass, wingtips, "
                              "attitude, speed, joint angles and torques) as CSV.");
  options.add_options()("csv", "Output CSV file ('-' for stdout)", cxxopts::value<std::string>());
  const auto result = parse(options, argc, argv);
  const auto args = positionals(result, 1, 1, "FLIGHT.rec (a flight recording)");
  if (!result.count("csv")) throw InputError("--csv: required (where to write the CSV)");
  const std::string csv = result["csv"].as<std::string>();
  if (csv != "-") require_writable_parent(csv, "--csv");
  const FlightRecording recording = read_recording_file(args[0]);
  write_output(csv, recording_to_csv(recording));
  if (csv != "-") {
    std::cout << csv << ": " << recording.frame_count() << " frames\n";
  }
  return 0;
}

}  // namespace flyer::cli
