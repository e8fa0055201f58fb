#include "experiments/strouhal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace flyer {

StrouhalResult strouhal_number(const FlightRecording& r, double skip_s) {
  StrouhalResult s;
  if (r.frame_count() < 2 || !(r.cycle_period_s > 0.0)) {
    throw InputError("the recording is too short to measure a Strouhal number");
  }
  const double period = r.cycle_period_s;
  s.frequency_hz = 1.0 / period;
  const double end = r.time.back();
  const int first = static_cast<int>(std::ceil(skip_s / r.time_step_s - 1e-9));
  s.cycles = static_cast<int>(std::floor((end - first * r.time_step_s) / period + 1e-9));
  if (first >= r.frame_count() || s.cycles < 1) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the flight (%.2f s) holds no whole %.3f s wingbeat after the first %.2f s "
                  "(lower --skip, or record longer)",
                  end, period, skip_s);
    throw InputError(buf);
  }
  s.from_s = r.time[first];
  s.to_s = s.from_s + s.cycles * period;
  double amplitude_sum = 0.0;
  for (int c = 0; c < s.cycles; ++c) {
    const double t0 = s.from_s + c * period, t1 = t0 + period;
    double lo = 1e300, hi = -1e300;
    for (int f = first; f < r.frame_count() && r.time[f] <= t1 + 1e-9; ++f) {
      if (r.time[f] < t0 - 1e-9) continue;
      const double z = r.point(f, r.right_tip).z() - r.com_at(f).z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    amplitude_sum += hi - lo;
  }
  s.amplitude_m = amplitude_sum / s.cycles;
  double speed_sum = 0.0;
  int n = 0;
  for (int f = first; f < r.frame_count() && r.time[f] <= s.to_s + 1e-9; ++f) {
    speed_sum += r.com_velocity_at(f).x();
    ++n;
  }
  s.speed_m_s = speed_sum / n;
  s.st = s.speed_m_s > 0.0 ? s.frequency_hz * s.amplitude_m / s.speed_m_s : 0.0;
  return s;
}

}  // namespace flyer
