#include "render/camera.h"

#include <cmath>

#include "core/error.h"

namespace flyer {

const char* camera_mode_name(CameraMode m) {
  return enum_name(kCameraModeNames, m);
}

CameraMode camera_mode_from_name(const std::string& name) {
  return enum_from_name(kCameraModeNames, "--camera", name);
}

CameraRig::CameraRig(CameraMode mode, double half_span, const Vec3& start)
    : mode_(mode), distance_(std::max(0.5, 4.5 * half_span)), start_(start) {}

CameraPose CameraRig::update(const Vec3& com, const Vec3& velocity, double dt) {
  // Exponential smoothing with a 0.4 s time constant: the creature's wingbeat bobbing stays
  // visible while the camera glides.
  const double k = !initialised_ || dt <= 0.0 ? 1.0 : 1.0 - std::exp(-dt / 0.4);
  // Carried along at the creature's velocity, then eased onto it: no lag in steady flight.
  if (initialised_ && dt > 0.0) focus_ += dt * velocity;
  focus_ += k * (com - focus_);
  Vec3 h(velocity.x(), velocity.y(), 0.0);
  if (h.norm() > 1e-6) {
    h.normalize();
    const double kh = !initialised_ || dt <= 0.0 ? 1.0 : 1.0 - std::exp(-dt / 1.0);
    heading_ = (heading_ + kh * (h - heading_)).normalized();
  }
  initialised_ = true;
  const Vec3 up = Vec3::UnitZ();
  const Vec3 side = up.cross(heading_);  // to the creature's left
  const double d = distance_;
  CameraPose p;
  p.target = focus_;
  switch (mode_) {
    case CameraMode::kChase:
      p.eye = focus_ - d * heading_ + 0.35 * d * up + 0.15 * d * side;
      break;
    case CameraMode::kSide:
      p.eye = focus_ - 1.3 * d * side + 0.08 * d * up;
      break;
    case CameraMode::kTop:
      p.eye = focus_ + 1.5 * d * up;
      p.up = heading_;
      break;
    case CameraMode::kFront:
      p.eye = focus_ + 1.2 * d * heading_ + 0.15 * d * up;
      break;
    case CameraMode::kFixed:
      // Beside the launch point, a little ahead, turning to watch the creature fly past.
      p.eye = start_ + Vec3(3.0 * d, -3.0 * d, 0.3 * d);
      p.target = com;
      p.fov_deg = 30.0;
      break;
  }
  return p;
}

Eigen::Matrix4f view_matrix(const CameraPose& p) {
  const Eigen::Vector3f eye = p.eye.cast<float>(), target = p.target.cast<float>();
  const Eigen::Vector3f f = (target - eye).normalized();
  Eigen::Vector3f up = p.up.cast<float>();
  if (std::abs(f.dot(up.normalized())) > 0.999f) up = Eigen::Vector3f::UnitX();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f projection_matrix(double fov_deg, double aspect, double near, double far) {
  const float t = static_cast<float>(1.0 / std::tan(deg_to_rad(fov_deg) / 2.0));
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / static_cast<float>(aspect);
  m(1, 1) = t;
  m(2, 2) = static_cast<float>((far + near) / (near - far));
  m(2, 3) = static_cast<float>(2.0 * far * near / (near - far));
  m(3, 2) = -1.0f;
  return m;
}

}  // namespace flyer
