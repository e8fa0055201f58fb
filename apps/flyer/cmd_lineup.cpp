#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "recording/recording_start.h"
#include "render/filmstrip.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

OptionTable lineup_options() {
  OptionTable table("lineup", "GENOME... --out LINEUP.png",
                    "Creatures at their neutral pose, side by side to scale and labelled (the "
                    "article's Figure 16).");
  table.add({required(text_opt("out", nullptr, "PNG to write"), "the PNG to write"),
             int_opt("width", "1600", 16, 8192, "Width (pixels)"),
             int_opt("height", "600", 16, 8192, "Height (pixels)")});
  return table;
}

int run_lineup(int argc, char** argv) {
  const OptionTable table = lineup_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 100, "GENOME... (genome files)");
  const std::string out = r.text("out");
  require_writable_parent(out, "--out", ".png");
  LineupOptions o;
  o.width = static_cast<int>(r.integer("width"));
  o.height = static_cast<int>(r.integer("height"));
  std::vector<FlightRecording> creatures;
  for (const auto& path : args) {
    const CreatureModel m = load_creature(path);
    if (!m.viable) throw InputError(path + ": not viable: " + m.problems.front());
    creatures.push_back(neutral_recording(m));
  }
  std::string renderer;
  write_png(out, render_lineup(creatures, o, &renderer));
  note_renderer("lineup", renderer);
  std::printf("%s: %zu creatures\n", out.c_str(), creatures.size());
  return 0;
}

}  // namespace flyer::cli
