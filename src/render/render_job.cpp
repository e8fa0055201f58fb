#include "render/render_job.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "render/font.h"
#include "render/gl/gl_context.h"
#include "render/movie_output.h"
#include "render/render_tags.h"
#include "render/video/png_writer.h"

namespace flyer {

int movie_frames(const FlightRecording& r, const RenderOptions& o) {
  if (r.frame_count() == 0)
    throw InputError("the recording has no frames (a creature that never flew)");
  if (!(o.playback >= 0.01 && o.playback <= 10.0)) {
    throw InputError("--playback: " + format_number(o.playback) + " is not between 0.01 and 10");
  }
  const double duration = r.time.back();
  if (o.start_s < 0.0 || o.start_s >= duration) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "--at: %.3f s is not within the recording (0 to %.3f s)",
                  o.start_s, duration);
    throw InputError(buf);
  }
  const double seconds = o.seconds > 0.0 ? o.seconds : duration - o.start_s;
  if (o.start_s + seconds > duration + 1e-9) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "--seconds: %.3f s from %.3f s is past the end of the recording (%.3f s)",
                  seconds, o.start_s, duration);
    throw InputError(buf);
  }
  return std::max(1, static_cast<int>(std::lround(seconds / o.playback * o.fps)));
}

double movie_frame_time(const RenderOptions& o, int frame) {
  return o.start_s + frame * o.playback / o.fps;
}

double aliasing_limit_hz(int fps) {
  return 0.25 * fps;
}

double playback_for_wingbeat(double frequency_hz, int fps) {
  if (!(frequency_hz > 0.0)) return 1.0;
  const double wanted = fps / (12.0 * frequency_hz);
  for (double decade = 1.0; decade >= 1e-3; decade /= 10.0) {
    for (double step : {5.0, 2.0, 1.0}) {
      const double p = step * decade;
      if (p <= 1.0 && p <= wanted + 1e-12) return p;
    }
  }
  return 0.001;
}

std::string wingbeat_warning(const FlightRecording& r, const RenderOptions& o) {
  if (!(r.cycle_period_s > 0.0)) return "";
  const double f = 1.0 / r.cycle_period_s;
  if (f * o.playback <= aliasing_limit_hz(o.fps)) return "";
  char text[200];
  std::snprintf(
      text, sizeof text, "%s beats at %.3g Hz: use --playback %g or lower to see the wingbeat",
      r.name.empty() ? "the creature" : r.name.c_str(), f, playback_for_wingbeat(f, o.fps));
  return text;
}

namespace {

SceneOptions scene_options(const RenderOptions& o) {
  SceneOptions s;
  s.trail_seconds = o.trail_seconds;
  s.hud = o.hud;
  s.shadow = o.shadow;
  s.playback = o.playback;
  s.width = o.width;
  s.height = o.height;
  return s;
}

// The scene of one movie frame: the flight sampled at its time, and the ghost beside it.
Scene frame_scene(const FlightSampler& flight, const FlightSampler* ghost, double t,
                  const CameraPose& pose, const SceneOptions& so) {
  Scene s = build_scene(flight.recording(), flight.at(t), pose, so);
  if (ghost != nullptr) add_ghost(s, ghost->recording(), ghost->at(t));
  return s;
}

// The camera rig follows the flight in flight time, so slow motion shows the same path.
CameraPose follow(CameraRig& rig, const FlightSample& at, const RenderOptions& o, int frame) {
  return rig.update(at.com, at.com_velocity, frame == 0 ? 0.0 : o.playback / o.fps);
}

std::unique_ptr<FlightSampler> ghost_sampler(const FlightRecording& r, const RenderOptions& o) {
  if (o.ghost == nullptr) return nullptr;
  if (o.ghost->frame_count() == 0 || std::abs(o.ghost->time_step_s - r.time_step_s) > 1e-12) {
    throw InputError("the ghost flight has another time step than the flight");
  }
  return std::make_unique<FlightSampler>(*o.ghost);
}

}  // namespace

CameraPose camera_at(const FlightSampler& flight, const RenderOptions& o, int frame) {
  const FlightRecording& r = flight.recording();
  CameraRig rig(o.camera, r.morphometrics.half_span_m, r.com_at(0));
  CameraPose pose;
  for (int i = 0; i <= frame; ++i) pose = follow(rig, flight.at(movie_frame_time(o, i)), o, i);
  return pose;
}

Image render_still(const FlightRecording& r, const RenderOptions& o, double t,
                   std::string* gl_renderer) {
  if (r.frame_count() == 0) throw InputError("the recording has no frames");
  if (t < 0.0 || t > r.time.back() + 1e-9) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "--at: %.3f s is outside the recording (0 to %.3f s)", t,
                  r.time.back());
    throw InputError(buf);
  }
  GlContext context(o.width, o.height, o.threads);
  if (gl_renderer != nullptr) *gl_renderer = context.renderer();
  Renderer renderer(o.width, o.height, o.aa, default_font_path());
  const FlightSampler flight(r);
  const auto ghost = ghost_sampler(r, o);
  const int movie_frame = static_cast<int>(std::lround(t / o.playback * o.fps));
  const CameraPose pose = camera_at(flight, o, movie_frame);
  Image img;
  renderer.render(frame_scene(flight, ghost.get(), t, pose, scene_options(o)), img);
  return img;
}

RenderResult render_movie(const FlightRecording& r, const RenderOptions& o,
                          const std::filesystem::path& mp4, const std::filesystem::path& frames_dir,
                          const RenderProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const int total = movie_frames(r, o);
  RenderResult result;
  GlContext context(o.width, o.height, o.threads);
  result.gl_renderer = context.renderer();
  Renderer renderer(o.width, o.height, o.aa, default_font_path());
  MovieOutput output(mp4, frames_dir, o, render_provenance(r, o));
  const FlightSampler flight(r);
  const auto ghost = ghost_sampler(r, o);
  CameraRig rig(o.camera, r.morphometrics.half_span_m, r.com_at(0));
  // A movie that starts late finds the camera where the whole movie's is at its start: the
  // rig follows the flight from 0 at the frame spacing up to there.
  const double spacing = o.playback / o.fps;
  double followed = 0.0;
  int warm = 0;
  for (; warm * spacing < o.start_s - 1e-12; ++warm) {
    followed = warm * spacing;
    const FlightSample at = flight.at(followed);
    rig.update(at.com, at.com_velocity, warm == 0 ? 0.0 : spacing);
  }
  const SceneOptions so = scene_options(o);
  for (int i = 0; i < total && !output.failed(); ++i) {
    const double t = movie_frame_time(o, i);
    const FlightSample at = flight.at(t);
    const CameraPose pose =
        rig.update(at.com, at.com_velocity, i == 0 ? (warm == 0 ? 0.0 : t - followed) : spacing);
    std::shared_ptr<Image> img = output.frame();
    renderer.render(frame_scene(flight, ghost.get(), t, pose, so), *img, output.bottom_up());
    output.push(img);
    result.frames = i + 1;
    if (progress) progress(i + 1, total);
  }
  output.finish(result);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace flyer
