// A flight for the report's WebGL viewer (assets/report/viewer.js): a JavaScript file that a
// page loads with <script src> (pages opened from file:// cannot fetch()), registering
// FLYER_FLIGHTS[id] = {meta, com, poses}. glTF's axes (y up), like the .glb.
#pragma once

#include <string>

#include "recording/recording.h"

namespace flyer {

/// The script for `r` under `id`. The flight is sampled at the recording's own rate, or slower
/// where that is faster than 12 samples a wingbeat (at least 50 Hz) or than 1.9 MB for 45 s
/// allows (S1, 17 bodies: 192 Hz against its 200 Hz steps), poses interpolated between
/// recorded steps (recording/flight_sample.h); the viewer interpolates between samples. meta: name,
/// species, dt (1 / rate), frames, offset_scale, bodies (name and capsules [sx, sy, sz, ex, ey, ez,
/// r] in the body's frame), membranes and tail (per vertex its carrying body and its position in
/// that body's frame), tips (body and point). com: base64 float32, 3 per sample. poses: base64, per
/// sample and body six signed 12-bit values packed two in three bytes (each plus 2048; the first in
/// the low 12 bits): its centre less the centre of mass (x y z, in units of offset_scale m), then
/// its quaternion's x y z times 2047 (w = sqrt(1 - x^2 - y^2 - z^2) >= 0).
std::string viewer_flight_script(const FlightRecording& r, const std::string& id);

/// The viewer's sampling rate for `r` (Hz), as above.
double viewer_sample_rate(const FlightRecording& r);

/// Standard base64 (RFC 4648, with padding).
std::string base64(const void* data, std::size_t bytes);

}  // namespace flyer
