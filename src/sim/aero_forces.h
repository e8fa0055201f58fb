// Quasi-steady aerodynamic forces on one membrane patch and on the central body (SPEC section 6).
#pragma once

#include "core/math.h"
#include "model/aero_coefficients.h"

namespace flyer {

/// The aerodynamic result for one patch.
struct PatchAero {
  Vec3 force = Vec3::Zero();  ///< Lift plus drag (N), world frame.
  double alpha = 0.0;         ///< Angle of attack (rad).
  double cl = 0.0;            ///< Lift coefficient used.
  double cd = 0.0;            ///< Drag coefficient used.
};

/// The force of SPEC section 6, steps 2-6, on a flat patch of area `area` (m^2) whose upper
/// normal is `normal` and chord axis `chord` (unit, perpendicular), in an air stream
/// `air_velocity` (m/s: wind minus the patch's velocity). The spanwise component of the stream
/// is removed; drag acts along the projected stream, lift perpendicular to it, on the side of
/// `normal` when C_L > 0.
PatchAero patch_force(const Vec3& air_velocity, const Vec3& normal, const Vec3& chord, double area,
                      const LiftDragCurves& curves);

/// patch_force with the span axis normal x chord supplied (the same for every patch of a
/// triangle, so the caller computes it once).
PatchAero patch_force(const Vec3& air_velocity, const Vec3& normal, const Vec3& chord,
                      const Vec3& span, double area, const LiftDragCurves& curves);

/// Parasite drag of the central body, eq. (8): F = -1/2 rho C_db (2RL sin(theta) + pi R^2) |v| v,
/// with theta the angle between the body axis `axis` (unit) and `velocity` (m/s, relative to the
/// air). `radius` R and `length` L in metres; returns newtons.
Vec3 body_drag(const Vec3& velocity, const Vec3& axis, double radius, double length);

}  // namespace flyer
