#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "render/filmstrip.h"
#include "render/render_tags.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

OptionTable filmstrip_options() {
  OptionTable table(
      "filmstrip",
      "(FLIGHT.rec | GENOME.json) [--every N | --playback X [--fps F]] [--count K] --out STRIP.png",
      "Consecutive images of a flight side by side, the wingtip trajectory drawn over them "
      "(the article's Figures 24-26): every N recorded steps, or with --playback the consecutive "
      "frames of the movie at that playback (every X / F seconds, each at its exact time).");
  table
      .add({acts_in(int_opt("every", "10", 1, 1e7, "Recorded steps between images"), "steps"),
            real_opt("playback", nullptr, 0.01, 10,
                     "Instead of --every: the frames of the movie at this playback speed"),
            acts_in(int_opt("fps", "30", 1, 240, "Frames per second of that movie"), "playback"),
            int_opt("count", "8", 1, 1000, "Images"),
            int_opt("start", "0", 0, 1e9, "First recorded step"),
            int_opt("columns", "0", 0, 1000, "Images per row; 0: one row"),
            int_opt("width", "320", 16, 4096, "Width of each image (pixels)"),
            int_opt("height", "320", 16, 4096, "Height of each image (pixels)"),
            in_group(int_opt("size", nullptr, 16, 4096, "Deprecated: use --width and --height"),
                     "Deprecated"),
            text_opt("camera", "side", "side, chase, top, front or fixed"),
            acts_in(real_opt("seconds", "10", 1e-6, 1e5, "Seconds to simulate when given a genome"),
                    "genome"),
            required(text_opt("out", nullptr, "PNG to write"), "the PNG to write")})
      .add(flight_options())
      .mode("steps", "images every N recorded steps (without --playback)")
      .mode("playback", "--playback");
  return table;
}

int run_filmstrip(int argc, char** argv) {
  const OptionTable table = filmstrip_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 1, "FLIGHT.rec or GENOME.json");
  const std::string out = r.text("out");
  require_writable_parent(out, "--out", ".png");
  FilmstripOptions o;
  o.every = static_cast<int>(r.integer("every"));
  if (r.given("playback")) {
    if (r.given("every")) throw InputError("--playback: give --every or --playback, not both");
    o.interval_s = r.real("playback") / static_cast<double>(r.integer("fps"));
  }
  r.act_in({r.given("playback") ? "playback" : "steps",
            is_recording_file(args[0]) ? "recording" : "genome"});
  o.count = static_cast<int>(r.integer("count"));
  o.start = static_cast<int>(r.integer("start"));
  o.columns = static_cast<int>(r.integer("columns"));
  o.panel_width = static_cast<int>(r.integer("width"));
  o.panel_height = static_cast<int>(r.integer("height"));
  if (r.given("size")) {
    if (r.given("width") || r.given("height")) {
      throw InputError("--size: give --width and --height instead, not both");
    }
    std::fprintf(stderr,
                 "flyer filmstrip: note: --size is deprecated and goes in the next release: use "
                 "--width and --height\n");
    o.panel_width = o.panel_height = static_cast<int>(r.integer("size"));
  }
  o.camera = camera_mode_from_name(r.text("camera"));
  const double seconds = r.real("seconds");
  const FlightRecording rec = recording_or_simulation(args[0], r, seconds);
  std::string renderer;
  const Image strip = render_filmstrip(rec, o, &renderer);
  write_png(out, strip, filmstrip_provenance(rec, o));
  note_renderer("filmstrip", renderer);
  if (o.interval_s > 0.0) {
    std::printf("%s: %d images every %.4g s (playback %g at %d fps), %dx%d\n", out.c_str(), o.count,
                o.interval_s, r.real("playback"), static_cast<int>(r.integer("fps")), strip.width,
                strip.height);
  } else {
    std::printf("%s: %d images every %d steps (%.3f s), %dx%d\n", out.c_str(), o.count, o.every,
                o.every * rec.time_step_s, strip.width, strip.height);
  }
  return 0;
}

}  // namespace flyer::cli
