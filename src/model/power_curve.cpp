#include "model/power_curve.h"

#include <cmath>
#include <cstdio>

#include "core/math.h"

namespace flyer {

double power_curve_constant() {
  return std::pow(kInducedPowerFactor * kGravity * kGravity /
                      (3.0 * kPi * kAirDensity * kAirDensity * kBodyDragCoefficient),
                  0.25);
}

double minimum_power_speed(double mass, double half_span, double frontal_area) {
  return power_curve_constant() *
         std::pow(mass * mass / (half_span * half_span * frontal_area), 0.25);
}

double maximum_range_speed(double mass, double half_span, double frontal_area) {
  return std::pow(3.0, 0.25) * minimum_power_speed(mass, half_span, frontal_area);
}

double observed_speed_ratio(double mass) {
  return 0.9868 - 0.2706 * std::log10(mass);
}

PowerPoint power_at(double mass, double half_span, double frontal_area, double speed) {
  PowerPoint p;
  p.speed = speed;
  const double weight = mass * kGravity;
  p.induced = kInducedPowerFactor * weight * weight /
              (2.0 * kPi * kAirDensity * half_span * half_span * speed);
  p.parasite = 0.5 * kAirDensity * kBodyDragCoefficient * frontal_area * speed * speed * speed;
  p.total = p.induced + p.parasite;
  return p;
}

std::vector<PowerPoint> power_curve(double mass, double half_span, double frontal_area,
                                    double max_speed, int count) {
  std::vector<PowerPoint> out;
  out.reserve(count);
  for (int i = 1; i <= count; ++i) {
    out.push_back(power_at(mass, half_span, frontal_area, max_speed * i / count));
  }
  return out;
}

std::string power_curve_csv(const std::vector<PowerPoint>& curve) {
  std::string csv = "speed_m_s,induced_w,parasite_w,total_w\n";
  char line[128];
  for (const PowerPoint& p : curve) {
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g\n", p.speed, p.induced, p.parasite,
                  p.total);
    csv += line;
  }
  return csv;
}

}  // namespace flyer
