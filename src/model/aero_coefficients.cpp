#include "model/aero_coefficients.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/math.h"

namespace flyer {

LiftDragCurves::LiftDragCurves(double aspect_ratio)
    : aspect_ratio_(aspect_ratio),
      slope_(2.0 * kPi * aspect_ratio / (aspect_ratio + 2.0)),
      cl_max_(std::clamp(1.6 * aspect_ratio / 7.25, 0.6, 2.0)),
      stall_pos_(kZeroLiftAngle + cl_max_ / slope_),
      stall_neg_(kZeroLiftAngle - cl_max_ / slope_),
      induced_factor_(1.0 / (kPi * kOswaldEfficiency * aspect_ratio)) {
  cd_stall_ = kProfileDrag + cl_max_ * cl_max_ * induced_factor_;
}

LiftDrag LiftDragCurves::at(double alpha) const {
  const double half_pi = 0.5 * kPi;
  if (alpha > half_pi) alpha = kPi - alpha;
  if (alpha < -half_pi) alpha = -kPi - alpha;
  if (alpha >= stall_neg_ && alpha <= stall_pos_) {
    const double cl = slope_ * (alpha - kZeroLiftAngle);
    return {cl, kProfileDrag + cl * cl * induced_factor_};
  }
  // x runs from 0 at the stall angle to 1 at +-90 degrees.
  const bool positive = alpha > stall_pos_;
  const double x = positive ? (alpha - stall_pos_) / (half_pi - stall_pos_)
                            : (stall_neg_ - alpha) / (stall_neg_ + half_pi);
  const double c = std::cos(half_pi * x);
  const double s = std::sin(half_pi * x);
  const double cl = cl_max_ * c * c;
  return {positive ? cl : -cl, cd_stall_ + (kBroadsideDrag - cd_stall_) * s * s};
}

std::string lift_drag_csv(double ar) {
  const LiftDragCurves curves(ar);
  std::string out = "alpha_deg,cl,cd\n";
  char line[96];
  for (int i = -360; i <= 360; ++i) {
    const double deg = 0.5 * i;
    const LiftDrag c = curves.at(deg_to_rad(deg));
    std::snprintf(line, sizeof line, "%.1f,%.9g,%.9g\n", deg, c.cl, c.cd);
    out += line;
  }
  return out;
}

}  // namespace flyer
