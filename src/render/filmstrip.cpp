#include "render/filmstrip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.h"
#include "render/font.h"
#include "render/gl/gl_context.h"
#include "render/scene.h"

namespace flyer {
namespace {

void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    std::memcpy(&dst.rgba[(static_cast<std::size_t>(y0 + y) * dst.width + x0) * 4],
                &src.rgba[static_cast<std::size_t>(y) * src.width * 4],
                static_cast<std::size_t>(src.width) * 4);
  }
}

}  // namespace

double wingbeat_phase_spread(double cycle_period_s, double time_step_s, int every, int count) {
  if (!(cycle_period_s > 0) || !(time_step_s > 0) || count < 2) return 0.0;
  std::vector<double> phase;
  for (int j = 0; j < count; ++j) {
    const double beats = j * every * time_step_s / cycle_period_s;
    phase.push_back(beats - std::floor(beats));
  }
  std::sort(phase.begin(), phase.end());
  double gap = phase.front() + 1.0 - phase.back();  // around the cycle
  for (std::size_t k = 1; k < phase.size(); ++k) gap = std::min(gap, phase[k] - phase[k - 1]);
  return gap;
}

int wingbeat_every(double cycle_period_s, double time_step_s, double target_s, int count) {
  if (!(time_step_s > 0) || !(target_s > 0)) return 1;
  const double target = target_s / time_step_s;  // in steps
  const int plain = std::max(1, static_cast<int>(std::lround(target)));
  if (!(cycle_period_s > 0) || count < 2) return plain;
  const int lo = std::max(1, static_cast<int>(std::floor(0.5 * target)));
  const int hi = std::max(lo, static_cast<int>(std::ceil(1.5 * target)));
  double best = 0.0;
  for (int e = lo; e <= hi; ++e) {
    best = std::max(best, wingbeat_phase_spread(cycle_period_s, time_step_s, e, count));
  }
  // Nearest the target among those within 80% of the best spread.
  int pick = plain;
  double off = INFINITY;
  for (int e = lo; e <= hi; ++e) {
    if (wingbeat_phase_spread(cycle_period_s, time_step_s, e, count) < 0.8 * best) continue;
    if (std::abs(e - target) < off) {
      off = std::abs(e - target);
      pick = e;
    }
  }
  return pick;
}

Image render_filmstrip(const FlightRecording& r, const FilmstripOptions& o,
                       std::string* gl_renderer) {
  if (o.every < 1 || o.count < 1 || o.start < 0) {
    throw InputError("--every, --count must be at least 1 and --start at least 0");
  }
  if (r.frame_count() == 0) throw InputError("the recording has no frames");
  // The time of panel i: every `every` steps, or every interval_s seconds.
  auto panel_time = [&](int i) {
    return o.interval_s > 0.0 ? r.time.at(std::min(o.start, r.frame_count() - 1)) + i * o.interval_s
                              : (o.start + i * o.every) * r.time_step_s;
  };
  const double end = panel_time(o.count - 1);
  if (o.start >= r.frame_count() || end > r.time.back() + 1e-9) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the strip needs the flight up to %.3f s but the recording ends at %.3f s "
                  "(lower --every, --playback, --count or --start)",
                  end, r.time.back());
    throw InputError(buf);
  }
  const int last =
      std::min(r.frame_count() - 1, static_cast<int>(std::ceil(end / r.time_step_s - 1e-9)));
  const int columns = o.columns > 0 ? std::min(o.columns, o.count) : o.count;
  const int rows = (o.count + columns - 1) / columns;
  const int gap = 4;
  GlContext context(o.panel_width, o.panel_height, o.threads);
  if (gl_renderer != nullptr) *gl_renderer = context.renderer();
  Renderer renderer(o.panel_width, o.panel_height, o.aa, default_font_path());

  Image strip;
  strip.width = columns * o.panel_width + (columns - 1) * gap;
  strip.height = rows * o.panel_height + (rows - 1) * gap;
  strip.rgba.assign(static_cast<std::size_t>(strip.width) * strip.height * 4, 255);

  // The wingtip's path over the whole strip, drawn in every panel.
  ScenePolyline path{{}, Rgba(0.84f, 0.15f, 0.12f, 0.95f), 2.0f};
  ScenePolyline com_path{{}, Rgba(0.1f, 0.1f, 0.1f, 0.7f), 1.5f};
  for (int k = o.start; k <= last; ++k) {
    path.points.push_back(r.point(k, r.right_tip).cast<float>());
    com_path.points.push_back(r.com_at(k).cast<float>());
  }
  SceneOptions so;
  so.trail_seconds = 0.0;
  so.hud = false;
  so.width = o.panel_width;
  so.height = o.panel_height;
  Image panel;
  const FlightSampler flight(r);
  std::unique_ptr<FlightSampler> ghost;
  if (o.ghost != nullptr && o.ghost->frame_count() > 0)
    ghost = std::make_unique<FlightSampler>(*o.ghost);
  for (int i = 0; i < o.count; ++i) {
    const double t = panel_time(i);
    const FlightSample at = flight.at(t);
    CameraRig rig(o.camera, r.morphometrics.half_span_m, r.com_at(0));
    const CameraPose pose = rig.update(at.com, at.com_velocity, 0.0);
    Scene s = build_scene(r, at, pose, so);
    if (ghost) add_ghost(s, *o.ghost, ghost->at(t));
    s.lines.push_back(path);
    s.lines.push_back(com_path);
    if (o.labels) {
      char label[64];
      std::snprintf(label, sizeof label,
                    o.interval_s > 0.0 && o.interval_s < 0.01 ? "t = %.4f s" : "t = %.2f s", t);
      const float size = std::max(11.0f, o.panel_height * 0.055f);
      s.texts.push_back({label, size * 0.5f, size * 0.4f, size, Rgba(1, 1, 1, 1)});
    }
    renderer.render(s, panel);
    blit(strip, panel, (i % columns) * (o.panel_width + gap),
         (i / columns) * (o.panel_height + gap));
  }
  return strip;
}

Image render_lineup(const std::vector<FlightRecording>& creatures, const LineupOptions& o,
                    std::string* gl_renderer) {
  if (creatures.empty()) throw InputError("no creatures to line up");
  GlContext context(o.width, o.height, o.threads);
  if (gl_renderer != nullptr) *gl_renderer = context.renderer();
  Renderer renderer(o.width, o.height, o.aa, default_font_path());
  // Spaced by the widest span, all at the same height, seen from ahead and above; the camera
  // backs off until the whole row fills nine tenths of the width.
  double span = 0.0;
  for (const auto& c : creatures) span = std::max(span, c.morphometrics.half_span_m);
  const double spacing = 2.5 * span;
  const int n = static_cast<int>(creatures.size());
  const double row = (n - 1) * spacing;
  Scene s;
  s.camera.fov_deg = 30.0;
  const double aspect = double(o.width) / o.height;
  const double half_view = std::tan(deg_to_rad(s.camera.fov_deg) / 2.0) * aspect;
  const double d = (row + 2.4 * span) / (2.0 * half_view * 0.9);
  const Vec3 view_dir = Vec3(0.82, 0.0, 0.57).normalized();
  s.camera.target = Vec3(0.0, 0.0, 0.6 * span);
  s.camera.eye = s.camera.target + d * view_dir;
  s.near = 0.01 * d;
  s.far = 100.0 * d;
  s.grid_spacing = grid_spacing_for(span);
  SceneOptions so;
  so.trail_seconds = 0.0;
  so.hud = false;
  so.shadow = true;
  const float size =
      std::max(11.0f, std::min(o.height * 0.032f, float(o.width) / (9.0f * n + 6.0f) / 2.2f));
  const Eigen::Matrix4f vp =
      projection_matrix(s.camera.fov_deg, double(o.width) / o.height, s.near, s.far) *
      view_matrix(s.camera);
  FontAtlas font(default_font_path(), size);
  for (int i = 0; i < n; ++i) {
    // Creatures were recorded at the origin: shift each into its place along the row (y).
    FlightRecording c = creatures[i];
    const double y = -0.5 * row + i * spacing;
    const float lift = static_cast<float>(1.0 * span);
    for (std::size_t k = 0; k < c.poses.size(); k += 7) {
      c.poses[k + 1] += static_cast<float>(y);
      c.poses[k + 2] += lift;
    }
    for (std::size_t k = 0; k < c.membranes.size(); k += 3) {
      c.membranes[k + 1] += static_cast<float>(y);
      c.membranes[k + 2] += lift;
    }
    for (std::size_t k = 0; k < c.tail.size(); k += 3) {
      c.tail[k + 1] += static_cast<float>(y);
      c.tail[k + 2] += lift;
    }
    c.com[1] += y;
    c.com[2] += lift;
    add_creature(s, c, FlightSampler(c).frame(0), so);
    // Two label lines under the creature, centred on its projected position.
    const Eigen::Vector4f p =
        vp * Eigen::Vector4f(float(c.com[0]), float(c.com[1]), float(c.com[2] - 0.8 * span), 1.0f);
    const float px = (p.x() / p.w() * 0.5f + 0.5f) * o.width;
    const float py = (0.5f - p.y() / p.w() * 0.5f) * o.height;
    char line1[96], line2[96];
    std::snprintf(line1, sizeof line1, "%s (%s)", c.name.empty() ? "creature" : c.name.c_str(),
                  c.species.c_str());
    std::snprintf(line2, sizeof line2, "span %.2f m, %.3g kg", 2.0 * c.morphometrics.half_span_m,
                  c.morphometrics.mass_kg);
    s.texts.push_back({line1, px - 0.5f * font.width(line1), py, size, Rgba(1, 1, 1, 1)});
    s.texts.push_back(
        {line2, px - 0.5f * font.width(line2), py + 1.6f * size, size, Rgba(1, 1, 1, 1)});
  }
  // A scale bar: one grid spacing in metres.
  char scale[64];
  std::snprintf(scale, sizeof scale, "grid %g m", s.grid_spacing);
  s.texts.push_back({scale, size * 0.6f, size * 0.5f, size, Rgba(1, 1, 1, 1)});
  Image img;
  renderer.render(s, img);
  return img;
}

Image stack_vertically(const std::vector<Image>& images, int gap) {
  Image out;
  for (const Image& i : images) {
    out.width = std::max(out.width, i.width);
    out.height += i.height;
  }
  if (images.empty()) return out;
  out.height += gap * (static_cast<int>(images.size()) - 1);
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 255);
  int y = 0;
  for (const Image& i : images) {
    blit(out, i, (out.width - i.width) / 2, y);
    y += i.height + gap;
  }
  return out;
}

}  // namespace flyer
