#include "recording/flight_sample.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flyer {
namespace {

// The body that carries a vertex: the one in whose frame its coordinates vary least over a few
// frames spread through the recording (membrane vertices are fixed to one body each; the
// recording keeps only the membrane's owner).
template <typename VertexAt>
int carrier_of(const FlightRecording& r, VertexAt vertex_at) {
  const int n = r.frame_count();
  const int samples = std::min(n, 9);
  int best = 0;
  double best_spread = std::numeric_limits<double>::infinity();
  for (int b = 0; b < r.body_count(); ++b) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int i = 0; i < samples; ++i) {
      const int k =
          samples == 1 ? 0 : static_cast<int>((static_cast<long>(n - 1) * i) / (samples - 1));
      const Vec3 local = r.orientation(k, b).conjugate() * (vertex_at(k) - r.position(k, b));
      lo = lo.cwiseMin(local);
      hi = hi.cwiseMax(local);
    }
    const double spread = (hi - lo).norm();
    if (spread < best_spread) {
      best_spread = spread;
      best = b;
    }
  }
  return best;
}

}  // namespace

FlightSampler::FlightSampler(const FlightRecording& r) : r_(r) {
  if (r.frame_count() == 0) return;
  membrane_carriers_.resize(r.membrane_count());
  for (int m = 0; m < r.membrane_count(); ++m) {
    for (int k = 0; k < 3; ++k) {
      membrane_carriers_[m][k] = carrier_of(r, [&](int f) { return r.membrane_vertex(f, m, k); });
    }
  }
  if (r.has_tail) {
    for (int k = 0; k < 3; ++k) {
      tail_carriers_[k] = carrier_of(r, [&](int f) { return r.tail_vertex(f, k); });
    }
  }
}

// The vertex, v0 at frame k and v1 at k + 1, moved with its body: its coordinates in the body's
// frame are interpolated (they are constant for a rigidly carried vertex) and placed by the
// interpolated pose.
Vec3 FlightSampler::carried(const Vec3& v0, const Vec3& v1, int body, int k, double s,
                            const FlightSample& out) const {
  if (s == 0.0) return v0;
  const Vec3 l0 = r_.orientation(k, body).conjugate() * (v0 - r_.position(k, body));
  const Vec3 l1 = r_.orientation(k + 1, body).conjugate() * (v1 - r_.position(k + 1, body));
  return out.positions[body] + out.orientations[body] * lerp(l0, l1, s);
}

FlightSample FlightSampler::frame(int frame) const {
  return at(r_.time.at(frame));
}

FlightSample FlightSampler::at(double t) const {
  const FlightRecording& r = r_;
  FlightSample out;
  const int n = r.frame_count();
  const double dt = r.time_step_s;
  t = std::clamp(t, 0.0, r.time.back());
  int k = std::clamp(static_cast<int>(std::floor(t / dt + 1e-9)), 0, n - 1);
  double s = k + 1 < n ? std::clamp(t / dt - k, 0.0, 1.0) : 0.0;
  if (s < 1e-9) s = 0.0;
  if (s > 1.0 - 1e-9 && k + 1 < n) {
    ++k;
    s = 0.0;
  }
  out.time = t;
  out.frame = k;
  out.fraction = s;
  const int k1 = s > 0.0 ? k + 1 : k;
  out.positions.resize(r.body_count());
  out.orientations.resize(r.body_count());
  for (int b = 0; b < r.body_count(); ++b) {
    out.positions[b] = lerp(r.position(k, b), r.position(k1, b), s);
    out.orientations[b] =
        s > 0.0 ? r.orientation(k, b).slerp(s, r.orientation(k1, b)) : r.orientation(k, b);
  }
  out.com = lerp(r.com_at(k), r.com_at(k1), s);
  out.com_velocity = lerp(r.com_velocity_at(k), r.com_velocity_at(k1), s);
  out.membranes.resize(r.membrane_count());
  for (int m = 0; m < r.membrane_count(); ++m) {
    for (int j = 0; j < 3; ++j) {
      out.membranes[m][j] = carried(r.membrane_vertex(k, m, j), r.membrane_vertex(k1, m, j),
                                    membrane_carriers_[m][j], k, s, out);
    }
  }
  if (r.has_tail) {
    for (int j = 0; j < 3; ++j) {
      out.tail[j] =
          carried(r.tail_vertex(k, j), r.tail_vertex(k1, j), tail_carriers_[j], k, s, out);
    }
  }
  return out;
}

}  // namespace flyer
