// A scene description: what to draw for one frame, filled from a recorded step and drawn by
// the Renderer (MuJoCo's mjvScene, in miniature). No GL here.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "recording/flight_sample.h"
#include "recording/recording.h"
#include "render/camera.h"

namespace flyer {

using Vec3f = Eigen::Vector3f;
using Rgba = Eigen::Vector4f;

struct SceneCapsule {
  Vec3f a, b;
  float radius;
  Rgba color;
  bool ghost = false;  ///< Part of a translucent ghost: no shadow, no depth written.
};

struct SceneTriangle {
  Vec3f v[3];
  Rgba color;
  bool ghost = false;  ///< Part of a ghost; ghosts' triangles come after the creature's.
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

struct Scene {
  CameraPose camera;
  double near = 0.05, far = 5000.0;
  double grid_spacing = 1.0;  ///< Minor ground-grid spacing (m); major lines every 10.
  /// Unit vector towards the sun: it lights capsules and both faces of the membranes, and
  /// casts the shadows.
  Vec3f sun = Vec3f(0.2f, -0.25f, 0.95f).normalized();  // high: the shadow stays in view
  /// Opacity of the creature's shadow on the ground (the capsules and membranes projected
  /// along `sun` onto z = 0); 0: no shadow.
  float shadow_alpha = 0.0f;
  std::vector<SceneCapsule> capsules;
  std::vector<SceneTriangle> triangles;  ///< Translucent, two-sided, lit.
  std::vector<ScenePolyline> lines;
  std::vector<SceneText> texts;
};

/// What build_scene adds.
struct SceneOptions {
  double trail_seconds = 1.5;  ///< Wingtip and centre-of-mass trails (0: none).
  bool hud = true;             ///< The text line.
  bool shadow = true;          ///< The creature's shadow on the ground and its drop line.
  double playback = 1.0;       ///< Playback speed, shown in the text line when not 1.
  int width = 1280, height = 720;
};

/// A recorded flight at the time of `sample` (FlightSampler::at). Adds the creature (capsules,
/// membranes, tail), its trails over the last trail_seconds, its shadow and drop line, a
/// marker while a disturbance acts, and the text line.
void add_creature(Scene& scene, const FlightRecording& r, const FlightSample& sample,
                  const SceneOptions& options);

/// The creature of `sample` again as a translucent grey ghost (no trails, text or shadow):
/// the undisturbed twin beside a disturbed flight.
void add_ghost(Scene& scene, const FlightRecording& r, const FlightSample& sample);

/// A scene of `r` at the time of `sample` seen from `camera`.
Scene build_scene(const FlightRecording& r, const FlightSample& sample, const CameraPose& camera,
                  const SceneOptions& options);

/// Grid spacing suited to a creature of half span `b` (a power of ten near 2 b).
double grid_spacing_for(double half_span);

/// True while an impulse acts at `frame`.
bool disturbance_active(const FlightRecording& r, int frame);

}  // namespace flyer
