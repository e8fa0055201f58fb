#include "model/controller.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace flyer {

double phase_distance(double a, double b) {
  double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

Controller::Controller(ControlPoints points) : points_(std::move(points)) {
  std::stable_sort(points_.begin(), points_.end(),
                   [](const ControlPoint& a, const ControlPoint& b) { return a.phase < b.phase; });
}

Controller::Span Controller::span(double phase) const {
  const int count = static_cast<int>(points_.size());
  const double x = phase - std::floor(phase);
  for (int i = 0; i + 1 < count; ++i) {
    if (x >= points_[i].phase && x < points_[i + 1].phase) {
      return {i, points_[i].phase, points_[i + 1].phase - points_[i].phase};
    }
  }
  // The last span wraps from the last point to the first point of the next cycle.
  const double start = points_[count - 1].phase;
  return {count - 1, start, points_[0].phase + 1.0 - start};
}

double Controller::value(double phase) const {
  const int count = static_cast<int>(points_.size());
  if (count == 0) return 0.0;
  if (count == 1) return points_[0].u;
  const Span s = span(phase);
  double x = phase - std::floor(phase);
  if (x < s.start) x += 1.0;
  const double a = points_[s.n].u;
  const double b = points_[(s.n + 1) % count].u;
  return 0.5 * (a + b) + 0.5 * (a - b) * std::cos(kPi * (x - s.start) / s.length);
}

double Controller::slope(double phase) const {
  const int count = static_cast<int>(points_.size());
  if (count < 2) return 0.0;
  const Span s = span(phase);
  double x = phase - std::floor(phase);
  if (x < s.start) x += 1.0;
  const double a = points_[s.n].u;
  const double b = points_[(s.n + 1) % count].u;
  return -0.5 * (a - b) * std::sin(kPi * (x - s.start) / s.length) * kPi / s.length;
}

bool has_oscillating_pair(const Genome& genome) {
  auto flaps = [](const ControlPoints& pts) {
    for (const auto& p : pts) {
      if (p.u != pts.front().u) return true;
    }
    return false;
  };
  for (const auto& s : genome.segments) {
    if (flaps(s.dihedral) || flaps(s.sweep)) return true;
  }
  return false;
}

}  // namespace flyer
