#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "recording/recording.h"
#include "recording/recording_csv.h"

namespace flyer::cli {

OptionTable export_options() {
  OptionTable table("export", "FLIGHT.rec --csv OUT.csv",
                    "Writes a recording's trajectories (centre of mass, wingtips, attitude, speed, "
                    "joint angles and torques) as CSV.");
  table.add({required(text_opt("csv", nullptr, "Output CSV file ('-' for stdout)"),
                      "where to write the CSV")});
  return table;
}

int run_export(int argc, char** argv) {
  const OptionTable table = export_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 1, "FLIGHT.rec (a flight recording)");
  const std::string csv = r.text("csv");
  if (csv != "-") require_writable_parent(csv, "--csv");
  const FlightRecording recording = read_recording_file(args[0]);
  write_output(csv, recording_to_csv(recording));
  if (csv != "-") {
    std::cout << csv << ": " << recording.frame_count() << " frames\n";
  }
  return 0;
}

}  // namespace flyer::cli
