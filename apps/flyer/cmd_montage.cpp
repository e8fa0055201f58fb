#include <cstdio>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "progress.h"
#include "render/montage.h"
#include "render/video/movie_writer.h"

namespace flyer::cli {

OptionTable montage_options() {
  OptionTable table(
      "montage", "FLIGHT.rec... --out MOVIE.mp4 [--grid CxR] [--labels A,B,...]",
      "Several flights in one movie, tiled and time-synchronised, each tile with its own "
      "camera, its label and the time; the movie lasts as long as the longest flight (a "
      "shorter one stays at its last pose). Flights of different time steps are each sampled "
      "at the frame times.");
  table
      .add({required(text_opt("out", nullptr, "Movie to write: .mp4, .webm or .gif"),
                     "the movie to write"),
            text_opt("grid", nullptr, "Tiles as CxR (default: the squarest grid)"),
            text_opt("labels", nullptr, "Comma-separated labels, one per flight (default: names)"),
            int_opt("width", "1280", 16, 8192, "Movie width"),
            int_opt("height", "720", 16, 8192, "Movie height"),
            int_opt("fps", "30", 1, 240, "Frames per second"),
            real_opt("seconds", nullptr, 1e-6, 1e5, "Seconds of flight (default: the longest)"),
            text_opt("camera", "chase", "chase, side, top, front or fixed"),
            real_opt("trails", "1.5", 0, 1e4, "Trail length (s)"),
            int_opt("threads", nullptr, 1, 256, "Rasterizer threads (default: all cores)"),
            quiet_option()})
      .add(movie_options(false));
  return table;
}

namespace {

std::pair<int, int> parse_tiles(const std::string& text) {
  int c = 0, r = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &c, &x, &r, &extra) != 3 || (x != 'x' && x != 'X') ||
      c < 1 || r < 1 || c > 16 || r > 16) {
    throw InputError("--grid: \"" + text + "\" is not CxR with 1 to 16 each (e.g. 2x2)");
  }
  return {c, r};
}

}  // namespace

int run_montage(int argc, char** argv) {
  const OptionTable table = montage_options();
  const Args r = table.parse(argc, argv);
  const auto paths = r.positionals(1, 256, "FLIGHT.rec recordings");
  const std::string out = r.text("out");
  movie_format(out);
  require_writable_parent(out, "--out");
  MontageOptions o;
  o.render.width = static_cast<int>(r.integer("width"));
  o.render.height = static_cast<int>(r.integer("height"));
  o.render.fps = static_cast<int>(r.integer("fps"));
  o.render.seconds = r.given("seconds") ? r.real("seconds") : 0.0;
  o.render.camera = camera_mode_from_name(r.text("camera"));
  o.render.trail_seconds = r.real("trails");
  if (r.given("threads")) o.render.threads = static_cast<int>(r.integer("threads"));
  movie_options_from(r, o.render);
  if (r.given("grid")) std::tie(o.columns, o.rows) = parse_tiles(r.text("grid"));
  std::vector<std::string> labels;
  if (r.given("labels")) {
    std::stringstream ss(r.text("labels"));
    for (std::string l; std::getline(ss, l, ',');) labels.push_back(l);
  }
  std::vector<FlightRecording> flights;
  for (const auto& p : paths) {
    if (!is_recording_file(p))
      throw InputError(p + ": not a flight recording (flyer simulate --out)");
    flights.push_back(read_recording_file(p));
  }
  montage_grid(static_cast<int>(flights.size()), o);  // a grid too small fails before any work
  Progress progress(r.flag("quiet"));
  const RenderResult res =
      render_montage(flights, labels, o, out, frame_progress(progress, "montage: "));
  progress.finish();
  for (const std::string& w : res.warnings)
    std::fprintf(stderr, "flyer montage: warning: %s\n", w.c_str());
  const auto [c, rows] = montage_grid(static_cast<int>(flights.size()), o);
  std::printf(
      "%s: %zu flights in %dx%d tiles, %d frames at %d fps, playback %g; rendered in %.2f s (%.1f "
      "frames/s)\n",
      out.c_str(), flights.size(), c, rows, res.frames, o.render.fps, o.render.playback, res.wall_s,
      res.frames / res.wall_s);
  return 0;
}

}  // namespace flyer::cli
