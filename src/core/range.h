// A closed interval of allowed values.
#pragma once

#include <algorithm>

namespace flyer {

/// A closed interval [lo, hi] of allowed values, in the units of the quantity it bounds.
struct Range {
  double lo = 0.0;
  double hi = 0.0;

  bool contains(double x) const { return x >= lo && x <= hi; }
  double clamp(double x) const { return std::clamp(x, lo, hi); }
  double width() const { return hi - lo; }
  /// Signed relative distance outside the range (0 inside): how far x lies below lo or above
  /// hi, divided by that bound. The morphological penalty of SPEC section 9 uses it.
  double relative_deviation(double x) const {
    if (x < lo) return (lo - x) / lo;
    if (x > hi) return (x - hi) / hi;
    return 0.0;
  }
};

}  // namespace flyer
