// Rendering a recorded flight: a movie (MP4 and/or PNG frames) or a still. The rasterizer runs
// on the calling thread; encoders run beside it on their own threads.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "recording/flight_sample.h"
#include "recording/recording.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/video/movie_writer.h"

namespace flyer {

struct RenderOptions {
  int width = 1280;
  int height = 720;
  int fps = 30;
  double start_s = 0.0;  ///< Flight time of the first frame (s); the camera is where the whole
                         ///< movie's would be then.
  double seconds = 0.0;  ///< Length of flight shown (s); 0: the rest of the recording.
  /// Playback speed: flight seconds per movie second (0.1: ten times slower than real time).
  /// The movie lasts seconds / playback; each frame shows the flight at its exact time.
  double playback = 1.0;
  bool shadow = true;  ///< The creature's shadow on the ground.
  /// Drawn as a translucent ghost in every frame (the undisturbed twin of a disturbed flight);
  /// not owned. It must have the flight's time step.
  const FlightRecording* ghost = nullptr;
  CameraMode camera = CameraMode::kChase;
  double trail_seconds = 1.5;
  bool hud = true;
  AntiAliasing aa = AntiAliasing::kFxaa;
  MovieOptions mp4;
  int threads = 0;  ///< Rasterizer threads (LP_NUM_THREADS); 0: all cores.
};

/// What came out.
struct RenderResult {
  int frames = 0;
  double wall_s = 0.0;
  std::string gl_renderer;            ///< GL_RENDERER of the context used.
  std::vector<std::string> warnings;  ///< For the user (a GIF over kGifSizeCap).
};

/// A GIF larger than this (bytes) gets a warning: slides and READMEs take it badly.
inline constexpr std::uintmax_t kGifSizeCap = 10'000'000;

/// Called after each frame with (done, total).
using RenderProgress = std::function<void(int, int)>;

/// The movie's frame count: seconds / playback x fps (the whole recording when seconds is 0).
/// Throws InputError when the recording is shorter than asked or empty.
int movie_frames(const FlightRecording& r, const RenderOptions& o);

/// Renders the movie to `mp4` (if not empty: .mp4, .webm or .gif by its extension) and/or PNG
/// frames frame_00000.png ... into `frames_dir` (if not empty; it must not exist or be
/// empty), each carrying render_provenance (render/render_tags.h). Outputs appear only when
/// complete.
RenderResult render_movie(const FlightRecording& r, const RenderOptions& o,
                          const std::filesystem::path& mp4, const std::filesystem::path& frames_dir,
                          const RenderProgress& progress = nullptr);

/// The frame at flight time `t` (s) exactly as the movie would show it.
Image render_still(const FlightRecording& r, const RenderOptions& o, double t,
                   std::string* gl_renderer = nullptr);

/// Flight time (s) shown by movie frame `frame`.
double movie_frame_time(const RenderOptions& o, int frame);

/// The camera of every movie frame up to `frame` (the rig is smoothed frame by frame).
CameraPose camera_at(const FlightSampler& flight, const RenderOptions& o, int frame);

/// The wingbeat frequency (Hz) × playback above which a movie at `fps` aliases the wingbeat:
/// a quarter of the frame rate (fewer than four frames a beat).
double aliasing_limit_hz(int fps);
/// The playback speed, on a 1-2-5 scale and at most 1, that shows at least twelve frames of each
/// wingbeat of a creature beating at `frequency_hz` in a movie at `fps`.
double playback_for_wingbeat(double frequency_hz, int fps);
/// A warning when the movie would alias the wingbeat ("S1 beats at 20 Hz: use --playback 0.1
/// or lower to see the wingbeat"), else empty. Gliders (no cycle) never warn.
std::string wingbeat_warning(const FlightRecording& r, const RenderOptions& o);

}  // namespace flyer
