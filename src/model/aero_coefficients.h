// Lift and drag coefficient curves of a membrane patch (SPEC section 6, items 4 and 5; the
// article's Figure 8).
#pragma once

#include <string>

#include "core/math.h"

namespace flyer {

/// Zero-lift angle of attack (rad): -4 degrees.
inline constexpr double kZeroLiftAngle = -4.0 * kPi / 180.0;
/// Profile drag coefficient C_D0.
inline constexpr double kProfileDrag = 0.1;
/// Oswald efficiency factor epsilon.
inline constexpr double kOswaldEfficiency = 1.0;
/// Drag coefficient of a plate broadside to the stream (alpha = +-90 degrees).
inline constexpr double kBroadsideDrag = 2.0;

/// A lift and a drag coefficient (dimensionless).
struct LiftDrag {
  double cl = 0.0;
  double cd = 0.0;
};

/// C_L(alpha) and C_D(alpha) for one aspect ratio.
/// - Attached flow: C_L = a (alpha - alpha0) with a = 2 pi AR / (AR + 2) per radian,
///   C_D = C_D0 + C_L^2 / (pi eps AR), between the negative and positive stall angles where
///   |C_L| reaches C_L,max = 1.6 AR / 7.25 (ours: clamped to [0.6, 2.0]).
/// - Past stall (ours: the shape): C_L falls as C_L,max cos^2 to zero at +-90 degrees and C_D
///   rises as sin^2 to 2.0 there, both with zero slope at +-90 degrees.
/// - Beyond +-90 degrees (air arriving from behind; ours): mirrored about +-90 degrees, so
///   C(alpha) = C(+-180 deg - alpha); lift stays on the side of the patch the air arrives from.
/// Both curves are continuous over the whole circle and C_D >= C_D0 everywhere.
class LiftDragCurves {
 public:
  explicit LiftDragCurves(double aspect_ratio);

  /// The coefficients at angle of attack `alpha` (rad, any value in [-pi, pi]).
  LiftDrag at(double alpha) const;

  double aspect_ratio() const { return aspect_ratio_; }
  /// Lift slope of the attached range (per radian).
  double lift_slope() const { return slope_; }
  /// Largest lift coefficient, reached at the stall angles.
  double cl_max() const { return cl_max_; }
  /// Positive stall angle (rad).
  double stall_angle_positive() const { return stall_pos_; }
  /// Negative stall angle (rad).
  double stall_angle_negative() const { return stall_neg_; }

 private:
  double aspect_ratio_;
  double slope_;
  double cl_max_;
  double stall_pos_;
  double stall_neg_;
  double cd_stall_;
  double induced_factor_;  // 1 / (pi eps AR)
};

/// The curves of aspect ratio `ar` as CSV: alpha_deg,cl,cd from -180 to 180 degrees in 0.5
/// degree steps.
std::string lift_drag_csv(double ar);

}  // namespace flyer
