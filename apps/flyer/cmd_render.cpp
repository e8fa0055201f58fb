#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "progress.h"
#include "render/render_job.h"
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

void add_picture_options(cxxopts::Options& options) {
  options.add_options("Picture")("width", "Image width (pixels)",
                                 cxxopts::value<int>()->default_value("1280"))(
      "height", "Image height (pixels)", cxxopts::value<int>()->default_value("720"))(
      "camera", "chase, side, top, front or fixed",
      cxxopts::value<std::string>()->default_value("chase"))(
      "trails", "Length of the wingtip and centre-of-mass trails (s); 0 for none",
      cxxopts::value<double>()->default_value("1.5"))("no-hud", "No text line")(
      "aa", "Anti-aliasing: fxaa (movies' default), msaa (stills' default) or none",
      cxxopts::value<std::string>())("render-threads", "Rasterizer threads (default: all cores)",
                                     cxxopts::value<int>());
}

}  // namespace

int run_render(int argc, char** argv) {
  auto options = make_options(
      "render",
      "(FLIGHT.rec | GENOME.json) [--out MOVIE.mp4] [--frames DIR] [--still OUT.png --at T] "
      "[--width W --height H --fps F --seconds S --camera C --trails SECONDS --no-hud]",
      "Renders a flight offline (OSMesa): an H.264 MP4, PNG frames, or one still. From a genome "
      "it simulates first, as flyer simulate does.");
  options.add_options()("out", "MP4 movie to write", cxxopts::value<std::string>())(
      "frames", "Folder for PNG frames frame_00000.png ...", cxxopts::value<std::string>())(
      "still", "Write one frame to this PNG", cxxopts::value<std::string>())(
      "at", "Time of the still (s)", cxxopts::value<double>()->default_value("0"))(
      "fps", "Frames per second", cxxopts::value<int>()->default_value("30"))(
      "seconds", "Movie length (s); default: the whole recording (10 s simulated from a genome)",
      cxxopts::value<double>())("crf", "H.264 quality (0-51, lower is better)",
                                cxxopts::value<int>()->default_value("23"))(
      "preset", "libx264 preset (veryfast: half the file size, two thirds of the speed)",
      cxxopts::value<std::string>()->default_value("ultrafast"));
  add_picture_options(options);
  add_sim_options(options);
  const auto r = parse(options, argc, argv);
  const auto args = positionals(r, 1, 1, "FLIGHT.rec or GENOME.json");
  const std::string out = r.count("out") ? r["out"].as<std::string>() : "";
  const std::string frames = r.count("frames") ? r["frames"].as<std::string>() : "";
  const std::string still = r.count("still") ? r["still"].as<std::string>() : "";
  if (out.empty() && frames.empty() && still.empty()) {
    throw InputError("nothing to write: give --out MOVIE.mp4, --frames DIR or --still OUT.png");
  }
  RenderOptions o;
  o.width = r["width"].as<int>();
  o.height = r["height"].as<int>();
  require_range("width", o.width, 16, 8192);
  require_range("height", o.height, 16, 8192);
  o.fps = r["fps"].as<int>();
  require_range("fps", o.fps, 1, 240);
  o.camera = camera_mode_from_name(r["camera"].as<std::string>());
  o.trail_seconds = r["trails"].as<double>();
  require_range("trails", o.trail_seconds, 0, 1e4);
  o.hud = r.count("no-hud") == 0;
  o.mp4.crf = r["crf"].as<int>();
  require_range("crf", o.mp4.crf, 0, 51);
  o.mp4.preset = r["preset"].as<std::string>();
  if (r.count("render-threads")) {
    o.threads = r["render-threads"].as<int>();
    require_range("render-threads", o.threads, 1, 256);
  }
  double seconds = 0.0;
  if (r.count("seconds")) {
    seconds = r["seconds"].as<double>();
    require_range("seconds", seconds, 1e-6, 1e5);
  }
  for (const auto& [path, option] : {std::pair{out, "--out"}, std::pair{still, "--still"}}) {
    if (!path.empty()) require_writable_parent(path, option);
  }
  if (!frames.empty()) {
    const std::filesystem::path fp(frames);
    require_writable_parent(fp.has_filename() ? fp : fp.parent_path(), "--frames");
  }

  const bool from_genome = !is_recording_file(args[0]);
  const FlightRecording rec =
      recording_or_simulation(args[0], r, from_genome ? (seconds > 0 ? seconds : 10.0) : 0.0);
  o.seconds = seconds;
  Progress progress;
  if (!still.empty()) {
    RenderOptions so = o;
    so.aa = anti_aliasing_from_name(r.count("aa") ? r["aa"].as<std::string>() : "msaa");
    std::string renderer;
    const Image img = render_still(rec, so, r["at"].as<double>(), &renderer);
    write_png(still, img);
    std::printf("renderer: %s\n%s: %dx%d still at t = %.3f s\n", renderer.c_str(), still.c_str(),
                img.width, img.height, r["at"].as<double>());
  }
  if (!out.empty() || !frames.empty()) {
    o.aa = anti_aliasing_from_name(r.count("aa") ? r["aa"].as<std::string>() : "fxaa");
    if (!out.empty()) {
      o.width = even(o.width, "width");
      o.height = even(o.height, "height");
    }
    const int total = movie_frames(rec, o);
    const auto t0 = std::chrono::steady_clock::now();
    const RenderResult res = render_movie(rec, o, out, frames, [&](int done, int n) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (el < 1.0 && done < n) return;
      char line[160];
      std::snprintf(line, sizeof line, "frame %d/%d  %.1f fps  ETA %s", done, n, done / el,
                    format_duration((n - done) / std::max(done / el, 1e-9)).c_str());
      progress.show(line, done == n);
    });
    progress.finish();
    std::printf("renderer: %s\n", res.gl_renderer.c_str());
    if (!out.empty()) {
      std::printf("%s: %d frames, %dx%d, %d fps, %.2f s of flight\n", out.c_str(), res.frames,
                  o.width, o.height, o.fps, double(total) / o.fps);
    }
    if (!frames.empty()) std::printf("%s: %d PNG frames\n", frames.c_str(), res.frames);
    std::printf("rendered in %.2f s (%.1f frames/s)\n", res.wall_s, res.frames / res.wall_s);
  }
  return 0;
}

}  // namespace flyer::cli
