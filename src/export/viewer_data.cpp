#include "export/viewer_data.h"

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

std::string viewer_flight_script(const FlightRecording& r, const std::string& id) {
  const int frames = r.frame_count(), bodies = r.body_count();
  const FlightSampler sampler(r);
  auto vec = [](const Vec3& v) {
    const Vec3 g = to_gltf(v);
    return Json::array({float(g.x()), float(g.y()), float(g.z())});
  };
  Json meta = {{"name", r.name},        {"species", r.species},    {"dt", r.time_step_s},
               {"frames", frames},      {"bodies", Json::array()}, {"membranes", Json::array()},
               {"tail", Json::array()}, {"tips", Json::array()}};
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
  std::vector<float> positions;
  std::vector<std::int16_t> rotations;
  positions.reserve(static_cast<std::size_t>(frames) * (bodies + 1) * 3);
  rotations.reserve(static_cast<std::size_t>(frames) * bodies * 4);
  for (int f = 0; f < frames; ++f) {
    for (const auto& x : vec(r.com_at(f))) positions.push_back(x.get<float>());
    for (int b = 0; b < bodies; ++b) {
      for (const auto& x : vec(r.position(f, b))) positions.push_back(x.get<float>());
      const Quat q = r.orientation(f, b).normalized();
      for (double c : {q.x(), q.z(), -q.y(), q.w()}) {
        rotations.push_back(static_cast<std::int16_t>(std::lround(c * 32767.0)));
      }
    }
  }
  const Json key = id;
  return "window.FLYER_FLIGHTS = window.FLYER_FLIGHTS || {};\nwindow.FLYER_FLIGHTS[" + key.dump() +
         "] = {\"meta\": " + meta.dump() + ",\n\"positions\": \"" +
         base64(positions.data(), positions.size() * sizeof(float)) + "\",\n\"rotations\": \"" +
         base64(rotations.data(), rotations.size() * sizeof(std::int16_t)) + "\"};\n";
}

}  // namespace flyer
