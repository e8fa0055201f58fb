// A flight for the report's WebGL viewer (assets/report/viewer.js): a JavaScript file that a
// page loads with <script src> (pages opened from file:// cannot fetch()), registering
// FLYER_FLIGHTS[id] = {meta, positions, rotations}. glTF's axes (y up), like the .glb.
#pragma once

#include <string>

#include "recording/recording.h"

namespace flyer {

/// The script for `r` under `id`. meta: name, species, dt, frames, bodies (name and capsules
/// [sx, sy, sz, ex, ey, ez, r] in the body's frame), membranes and tail (per vertex its carrying
/// body and its position in that body's frame), tips (body and point). positions: base64
/// float32, per frame the centre of mass then each body's centre; rotations: base64 int16,
/// per frame and body a unit quaternion x y z w times 32767.
std::string viewer_flight_script(const FlightRecording& r, const std::string& id);

/// Standard base64 (RFC 4648, with padding).
std::string base64(const void* data, std::size_t bytes);

}  // namespace flyer
