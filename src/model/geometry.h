// Small geometric helpers for development and viability checks.
#pragma once

#include <cmath>

#include "core/math.h"

namespace flyer {

/// Shortest distance (m) between the segments [p0, p1] and [q0, q1].
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// Area (m^2) of the triangle (a, b, c).
inline double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

/// Mass (kg) of a capsule of radius r and cylinder length len at kBodyDensity:
/// (pi r^2 len + 4/3 pi r^3) * 300 kg/m^3.
inline double capsule_mass(double radius, double length) {
  return kBodyDensity * kPi * radius * radius * (length + 4.0 / 3.0 * radius);
}

/// Rotation about +z (the creature's up axis) by `angle` (rad) applied to v.
inline Vec3 rotate_about_up(const Vec3& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

}  // namespace flyer
