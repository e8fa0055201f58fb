// The wingbeat controller of SPEC section 5, eq. (1): cosine interpolation between control
// points placed around the cycle.
#pragma once

#include <vector>

#include "model/genome.h"

namespace flyer {

/// Control points may not be closer than this fraction of the cycle (SPEC sections 3 and 5).
inline constexpr double kMinPhaseSpacing = 0.1;
/// Rounding slack when comparing phase distances against kMinPhaseSpacing.
inline constexpr double kPhaseTolerance = 1e-9;

/// Distance between two phases measured around the cycle, in [0, 0.5].
double phase_distance(double a, double b);

/// One degree of freedom's controller: a periodic function of the cycle phase built from
/// control points by eq. (1). Between neighbouring points (u_n, t_n) and (u_n+1, t_n+1),
///   U = (u_n + u_n+1)/2 + (u_n - u_n+1)/2 cos(pi (t - t_n)/(t_n+1 - t_n)),
/// the last point joined back to the first. U passes through every point with zero slope there,
/// so it is C1-continuous.
class Controller {
 public:
  Controller() = default;
  /// Points in any order; they are sorted by phase. An empty list gives U = 0.
  explicit Controller(ControlPoints points);

  /// U at cycle phase `phase` (any real; taken modulo 1), in units of the joint range.
  double value(double phase) const;
  /// dU/dphase at `phase` (per cycle).
  double slope(double phase) const;

  const ControlPoints& points() const { return points_; }

 private:
  // The index n of the span [t_n, t_n+1) holding `phase`, and the span's start and length.
  struct Span {
    int n;
    double start;
    double length;
  };
  Span span(double phase) const;

  ControlPoints points_;
};

/// True if some controller of the genome has two points of different u: it flaps.
bool has_oscillating_pair(const Genome& genome);

}  // namespace flyer
