// Pennycuick's mechanical power curve and its two characteristic speeds (SPEC section 8).
#pragma once

#include <string>
#include <vector>

namespace flyer {

/// K of eq. (10): (kappa g^2 / (3 pi rho^2 C_db))^(1/4) = 3.0246.
double power_curve_constant();

/// Minimum-power speed V_mp = K (m^2 / (b^2 S_b))^(1/4) (m/s), eq. (10), for mass `mass` (kg),
/// half span `half_span` b (m) and body frontal area `frontal_area` S_b (m^2).
double minimum_power_speed(double mass, double half_span, double frontal_area);

/// Maximum-range speed V_mc (m/s): where a tangent from the origin touches the curve. For
/// P = A/V + C V^3 it is 3^(1/4) V_mp.
double maximum_range_speed(double mass, double half_span, double frontal_area);

/// Observed cruising speed over V_mp from the bird regression, eq. (11): 0.9868 - 0.2706 log10 m.
double observed_speed_ratio(double mass);

/// The power components at one speed (W).
struct PowerPoint {
  double speed = 0.0;     ///< Airspeed V (m/s).
  double induced = 0.0;   ///< kappa (m g)^2 / (2 pi rho b^2 V).
  double parasite = 0.0;  ///< 1/2 rho C_db S_b V^3.
  double total = 0.0;     ///< induced + parasite (profile power omitted, as in the article's
                          ///< nondimensional P = 1/(2V) + V^3/2).
};

/// Power at airspeed `speed` (m/s).
PowerPoint power_at(double mass, double half_span, double frontal_area, double speed);

/// The curve at `count` speeds evenly spaced over (0, max_speed].
std::vector<PowerPoint> power_curve(double mass, double half_span, double frontal_area,
                                    double max_speed, int count);

/// The curve as CSV: speed_m_s,induced_w,parasite_w,total_w (%.9g).
std::string power_curve_csv(const std::vector<PowerPoint>& curve);

}  // namespace flyer
