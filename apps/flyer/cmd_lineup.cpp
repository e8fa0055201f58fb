#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "recording/recording_start.h"
#include "render/filmstrip.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

int run_lineup(int argc, char** argv) {
  auto options = make_options("lineup", "GENOME... --out LINEUP.png",
                              "Creatures at their neutral pose, side by side to scale and "
                              "labelled (the article's Figure 16).");
  options.add_options()("out", "PNG to write", cxxopts::value<std::string>())(
      "width", "Width (pixels)", cxxopts::value<int>()->default_value("1600"))(
      "height", "Height (pixels)", cxxopts::value<int>()->default_value("600"));
  const auto r = parse(options, argc, argv);
  const auto args = positionals(r, 1, 100, "GENOME... (genome files)");
  if (!r.count("out")) throw InputError("--out: required (the PNG to write)");
  const std::string out = r["out"].as<std::string>();
  require_writable_parent(out, "--out");
  LineupOptions o;
  o.width = r["width"].as<int>();
  o.height = r["height"].as<int>();
  require_range("width", o.width, 64, 8192);
  require_range("height", o.height, 64, 8192);
  std::vector<FlightRecording> creatures;
  for (const auto& path : args) {
    const CreatureModel m = load_creature(path);
    if (!m.viable) throw InputError(path + ": not viable: " + m.problems.front());
    creatures.push_back(neutral_recording(m));
  }
  std::string renderer;
  write_png(out, render_lineup(creatures, o, &renderer));
  std::printf("renderer: %s\n%s: %zu creatures\n", renderer.c_str(), out.c_str(), creatures.size());
  return 0;
}

}  // namespace flyer::cli
