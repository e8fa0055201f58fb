// The Strouhal number of a recorded flight, St = f A / U (SPEC section 11, eq. 15).
#pragma once

#include "recording/recording.h"

namespace flyer {

struct StrouhalResult {
  double frequency_hz = 0.0;  ///< f = 1 / T.
  double amplitude_m = 0.0;   ///< A: the wingtip's vertical peak-to-peak excursion about the
                              ///< centre of mass, the mean over the whole cycles measured.
  double speed_m_s = 0.0;     ///< U: mean forward speed of the centre of mass.
  double st = 0.0;            ///< f A / U.
  double from_s = 0.0;        ///< The steady-cruise window measured.
  double to_s = 0.0;
  int cycles = 0;  ///< Whole wingbeat cycles in the window.
};

/// Measures St over the recording from `skip_s` seconds on (to skip the launch transient; the
/// window must hold a whole cycle). Throws InputError when it does not.
StrouhalResult strouhal_number(const FlightRecording& r, double skip_s = 3.0);

}  // namespace flyer
