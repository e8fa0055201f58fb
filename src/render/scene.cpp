#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flyer {
namespace {

const Rgba kBody(0.20f, 0.24f, 0.30f, 1.0f);
const Rgba kBone(0.55f, 0.30f, 0.16f, 1.0f);
const Rgba kMembrane(0.95f, 0.62f, 0.22f, 0.62f);
const Rgba kTail(0.80f, 0.50f, 0.20f, 0.70f);
const Rgba kRightTrail(0.84f, 0.15f, 0.12f, 0.9f);
const Rgba kLeftTrail(0.12f, 0.35f, 0.85f, 0.9f);
const Rgba kComTrail(0.10f, 0.10f, 0.10f, 0.8f);
const Rgba kDrop(0.2f, 0.2f, 0.2f, 0.35f);
const Rgba kMarker(0.85f, 0.0f, 0.75f, 1.0f);
const Rgba kGhost(0.60f, 0.66f, 0.74f, 0.35f);
const Rgba kGhostMembrane(0.70f, 0.76f, 0.84f, 0.25f);

Vec3f f(const Vec3& v) {
  return v.cast<float>();
}

}  // namespace

double grid_spacing_for(double half_span) {
  return std::pow(10.0, std::round(std::log10(std::max(1e-3, 2.0 * half_span))));
}

bool disturbance_active(const FlightRecording& r, int frame) {
  int depth = 0;
  for (const RecordedEvent& e : r.events) {
    if (e.step > frame) break;
    if (e.kind == "impulse_start") ++depth;
    if (e.kind == "impulse_end") --depth;
  }
  return depth > 0;
}

void add_creature(Scene& s, const FlightRecording& r, const FlightSample& at,
                  const SceneOptions& o) {
  for (int b = 0; b < r.body_count(); ++b) {
    const Vec3& p = at.positions[b];
    const Quat& q = at.orientations[b];
    for (const Capsule& c : r.bodies[b].capsules) {
      s.capsules.push_back({f(p + q * c.start), f(p + q * c.end), static_cast<float>(c.radius),
                            b == 0 ? kBody : kBone});
    }
  }
  for (const auto& m : at.membranes)
    s.triangles.push_back({{f(m[0]), f(m[1]), f(m[2])}, kMembrane});
  if (r.has_tail) s.triangles.push_back({{f(at.tail[0]), f(at.tail[1]), f(at.tail[2])}, kTail});
  const double b = r.morphometrics.half_span_m;
  if (o.trail_seconds > 0.0) {
    // The recorded steps of the last trail_seconds, then the sample's own point.
    const int n = static_cast<int>(std::lround(o.trail_seconds / r.time_step_s));
    ScenePolyline right{{}, kRightTrail, 2.5f}, left{{}, kLeftTrail, 2.5f},
        com{{}, kComTrail, 2.0f};
    for (int k = std::max(0, at.frame - n); k <= at.frame; ++k) {
      right.points.push_back(f(r.point(k, r.right_tip)));
      left.points.push_back(f(r.point(k, r.left_tip)));
      com.points.push_back(f(r.com_at(k)));
    }
    if (at.fraction > 0.0) {
      right.points.push_back(f(at.point(r.right_tip)));
      left.points.push_back(f(at.point(r.left_tip)));
      com.points.push_back(f(at.com));
    }
    s.lines.push_back(right);
    s.lines.push_back(left);
    s.lines.push_back(com);
  }
  const Vec3 c = at.com;
  if (o.shadow && c.z() > 0.0) {
    // Fainter the higher the creature flies.
    const double fade = std::exp(-c.z() / (20.0 * b));
    s.shadow_alpha = static_cast<float>(0.25 + 0.35 * fade);
    s.lines.push_back({{f(c), Vec3f(float(c.x()), float(c.y()), 0.0f)}, kDrop, 1.5f});
  }
  const bool disturbed = disturbance_active(r, at.frame);
  if (disturbed) {
    // A ring around the body in the camera's view plane.
    const Vec3 view = (s.camera.eye - c).normalized();
    Vec3 u = view.cross(Vec3::UnitZ());
    if (u.norm() < 1e-6) u = Vec3::UnitX();
    u.normalize();
    const Vec3 v = view.cross(u).normalized();
    ScenePolyline ring{{}, kMarker, 3.0f};
    for (int i = 0; i <= 48; ++i) {
      const double a = 2.0 * kPi * i / 48.0;
      ring.points.push_back(f(c + 1.3 * b * (std::cos(a) * u + std::sin(a) * v)));
    }
    s.lines.push_back(ring);
  }
  if (o.hud) {
    const Vec3 v = at.com_velocity;
    const double vmp = r.morphometrics.v_mp_m_s;
    char speed[32] = "";
    if (o.playback != 1.0) std::snprintf(speed, sizeof speed, "  playback %gx", o.playback);
    char text[320];
    std::snprintf(text, sizeof text,
                  "%s  %s  t = %.*f s  V = %.2f m/s  V/Vmp = %.2f  h = %.2f m%s%s",
                  r.name.empty() ? "creature" : r.name.c_str(), r.species.c_str(),
                  o.playback < 1.0 ? 3 : 2, at.time, v.norm(), vmp > 0 ? v.x() / vmp : 0.0, c.z(),
                  speed, disturbed ? "  DISTURBANCE" : "");
    // Small enough for the whole line to fit the width.
    const float size = std::max(9.0f, std::min(o.height * 0.032f, o.width / 52.0f));
    s.texts.push_back({text, size * 0.6f, size * 0.5f, size, Rgba(1, 1, 1, 1)});
  }
}

void add_ghost(Scene& s, const FlightRecording& r, const FlightSample& at) {
  for (int b = 0; b < r.body_count(); ++b) {
    for (const Capsule& c : r.bodies[b].capsules) {
      s.capsules.push_back({f(at.positions[b] + at.orientations[b] * c.start),
                            f(at.positions[b] + at.orientations[b] * c.end),
                            static_cast<float>(c.radius), kGhost, true});
    }
  }
  for (const auto& m : at.membranes)
    s.triangles.push_back({{f(m[0]), f(m[1]), f(m[2])}, kGhostMembrane, true});
  if (r.has_tail) {
    s.triangles.push_back({{f(at.tail[0]), f(at.tail[1]), f(at.tail[2])}, kGhostMembrane, true});
  }
}

Scene build_scene(const FlightRecording& r, const FlightSample& sample, const CameraPose& camera,
                  const SceneOptions& o) {
  Scene s;
  s.camera = camera;
  const double b = r.morphometrics.half_span_m;
  s.grid_spacing = grid_spacing_for(b);
  const double d = (camera.eye - camera.target).norm();
  s.near = std::max(1e-3, 0.02 * d);
  // Far enough for the ground under a high flight, and for the horizon.
  s.far = std::max({1000.0, 2000.0 * b, 4.0 * std::abs(camera.eye.z())});
  add_creature(s, r, sample, o);
  return s;
}

}  // namespace flyer
