// Vector types and physical constants shared by the whole simulation layer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>

namespace flyer {

/// A 3-vector in metres, metres per second or newtons, depending on use.
using Vec3 = Eigen::Vector3d;
/// A unit quaternion describing an orientation (w, x, y, z).
using Quat = Eigen::Quaterniond;
/// A 3x3 rotation or inertia matrix.
using Mat3 = Eigen::Matrix3d;

inline constexpr double kPi = std::numbers::pi;
/// Gravitational acceleration (m/s^2), SPEC section 1.
inline constexpr double kGravity = 9.81;
/// Air density (kg/m^3), SPEC section 1.
inline constexpr double kAirDensity = 1.21;
/// Density of every body cylinder (kg/m^3); membranes are weightless.
inline constexpr double kBodyDensity = 300.0;
/// Parasite drag coefficient of the central body, eq. (8).
inline constexpr double kBodyDragCoefficient = 0.1;
/// Induced-power factor kappa of Pennycuick's power curve, eq. (10).
inline constexpr double kInducedPowerFactor = 1.2;

inline double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
inline double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace flyer
