#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "progress.h"
#include "render/render_job.h"
#include "render/render_tags.h"
#include "render/video/movie_writer.h"
#include "render/video/png_writer.h"

namespace flyer::cli {
namespace {

// Rounds an odd size down to even (H.264 needs even sizes), with a warning.
int even(int v, const char* name) {
  if (v % 2 != 0) {
    std::fprintf(stderr, "flyer render: warning: --%s %d is odd, using %d\n", name, v, v - 1);
    return v - 1;
  }
  return v;
}

// The picture options of render: image size, camera, trails, text line, anti-aliasing.
std::vector<Opt> picture_options() {
  std::vector<Opt> opts = {
      int_opt("width", "1280", 16, 8192, "Image width (pixels)"),
      int_opt("height", "720", 16, 8192, "Image height (pixels)"),
      text_opt("camera", "chase", "chase, side, top, front or fixed"),
      real_opt("trails", "1.5", 0, 1e4,
               "Length of the wingtip and centre-of-mass trails (s); 0 for none"),
      flag_opt("no-hud", "No text line"),
      text_opt("aa", nullptr,
               "Anti-aliasing: fxaa, msaa or none (default: fxaa for movies, msaa for stills)"),
      int_opt("threads", nullptr, 1, 256, "Rasterizer threads (default: all cores)")};
  for (Opt& o : opts) o.group = "Picture";
  return opts;
}

}  // namespace

OptionTable render_options() {
  OptionTable table(
      "render",
      "(FLIGHT.rec | GENOME.json) [--out MOVIE.mp4] [--frames DIR] [--still OUT.png] [--at T] "
      "[--width W --height H --fps F --seconds S --playback X --camera C --trails SECONDS --no-hud "
      "--no-shadow]",
      "Renders a flight offline (OSMesa): a movie (--out: H.264 MP4, VP9 WebM or GIF by the "
      "extension), PNG frames, or one still, each tagged with its provenance (flyer info shows "
      "it). From a genome it simulates first, as flyer simulate does.");
  table
      .add({text_opt("out", nullptr, "Movie to write: .mp4, .webm or .gif"),
            text_opt("frames", nullptr, "Folder for PNG frames frame_00000.png ..."),
            text_opt("still", nullptr, "Write one frame to this PNG"),
            real_opt("at", "0", 0, 1e5, "Time of the still, and where the movie starts (s)"),
            acts_in(int_opt("fps", "30", 1, 240, "Frames per second"), "movie"),
            acts_in(real_opt("seconds", nullptr, 1e-6, 1e5,
                             "Seconds of flight shown; default: the rest of the recording (10 s "
                             "simulated from a genome)"),
                    "movie,genome"),
            acts_in(int_opt("crf", "23", 0, 51, "Quality (H.264 0-51, VP9 0-63; lower is better)"),
                    "mp4,webm"),
            acts_in(text_opt("preset", "ultrafast",
                             "libx264 preset (veryfast: half the file size, two thirds of the "
                             "speed)"),
                    "mp4")})
      .add(picture_options())
      .add(movie_options(false))
      .add(flight_options())
      .alias("render-threads", "threads")
      .mode("movie", "a movie or frames (--out or --frames)")
      .mode("still", "a still (--still)")
      .mode("genome", "a genome, which is simulated first")
      .mode("mp4", "an MP4 (--out *.mp4)")
      .mode("webm", "a WebM (--out *.webm)");
  return table;
}

int run_render(int argc, char** argv) {
  const OptionTable table = render_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 1, "FLIGHT.rec or GENOME.json");
  const std::string out = r.given("out") ? r.text("out") : "";
  const std::string frames = r.given("frames") ? r.text("frames") : "";
  const std::string still = r.given("still") ? r.text("still") : "";
  if (out.empty() && frames.empty() && still.empty()) {
    throw InputError("nothing to write: give --out MOVIE.mp4, --frames DIR or --still OUT.png");
  }
  std::vector<std::string> modes;
  if (!out.empty() || !frames.empty()) modes.push_back("movie");
  if (!still.empty()) modes.push_back("still");
  if (!is_recording_file(args[0])) modes.push_back("genome");
  if (!out.empty() && movie_format(out) == MovieFormat::kMp4) modes.push_back("mp4");
  if (!out.empty() && movie_format(out) == MovieFormat::kWebm) modes.push_back("webm");
  r.act_in(modes);
  RenderOptions o;
  o.width = static_cast<int>(r.integer("width"));
  o.height = static_cast<int>(r.integer("height"));
  o.fps = static_cast<int>(r.integer("fps"));
  o.camera = camera_mode_from_name(r.text("camera"));
  o.trail_seconds = r.real("trails");
  o.hud = !r.flag("no-hud");
  o.mp4.crf = static_cast<int>(r.integer("crf"));
  o.mp4.preset = r.text("preset");
  check_x264_preset(o.mp4.preset);
  if (r.given("threads")) o.threads = static_cast<int>(r.integer("threads"));
  movie_options_from(r, o);
  const double seconds = r.given("seconds") ? r.real("seconds") : 0.0;
  if (!out.empty()) movie_format(out);  // an unknown extension is refused before any work
  for (const auto& [path, option] : {std::pair{out, "--out"}, std::pair{still, "--still"}}) {
    if (!path.empty()) require_writable_parent(path, option, path == still ? ".png" : nullptr);
  }
  if (!frames.empty()) {
    const std::filesystem::path fp(frames);
    require_writable_parent(fp.has_filename() ? fp : fp.parent_path(), "--frames");
  }

  const bool from_genome = !is_recording_file(args[0]);
  const bool movie = !out.empty() || !frames.empty();
  const double at = r.real("at");
  // From a genome a movie's --seconds count from --at: the flight is simulated that far.
  const double simulated = seconds > 0 ? seconds + (movie ? at : 0.0) : std::max(10.0, at);
  const FlightRecording rec = recording_or_simulation(args[0], r, from_genome ? simulated : 0.0);
  o.seconds = seconds;
  o.start_s = movie ? at : 0.0;
  if (movie && !out.empty()) {
    o.width = even(o.width, "width");
    o.height = even(o.height, "height");
  }
  const int total = movie ? movie_frames(rec, o) : 0;  // its --at and --seconds, before any work
  Progress progress;
  if (!still.empty()) {
    RenderOptions so = o;
    so.start_s = 0.0;
    so.aa = anti_aliasing_from_name(r.given("aa") ? r.text("aa") : "msaa");
    std::string renderer;
    const Image img = render_still(rec, so, at, &renderer);
    write_png(still, img, still_provenance(rec, so, at));
    note_renderer("render", renderer);
    std::printf("%s: %dx%d still at t = %.3f s\n", still.c_str(), img.width, img.height, at);
  }
  if (movie) {
    o.aa = anti_aliasing_from_name(r.given("aa") ? r.text("aa") : "fxaa");
    warn_about_wingbeat("render", rec, o);
    const RenderResult res = render_movie(rec, o, out, frames, frame_progress(progress));
    progress.finish();
    note_renderer("render", res.gl_renderer);
    if (!out.empty()) {
      std::printf("%s: %d frames, %dx%d, %d fps, %.2f s of flight at playback %g (%.2f s)\n",
                  out.c_str(), res.frames, o.width, o.height, o.fps,
                  double(total) / o.fps * o.playback, o.playback, double(total) / o.fps);
    }
    if (!frames.empty()) std::printf("%s: %d PNG frames\n", frames.c_str(), res.frames);
    for (const std::string& w : res.warnings)
      std::fprintf(stderr, "flyer render: warning: %s\n", w.c_str());
    std::printf("rendered in %.2f s (%.1f frames/s)\n", res.wall_s, res.frames / res.wall_s);
  }
  return 0;
}

}  // namespace flyer::cli
