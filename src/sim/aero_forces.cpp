#include "sim/aero_forces.h"

#include <cmath>

namespace flyer {

PatchAero patch_force(const Vec3& air_velocity, const Vec3& normal, const Vec3& chord, double area,
                      const LiftDragCurves& curves) {
  return patch_force(air_velocity, normal, chord, normal.cross(chord), area, curves);
}

PatchAero patch_force(const Vec3& air_velocity, const Vec3& normal, const Vec3& chord,
                      const Vec3& span, double area, const LiftDragCurves& curves) {
  PatchAero out;
  const Vec3 vp = air_velocity - air_velocity.dot(span) * span;
  const double speed2 = vp.squaredNorm();
  if (speed2 == 0.0) return out;  // NaN passes on: a broken state must not look calm.
  const double vn = vp.dot(normal);
  out.alpha = std::atan2(vn, -vp.dot(chord));
  const LiftDrag c = curves.at(out.alpha);
  out.cl = c.cl;
  out.cd = c.cd;
  const double q = 0.5 * kAirDensity * area * speed2;
  const double speed = std::sqrt(speed2);
  // Drag along the stream d = vp / |vp|; lift along n - (n . d) d, whose length is
  // sqrt(1 - (n . d)^2) since n is a unit vector.
  out.force = (q * c.cd / speed) * vp;
  const double nd = vn / speed;
  const double ln2 = 1.0 - nd * nd;
  if (ln2 > 1e-24) {
    out.force += (q * c.cl / std::sqrt(ln2)) * (normal - (nd / speed) * vp);
  }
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
