// Rendering a recorded flight: a movie (MP4 and/or PNG frames) or a still. The rasterizer runs
// on the calling thread; encoders run beside it on their own threads.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "recording/recording.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/video/mp4_writer.h"

namespace flyer {

struct RenderOptions {
  int width = 1280;
  int height = 720;
  int fps = 30;
  double seconds = 0.0;  ///< Length of the movie (s); 0: the whole recording.
  CameraMode camera = CameraMode::kChase;
  double trail_seconds = 1.5;
  bool hud = true;
  AntiAliasing aa = AntiAliasing::kFxaa;
  Mp4Options mp4;
  int threads = 0;  ///< Rasterizer threads (LP_NUM_THREADS); 0: all cores.
};

/// What came out.
struct RenderResult {
  int frames = 0;
  double wall_s = 0.0;
  std::string gl_renderer;  ///< GL_RENDERER of the context used.
};

/// Called after each frame with (done, total).
using RenderProgress = std::function<void(int, int)>;

/// The movie's frame count: seconds x fps (the whole recording when seconds is 0). Throws
/// InputError when the recording is shorter than asked or empty.
int movie_frames(const FlightRecording& r, const RenderOptions& o);

/// Renders the movie to `mp4` (if not empty) and/or PNG frames frame_00000.png ... into
/// `frames_dir` (if not empty; it must not exist or be empty). Outputs appear only when
/// complete.
RenderResult render_movie(const FlightRecording& r, const RenderOptions& o,
                          const std::filesystem::path& mp4, const std::filesystem::path& frames_dir,
                          const RenderProgress& progress = nullptr);

/// The frame at time `t` (s) exactly as the movie would show it.
Image render_still(const FlightRecording& r, const RenderOptions& o, double t,
                   std::string* gl_renderer = nullptr);

/// The camera of every movie frame up to `frame` (the rig is smoothed frame by frame).
CameraPose camera_at(const FlightRecording& r, const RenderOptions& o, int frame);

}  // namespace flyer
