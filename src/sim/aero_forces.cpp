#include "aero_forces.h"

#include <cmath>

namespace flyer {

PatchAero patch_force(const Vec3& air_velocity, const Vec3& normal, const Vec3& chord,
                      double area, const LiftDragCurves& curves) {
  PatchAero out;
  const Vec3 span = normal.cross(chord);
  const Vec3 vp = air_velocity - air_velocity.dot(span) * span;
  const double speed2 = vp.squaredNorm();
  if (speed2 == 0.0) return out;  // NaN passes on: a broken state must not look calm.
  out.alpha = std::atan2(vp.dot(normal), -vp.dot(chord));
  const LiftDrag c = curves.at(out.alpha);
  out.cl = c.cl;
  out.cd = c.cd;
  const double q = 0.5 * kAirDensity * area * speed2;
  const Vec3 d = vp / std::sqrt(speed2);
  out.force = q * c.cd * d;
  const Vec3 l = normal - normal.dot(d) * d;
  const double ln = l.norm();
  if (ln > 1e-12) out.force += q * c.cl * (l / ln);
  return out;
}

Vec3 body_drag(const Vec3& velocity, const Vec3& axis, double radius, double length) {
  const double speed = velocity.norm();
  if (speed == 0.0) return Vec3::Zero();
  const double sin_theta = axis.cross(velocity / speed).norm();
  const double area = 2.0 * radius * length * sin_theta + kPi * radius * radius;
  return -0.5 * kAirDensity * kBodyDragCoefficient * area * speed * velocity;
}

}  // namespace flyer
