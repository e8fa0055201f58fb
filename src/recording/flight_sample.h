// A recorded flight at any time, not only at its recorded steps: what a movie frame shows when
// its time falls between two steps (a 50 Hz recording shown at 60 frames/s, slow motion).
#pragma once

#include <array>
#include <vector>

#include "core/math.h"
#include "recording/recording.h"

namespace flyer {

/// The state of a recorded flight at time `time`, between frames `frame` and `frame` + 1.
struct FlightSample {
  double time = 0.0;               ///< s
  int frame = 0;                   ///< The recorded frame at or before `time`.
  double fraction = 0;             ///< Where `time` lies between `frame` (0) and the next (1).
  std::vector<Vec3> positions;     ///< Per body: centre of mass (m).
  std::vector<Quat> orientations;  ///< Per body.
  std::vector<std::array<Vec3, 3>> membranes;  ///< Per membrane: its three vertices (m).
  std::array<Vec3, 3> tail;                    ///< Apex, right, left (m), when the tail exists.
  Vec3 com = Vec3::Zero();                     ///< m
  Vec3 com_velocity = Vec3::Zero();            ///< m/s

  /// World position of a body-fixed point (m).
  Vec3 point(const BodyPoint& p) const {
    return positions[p.body] + orientations[p.body] * p.local;
  }
};

/// Samples a recording at any time: body positions linearly between the two recorded frames
/// around it, orientations by slerp, and every membrane and tail vertex carried by the body it
/// is fixed to (found once from the recording: the body in whose frame it stays still), so a
/// wing keeps its shape between steps. At a recorded step it gives that frame exactly.
class FlightSampler {
 public:
  explicit FlightSampler(const FlightRecording& r);

  /// The flight at `t` (s), clamped to the recording; the recording must have frames.
  FlightSample at(double t) const;
  /// Recorded frame `frame` as it is.
  FlightSample frame(int frame) const;

  const FlightRecording& recording() const { return r_; }
  /// The body carrying vertex `k` (0-2) of membrane `m`, and tail vertex `k`.
  int membrane_carrier(int m, int k) const { return membrane_carriers_[m][k]; }
  int tail_carrier(int k) const { return tail_carriers_[k]; }

 private:
  Vec3 carried(const Vec3& v0, const Vec3& v1, int body, int k, double s,
               const FlightSample& out) const;

  const FlightRecording& r_;
  std::vector<std::array<int, 3>> membrane_carriers_;  ///< The body carrying each vertex.
  std::array<int, 3> tail_carriers_{};
};

/// Linear interpolation of a per-frame value between frames k and k + 1 at fraction s.
inline Vec3 lerp(const Vec3& a, const Vec3& b, double s) {
  return a + s * (b - a);
}

}  // namespace flyer
