// Frames per second of the renderer: rendering alone (scene built and read back, no output)
// and rendering plus H.264 encoding (render_movie to an MP4), for one recording, size and
// anti-aliasing. Prints one JSON object. Used by bench/render_bench.sh.
//   bench_render FLIGHT.rec WIDTH HEIGHT fxaa|msaa|none FRAMES [PRESET]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "recording/recording.h"
#include "render/font.h"
#include "render/gl/gl_context.h"
#include "render/render_job.h"
#include "render/renderer.h"

using namespace flyer;

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_render FLIGHT.rec WIDTH HEIGHT AA FRAMES [PRESET]\n");
    return 2;
  }
  const FlightRecording r = read_recording_file(argv[1]);
  RenderOptions o;
  o.width = std::atoi(argv[2]);
  o.height = std::atoi(argv[3]);
  o.aa = anti_aliasing_from_name(argv[4]);
  const int frames = std::atoi(argv[5]);
  if (argc > 6) o.mp4.preset = argv[6];
  o.seconds = static_cast<double>(frames) / o.fps;

  // Rendering alone, the frames the movie would show.
  double render_fps = 0.0;
  std::string gl_renderer;
  {
    GlContext context(o.width, o.height, o.threads);
    gl_renderer = context.renderer();
    Renderer renderer(o.width, o.height, o.aa, default_font_path());
    CameraRig rig(o.camera, r.morphometrics.half_span_m, r.com_at(0));
    SceneOptions so;
    so.width = o.width;
    so.height = o.height;
    Image img;
    // One frame first: shader compilation is not what is measured.
    const FlightSampler flight(r);
    renderer.render(
        build_scene(r, flight.frame(0), rig.update(r.com_at(0), r.com_velocity_at(0), 0.0), so),
        img, true);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      const FlightSample at = flight.at(movie_frame_time(o, i));
      const CameraPose pose = rig.update(at.com, at.com_velocity, 1.0 / o.fps);
      renderer.render(build_scene(r, at, pose, so), img, true);
    }
    render_fps =
        frames / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // Rendering and encoding, as flyer render does it.
  const auto out = std::filesystem::temp_directory_path() / "flyer_bench_render.mp4";
  const RenderResult res = render_movie(r, o, out, {});
  std::filesystem::remove(out);
  std::printf(
      "{\"width\": %d, \"height\": %d, \"aa\": \"%s\", \"preset\": \"%s\", \"frames\": %d, "
      "\"render_fps\": %.1f, \"render_encode_fps\": %.1f, \"gl_renderer\": \"%s\"}\n",
      o.width, o.height, argv[4], o.mp4.preset.c_str(), frames, render_fps, res.frames / res.wall_s,
      gl_renderer.c_str());
  return 0;
}
