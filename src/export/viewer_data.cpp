#include "export/viewer_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/json_fields.h"
#include "export/gltf.h"
#include "recording/flight_sample.h"

namespace flyer {

std::string base64(const void* data, std::size_t bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const unsigned a = p[i], b = i + 1 < bytes ? p[i + 1] : 0, c = i + 2 < bytes ? p[i + 2] : 0;
    const unsigned v = (a << 16) | (b << 8) | c;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes ? k[v & 63] : '=';
  }
  return out;
}

double viewer_sample_rate(const FlightRecording& r) {
  const double recorded = r.time_step_s > 0 ? 1.0 / r.time_step_s : 100.0;
  const double wingbeat = r.cycle_period_s > 0 ? 1.0 / r.cycle_period_s : 0.0;
  // 1.9 MB for 45 s: 12 bytes of centre of mass and 9 a body per sample, 4/3 for base64.
  const double budget = 1.9e6 / 45.0 / (4.0 / 3.0 * (12.0 + 9.0 * r.body_count()));
  return std::min({recorded, std::max(50.0, 12.0 * wingbeat), budget});
}

std::string viewer_flight_script(const FlightRecording& r, const std::string& id) {
  const int bodies = r.body_count();
  const FlightSampler sampler(r);
  const double rate = viewer_sample_rate(r);
  const double duration = r.time.empty() ? 0.0 : r.time.back();
  const int samples = static_cast<int>(std::floor(duration * rate + 1e-9)) + 1;
  auto vec = [](const Vec3& v) {
    const Vec3 g = to_gltf(v);
    return Json::array({float(g.x()), float(g.y()), float(g.z())});
  };
  // The largest distance of a body's centre from the centre of mass sets the offsets' unit.
  std::vector<FlightSample> at;
  at.reserve(samples);
  double reach = 1e-6;
  for (int k = 0; k < samples; ++k) {
    at.push_back(sampler.at(k / rate));
    for (int b = 0; b < bodies; ++b) {
      reach = std::max(reach, (at.back().positions[b] - at.back().com).cwiseAbs().maxCoeff());
    }
  }
  const double unit = reach / 2040.0;
  Json meta = {{"name", r.name},
               {"species", r.species},
               {"dt", 1.0 / rate},
               {"frames", samples},
               {"offset_scale", unit},
               {"bodies", Json::array()},
               {"membranes", Json::array()},
               {"tail", Json::array()},
               {"tips", Json::array()}};
  for (const RecordedBody& b : r.bodies) {
    Json caps = Json::array();
    for (const Capsule& c : b.capsules) {
      Json one = vec(c.start);
      for (const auto& x : vec(c.end)) one.push_back(x);
      one.push_back(float(c.radius));
      caps.push_back(one);
    }
    meta["bodies"].push_back({{"name", b.name}, {"capsules", caps}});
  }
  // A carried vertex in its carrier's frame, from frame 0.
  auto local = [&](const Vec3& world, int body) {
    const Vec3 l = r.orientation(0, body).conjugate() * (world - r.position(0, body));
    Json j = vec(l);
    j.insert(j.begin(), body);
    return j;
  };
  for (int m = 0; m < r.membrane_count(); ++m) {
    Json tri = Json::array();
    for (int k = 0; k < 3; ++k)
      tri.push_back(local(r.membrane_vertex(0, m, k), sampler.membrane_carrier(m, k)));
    meta["membranes"].push_back(tri);
  }
  if (r.has_tail) {
    for (int k = 0; k < 3; ++k)
      meta["tail"].push_back(local(r.tail_vertex(0, k), sampler.tail_carrier(k)));
  }
  for (const BodyPoint* tip : {&r.right_tip, &r.left_tip}) {
    meta["tips"].push_back({{"body", tip->body}, {"point", vec(tip->local)}});
  }
  std::vector<float> com;
  std::vector<std::uint8_t> poses;  // per body 6 values of 12 bits, two in 3 bytes
  com.reserve(3 * static_cast<std::size_t>(samples));
  poses.reserve(9 * static_cast<std::size_t>(samples) * bodies);
  auto pack = [&](double a, double b) {  // each in [-2047, 2047], stored plus 2048
    const auto u = static_cast<unsigned>(std::clamp<long>(std::lround(a), -2047, 2047) + 2048);
    const auto v = static_cast<unsigned>(std::clamp<long>(std::lround(b), -2047, 2047) + 2048);
    poses.insert(poses.end(), {std::uint8_t(u & 0xff), std::uint8_t((u >> 8) | ((v & 0xf) << 4)),
                               std::uint8_t(v >> 4)});
  };
  for (const FlightSample& f : at) {
    const Vec3 c = to_gltf(f.com);
    com.insert(com.end(), {float(c.x()), float(c.y()), float(c.z())});
    for (int b = 0; b < bodies; ++b) {
      const Vec3 d = to_gltf(f.positions[b] - f.com) / unit;
      Quat q = f.orientations[b].normalized();
      if (q.w() < 0) q.coeffs() = -q.coeffs();  // the same rotation, with w >= 0
      pack(d.x(), d.y());
      pack(d.z(), 2047.0 * q.x());
      pack(2047.0 * q.z(), -2047.0 * q.y());
    }
  }
  const Json key = id;
  auto blob = [](const auto& v) { return base64(v.data(), v.size() * sizeof(v[0])); };
  return "window.FLYER_FLIGHTS = window.FLYER_FLIGHTS || {};\nwindow.FLYER_FLIGHTS[" + key.dump() +
         "] = {\"meta\": " + meta.dump() + ",\n\"com\": \"" + blob(com) + "\",\n\"poses\": \"" +
         blob(poses) + "\"};\n";
}

}  // namespace flyer
