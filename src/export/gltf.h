// A flight as an animated glTF 2.0 binary (.glb) for Blender and three.js (docs/FORMATS.md):
// a node per body with its capsules as a mesh and translation and rotation samples at the
// recording's times, and the membranes (and the tail) as one mesh skinned to the bodies that
// carry their vertices. Metres; flyer's z up becomes glTF's y up: (x, y, z) -> (x, z, -y).
#pragma once

#include <string>

#include "recording/recording.h"

namespace flyer {

/// The .glb bytes of `r` (which must have frames). Node k < B is body k (node 0 the central
/// body, the creature's root), node B the skinned membranes; one animation, "flight", with a
/// translation and a rotation channel per body, LINEAR, keyed at every recorded time.
std::string recording_to_glb(const FlightRecording& r);

/// flyer's world axes to glTF's: (x, y, z) -> (x, z, -y), a rotation about x.
inline Vec3 to_gltf(const Vec3& v) {
  return {v.x(), v.z(), -v.y()};
}

}  // namespace flyer
