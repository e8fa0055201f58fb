#include "render/montage.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "render/font.h"
#include "render/gl/gl_context.h"
#include "render/movie_output.h"
#include "render/render_tags.h"

namespace flyer {

std::pair<int, int> montage_grid(int n, const MontageOptions& o) {
  if (n < 1) throw InputError("a montage needs at least one recording");
  if (o.columns > 0 || o.rows > 0) {
    const int c = std::max(o.columns, 1), r = std::max(o.rows, 1);
    if (c * r < n) {
      throw InputError("--grid: " + std::to_string(c) + "x" + std::to_string(r) + " holds " +
                       std::to_string(c * r) + " tiles for " + std::to_string(n) + " recordings");
    }
    return {c, r};
  }
  const int c = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  return {c, (n + c - 1) / c};
}

int montage_frames(const std::vector<FlightRecording>& flights, const MontageOptions& o) {
  int longest = 0;
  for (const FlightRecording& r : flights) {
    RenderOptions ro = o.render;
    if (ro.seconds > 0.0 && r.frame_count() > 0) ro.seconds = std::min(ro.seconds, r.time.back());
    longest = std::max(longest, movie_frames(r, ro));
  }
  return longest;
}

RenderResult render_montage(const std::vector<FlightRecording>& flights,
                            const std::vector<std::string>& labels, const MontageOptions& o,
                            const std::filesystem::path& movie, const RenderProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(flights.size());
  const auto [columns, rows] = montage_grid(n, o);
  if (!labels.empty() && static_cast<int>(labels.size()) != n) {
    throw InputError("--labels: " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(n) + " recordings");
  }
  const int total = montage_frames(flights, o);
  // Tiles of one size; the whole frame even in both directions (H.264, VP9).
  int tile_w = o.render.width / columns, tile_h = o.render.height / rows;
  if ((tile_w * columns) % 2 != 0) --tile_w;
  if ((tile_h * rows) % 2 != 0) --tile_h;
  if (tile_w < 16 || tile_h < 16) throw InputError("--width, --height: tiles under 16 pixels");
  RenderOptions whole = o.render;
  whole.width = tile_w * columns;
  whole.height = tile_h * rows;

  RenderResult result;
  GlContext context(tile_w, tile_h, o.render.threads);
  result.gl_renderer = context.renderer();
  Renderer renderer(tile_w, tile_h, o.render.aa, default_font_path());
  Provenance tags = render_provenance(flights.front(), whole);
  std::string names;
  for (int k = 0; k < n; ++k)
    names += (k ? ", " : "") + (labels.empty() ? flights[k].name : labels[k]);
  tags["flyer_creature"] = names;
  tags["flyer_render"] += ", montage " + std::to_string(columns) + "x" + std::to_string(rows);
  MovieOutput output(movie, {}, whole, tags);

  std::vector<FlightSampler> samplers;
  std::vector<CameraRig> rigs;
  for (const FlightRecording& r : flights) {
    if (r.frame_count() == 0) throw InputError(r.name + ": the recording has no frames");
    samplers.emplace_back(r);
    rigs.emplace_back(o.render.camera, r.morphometrics.half_span_m, r.com_at(0));
  }
  SceneOptions so;
  so.trail_seconds = o.render.trail_seconds;
  so.hud = false;  // the long text line does not fit a tile: a label and the time instead
  so.shadow = o.render.shadow;
  so.width = tile_w;
  so.height = tile_h;
  const float text = std::max(10.0f, std::min(tile_h * 0.06f, tile_w / 24.0f));
  Image tile;
  for (int i = 0; i < total && !output.failed(); ++i) {
    const double t = movie_frame_time(o.render, i);
    std::shared_ptr<Image> frame = output.frame();
    frame->width = whole.width;
    frame->height = whole.height;
    frame->bottom_up = false;
    frame->rgba.assign(static_cast<std::size_t>(whole.width) * whole.height * 4, 40);
    for (int k = 0; k < n; ++k) {
      const FlightRecording& r = flights[k];
      const FlightSample at = samplers[k].at(t);
      const bool ended = t > r.time.back() + 1e-9;
      // An ended flight's camera stays on its last pose.
      const CameraPose pose = rigs[k].update(
          at.com, at.com_velocity, i == 0 || ended ? 0.0 : o.render.playback / o.render.fps);
      Scene s = build_scene(r, at, pose, so);
      char line[160];
      std::snprintf(line, sizeof line, "%s  t = %.2f s%s",
                    (labels.empty() ? r.name : labels[k]).c_str(), t, ended ? " (ended)" : "");
      s.texts.push_back({line, text * 0.5f, text * 0.4f, text, Rgba(1, 1, 1, 1)});
      renderer.render(s, tile);
      const int x0 = (k % columns) * tile_w, y0 = (k / columns) * tile_h;
      for (int y = 0; y < tile_h; ++y) {
        std::memcpy(&frame->rgba[(static_cast<std::size_t>(y0 + y) * whole.width + x0) * 4],
                    &tile.rgba[static_cast<std::size_t>(y) * tile_w * 4],
                    static_cast<std::size_t>(tile_w) * 4);
      }
    }
    output.push(frame);
    result.frames = i + 1;
    if (progress) progress(i + 1, total);
  }
  output.finish(result);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace flyer
