#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "render/filmstrip.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

int run_filmstrip(int argc, char** argv) {
  auto options = make_options(
      "filmstrip", "(FLIGHT.rec | GENOME.json) --every N --count K --out STRIP.png",
      "Consecutive images of a flight side by side, the wingtip trajectory drawn over them "
      "(the article's Figures 24-26).");
  options.add_options()("every", "Recorded steps between images",
                        cxxopts::value<int>()->default_value("10"))(
      "count", "Images", cxxopts::value<int>()->default_value("8"))(
      "start", "First recorded step", cxxopts::value<int>()->default_value("0"))(
      "columns", "Images per row (default: one row)", cxxopts::value<int>()->default_value("0"))(
      "size", "Size of each image (pixels, square)", cxxopts::value<int>()->default_value("320"))(
      "camera", "side, chase, top, front or fixed",
      cxxopts::value<std::string>()->default_value("side"))(
      "seconds", "Seconds to simulate when given a genome",
      cxxopts::value<double>()->default_value("10"))("out", "PNG to write",
                                                     cxxopts::value<std::string>());
  add_sim_options(options);
  const auto r = parse(options, argc, argv);
  const auto args = positionals(r, 1, 1, "FLIGHT.rec or GENOME.json");
  if (!r.count("out")) throw InputError("--out: required (the PNG to write)");
  const std::string out = r["out"].as<std::string>();
  require_writable_parent(out, "--out");
  FilmstripOptions o;
  o.every = r["every"].as<int>();
  o.count = r["count"].as<int>();
  o.start = r["start"].as<int>();
  o.columns = r["columns"].as<int>();
  require_range("every", o.every, 1, 1e7);
  require_range("count", o.count, 1, 1000);
  require_range("start", o.start, 0, 1e9);
  require_range("columns", o.columns, 0, 1000);
  o.panel_width = o.panel_height = r["size"].as<int>();
  require_range("size", o.panel_width, 32, 4096);
  o.camera = camera_mode_from_name(r["camera"].as<std::string>());
  const double seconds = r["seconds"].as<double>();
  require_range("seconds", seconds, 1e-6, 1e5);
  const FlightRecording rec = recording_or_simulation(args[0], r, seconds);
  std::string renderer;
  const Image strip = render_filmstrip(rec, o, &renderer);
  write_png(out, strip);
  std::printf("renderer: %s\n%s: %d images every %d steps (%.3f s), %dx%d\n", renderer.c_str(),
              out.c_str(), o.count, o.every, o.every * rec.time_step_s, strip.width, strip.height);
  return 0;
}

}  // namespace flyer::cli
