// A scene description: what to draw for one frame, filled from a recorded step and drawn by
// the Renderer (MuJoCo's mjvScene, in miniature). No GL here.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "recording/recording.h"
#include "render/camera.h"

namespace flyer {

using Vec3f = Eigen::Vector3f;
using Rgba = Eigen::Vector4f;

struct SceneCapsule {
  Vec3f a, b;
  float radius;
  Rgba color;
};

struct SceneTriangle {
  Vec3f v[3];
  Rgba color;
};

/// A line through points, drawn `width_px` pixels wide whatever its distance.
struct ScenePolyline {
  std::vector<Vec3f> points;
  Rgba color;
  float width_px = 2.0f;
};

/// A line of text; (x, y) is its top-left corner in pixels from the image's top-left.
struct SceneText {
  std::string text;
  float x = 0, y = 0;
  float size_px = 18;
  Rgba color{1, 1, 1, 1};
};

/// A soft dark disc on the ground.
struct SceneShadow {
  Vec3f centre = Vec3f::Zero();
  float radius = 0.0f;
  float alpha = 0.0f;
};

struct Scene {
  CameraPose camera;
  double near = 0.05, far = 5000.0;
  double grid_spacing = 1.0;  ///< Minor ground-grid spacing (m); major lines every 10.
  std::vector<SceneCapsule> capsules;
  std::vector<SceneTriangle> triangles;  ///< Translucent, two-sided, lit.
  std::vector<ScenePolyline> lines;
  std::vector<SceneShadow> shadows;
  std::vector<SceneText> texts;
};

/// What build_scene adds.
struct SceneOptions {
  double trail_seconds = 1.5;  ///< Wingtip and centre-of-mass trails (0: none).
  bool hud = true;             ///< The text line.
  bool shadow = true;
  int width = 1280, height = 720;
};

/// A point of a recording to draw: frame index `frame` (nearest to the time asked).
/// Adds the creature (capsules, membranes, tail), its trails over the last trail_seconds, the
/// ground shadow and drop line, a marker while a disturbance acts, and the text line.
void add_creature(Scene& scene, const FlightRecording& r, int frame, const SceneOptions& options);

/// A scene of `r` at `frame` seen from `camera`.
Scene build_scene(const FlightRecording& r, int frame, const CameraPose& camera,
                  const SceneOptions& options);

/// Grid spacing suited to a creature of half span `b` (a power of ten near 2 b).
double grid_spacing_for(double half_span);

/// The frame of `r` nearest to time `t` (s), clamped to the recording.
int frame_at(const FlightRecording& r, double t);

/// True while an impulse acts at `frame`.
bool disturbance_active(const FlightRecording& r, int frame);

}  // namespace flyer
