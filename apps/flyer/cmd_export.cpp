#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/gltf.h"
#include "export/recording_npz.h"
#include "export/viewer_data.h"
#include "recording/recording.h"
#include "recording/recording_csv.h"

namespace flyer::cli {

OptionTable export_options() {
  OptionTable table(
      "export", "FLIGHT.rec [--csv OUT.csv] [--npz OUT.npz] [--gltf OUT.glb] [--viewer OUT.js]",
      "Writes a recording for other programs: its trajectories as CSV (centre of "
      "mass, wingtips, attitude, speed, joint angles and torques) and/or its arrays "
      "as a NumPy archive (tools/flyer_rec.py reads the same) and/or the flight as an "
      "animated glTF 2.0 binary for Blender and three.js, and/or the report viewer's "
      "flight script (docs/FORMATS.md).");
  table.add({text_opt("csv", nullptr, "Output CSV file ('-' for stdout)"),
             text_opt("npz", nullptr, "Output NumPy archive (.npz)"),
             text_opt("gltf", nullptr, "Output animated glTF binary (.glb)"),
             text_opt("viewer", nullptr, "Output flight script for the report's 3D viewer (.js)")});
  return table;
}

int run_export(int argc, char** argv) {
  const OptionTable table = export_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 1, "FLIGHT.rec (a flight recording)");
  if (!r.given("csv") && !r.given("npz") && !r.given("gltf") && !r.given("viewer")) {
    throw InputError("--csv, --npz, --gltf or --viewer: required (where to write the flight)");
  }
  const std::string csv = r.given("csv") ? r.text("csv") : "";
  const std::string npz = r.given("npz") ? r.text("npz") : "";
  if (!csv.empty() && csv != "-") require_writable_parent(csv, "--csv");
  if (!npz.empty()) require_writable_parent(npz, "--npz", ".npz");
  const std::string gltf = r.given("gltf") ? r.text("gltf") : "";
  if (!gltf.empty()) require_writable_parent(gltf, "--gltf", ".glb");
  const std::string viewer = r.given("viewer") ? r.text("viewer") : "";
  if (!viewer.empty()) require_writable_parent(viewer, "--viewer");
  const FlightRecording recording = read_recording_file(args[0]);
  // With the CSV on standard output, the other outputs' lines go to standard error.
  std::ostream& say = csv == "-" ? std::cerr : std::cout;
  if (!csv.empty()) {
    write_output(csv, recording_to_csv(recording));
    if (csv != "-") std::cout << csv << ": " << recording.frame_count() << " frames\n";
  }
  if (!npz.empty()) {
    write_file_atomically(npz, recording_to_npz(recording));
    say << npz << ": " << recording.frame_count() << " frames, " << recording.body_count()
        << " bodies, " << recording.dof_count() << " dofs\n";
  }
  if (!gltf.empty()) {
    write_file_atomically(gltf, recording_to_glb(recording));
    say << gltf << ": " << recording.body_count() << " bodies, " << recording.frame_count()
        << " keyframes\n";
  }
  if (!viewer.empty()) {
    const std::string script =
        viewer_flight_script(recording, std::filesystem::path(args[0]).stem().string());
    write_file_atomically(viewer, script);
    say << viewer << ": " << script.size() << " bytes for " << recording.time.back()
        << " s of flight\n";
  }
  return 0;
}

}  // namespace flyer::cli
