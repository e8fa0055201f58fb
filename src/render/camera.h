// Cameras that follow a recorded flight: chase, side, top, front and fixed (SPEC section 12).
#pragma once

#include <string>

#include "core/enum_names.h"
#include "core/math.h"

namespace flyer {

enum class CameraMode { kChase, kSide, kTop, kFront, kFixed };
inline constexpr EnumName<CameraMode> kCameraModeNames[] = {{CameraMode::kChase, "chase"},
                                                            {CameraMode::kSide, "side"},
                                                            {CameraMode::kTop, "top"},
                                                            {CameraMode::kFront, "front"},
                                                            {CameraMode::kFixed, "fixed"}};

/// "chase", "side", "top", "front", "fixed".
const char* camera_mode_name(CameraMode mode);
/// The mode named `name`; throws InputError otherwise.
CameraMode camera_mode_from_name(const std::string& name);

/// Where the camera is and what it looks at (world frame, metres).
struct CameraPose {
  Vec3 eye = Vec3(-5, 0, 2);
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
  double fov_deg = 40.0;  ///< Vertical field of view.
};

/// A camera that follows the centre of mass smoothly. Its distance comes from the creature's
/// half span, so a 0.3 m bird and a 3 m one fill the frame alike.
class CameraRig {
 public:
  /// `half_span` (m) sets the distance; `start` is the launch position of the centre of mass.
  CameraRig(CameraMode mode, double half_span, const Vec3& start);

  /// Advances the rig by `dt` seconds towards the creature at `com` moving with `velocity`
  /// and returns the pose. dt = 0 jumps straight to the target (the first frame).
  CameraPose update(const Vec3& com, const Vec3& velocity, double dt);

  double distance() const { return distance_; }

 private:
  CameraMode mode_;
  double distance_;
  Vec3 start_;
  Vec3 focus_ = Vec3::Zero();
  Vec3 heading_ = Vec3::UnitX();
  bool initialised_ = false;
};

/// Column-major 4x4 view and projection matrices (OpenGL conventions).
Eigen::Matrix4f view_matrix(const CameraPose& pose);
Eigen::Matrix4f projection_matrix(double fov_deg, double aspect, double near, double far);

}  // namespace flyer
