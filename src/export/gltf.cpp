#include "export/gltf.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/json_fields.h"
#include "recording/flight_sample.h"

namespace flyer {
namespace {

constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// A quaternion in glTF's axes and order (x, y, z, w): conjugated by the axis rotation.
std::array<float, 4> gltf_rotation(const Quat& q) {
  const Quat n = q.normalized();
  return {float(n.x()), float(n.z()), float(-n.y()), float(n.w())};
}

// The binary chunk and the JSON arrays that point into it.
class Builder {
 public:
  Json json = Json::object();

  Builder() {
    for (const char* k : {"bufferViews", "accessors", "meshes", "nodes", "materials"})
      json[k] = Json::array();
  }

  /// Appends `bytes` (4-byte aligned) as a buffer view; returns its index.
  int view(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4 != 0) bin += '\0';
    Json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (target != 0) v["target"] = target;
    bin.append(static_cast<const char*>(data), bytes);
    json["bufferViews"].push_back(v);
    return static_cast<int>(json["bufferViews"].size()) - 1;
  }

  /// Float accessor of `count` items of `width` components (type "SCALAR", "VEC3", ...),
  /// with min and max when `bounds`.
  int floats(const std::vector<float>& v, int width, const char* type, int target, bool bounds) {
    const int bv = view(v.data(), v.size() * sizeof(float), target);
    Json a = {
        {"bufferView", bv}, {"componentType", kFloat}, {"count", v.size() / width}, {"type", type}};
    if (bounds) {
      std::vector<float> lo(width, std::numeric_limits<float>::infinity()), hi(width, -lo[0]);
      for (std::size_t i = 0; i < v.size(); ++i) {
        lo[i % width] = std::min(lo[i % width], v[i]);
        hi[i % width] = std::max(hi[i % width], v[i]);
      }
      a["min"] = Json::array();
      a["max"] = Json::array();
      for (int k = 0; k < width; ++k) {
        a["min"].push_back(double(lo[k]));
        a["max"].push_back(double(hi[k]));
      }
    }
    return push_accessor(a);
  }

  template <typename T>
  int integers(const std::vector<T>& v, int component, const char* type, std::size_t count,
               int target) {
    const int bv = view(v.data(), v.size() * sizeof(T), target);
    return push_accessor(
        {{"bufferView", bv}, {"componentType", component}, {"count", count}, {"type", type}});
  }

  std::string bin;

 private:
  int push_accessor(const Json& a) {
    json["accessors"].push_back(a);
    return static_cast<int>(json["accessors"].size()) - 1;
  }
};

// A triangle mesh being built: positions, normals, indices (and joints for skinning).
struct Mesh {
  std::vector<float> positions, normals;
  std::vector<std::uint16_t> indices;
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;

  std::uint16_t vertex(const Vec3& p, const Vec3& n) {
    if (positions.size() / 3 >= 65535) throw std::runtime_error("glTF: a mesh over 65535 vertices");
    const Vec3 gp = to_gltf(p), gn = to_gltf(n);
    positions.insert(positions.end(), {float(gp.x()), float(gp.y()), float(gp.z())});
    normals.insert(normals.end(), {float(gn.x()), float(gn.y()), float(gn.z())});
    return static_cast<std::uint16_t>(positions.size() / 3 - 1);
  }
  void triangle(int a, int b, int c) {
    indices.insert(indices.end(), {std::uint16_t(a), std::uint16_t(b), std::uint16_t(c)});
  }
};

// A capsule in its body's frame: two hemispheres of kRings rings and a cylinder between them,
// kSegments around, one vertex at each pole.
void add_capsule(Mesh& m, const Capsule& c) {
  constexpr int kSegments = 12, kRings = 4;
  const Vec3 d = c.end - c.start;
  const double length = d.norm();
  const Vec3 w = length > 1e-12 ? Vec3(d / length) : Vec3::UnitX();
  const Vec3 u = w.unitOrthogonal(), v = w.cross(u);
  const int first = m.vertex(c.start - c.radius * w, -w);
  // Rings from the start's pole to the end's: the start hemisphere up to its equator, then
  // the end hemisphere from its equator.
  int rings = 0;
  for (int half = 0; half < 2; ++half) {
    for (int j = 0; j < kRings; ++j) {
      const double phi =
          half == 0 ? -0.5 * kPi + (j + 1) * 0.5 * kPi / kRings : j * 0.5 * kPi / kRings;
      const Vec3 centre = half == 0 ? c.start : c.end;
      for (int s = 0; s < kSegments; ++s) {
        const double t = 2.0 * kPi * s / kSegments;
        const Vec3 n = std::cos(phi) * (std::cos(t) * u + std::sin(t) * v) + std::sin(phi) * w;
        m.vertex(centre + c.radius * n, n);
      }
      ++rings;
    }
  }
  const int last = m.vertex(c.end + c.radius * w, w);
  auto at = [&](int ring, int s) { return first + 1 + ring * kSegments + (s % kSegments); };
  for (int s = 0; s < kSegments; ++s) {
    m.triangle(first, at(0, s + 1), at(0, s));
    for (int j = 0; j + 1 < rings; ++j) {
      m.triangle(at(j, s), at(j, s + 1), at(j + 1, s + 1));
      m.triangle(at(j, s), at(j + 1, s + 1), at(j + 1, s));
    }
    m.triangle(last, at(rings - 1, s), at(rings - 1, s + 1));
  }
}

int add_mesh(Builder& b, const Mesh& m, int material, const std::string& name, bool skinned) {
  Json attributes = {{"POSITION", b.floats(m.positions, 3, "VEC3", kArrayBuffer, true)},
                     {"NORMAL", b.floats(m.normals, 3, "VEC3", kArrayBuffer, false)}};
  if (skinned) {
    attributes["JOINTS_0"] =
        b.integers(m.joints, kUnsignedByte, "VEC4", m.joints.size() / 4, kArrayBuffer);
    attributes["WEIGHTS_0"] = b.floats(m.weights, 4, "VEC4", kArrayBuffer, false);
  }
  const int indices =
      b.integers(m.indices, kUnsignedShort, "SCALAR", m.indices.size(), kElementArrayBuffer);
  b.json["meshes"].push_back({{"name", name},
                              {"primitives", Json::array({{{"attributes", attributes},
                                                           {"indices", indices},
                                                           {"material", material},
                                                           {"mode", 4}}})}});
  return static_cast<int>(b.json["meshes"].size()) - 1;
}

Json material(const char* name, std::array<double, 3> rgb, double roughness, bool double_sided) {
  return {{"name", name},
          {"doubleSided", double_sided},
          {"pbrMetallicRoughness",
           {{"baseColorFactor", {rgb[0], rgb[1], rgb[2], 1.0}},
            {"metallicFactor", 0.0},
            {"roughnessFactor", roughness}}}};
}

}  // namespace

std::string recording_to_glb(const FlightRecording& r) {
  const int frames = r.frame_count(), bodies = r.body_count();
  if (frames == 0) throw std::runtime_error("glTF: the recording has no frames");
  if (bodies > 255) throw std::runtime_error("glTF: over 255 bodies for byte joints");
  const FlightSampler sampler(r);
  Builder b;
  b.json["asset"] = {{"version", "2.0"},
                     {"generator", "flyer export --gltf"},
                     {"extras",
                      {{"creature", r.name},
                       {"species", r.species},
                       {"time_step_s", r.time_step_s},
                       {"frames", frames}}}};
  b.json["materials"].push_back(material("capsule", {0.15, 0.17, 0.22}, 0.6, false));
  b.json["materials"].push_back(material("membrane", {0.95, 0.6, 0.2}, 0.8, true));

  // A node per body, its capsules as its mesh (in its own frame), posed as at frame 0.
  for (int k = 0; k < bodies; ++k) {
    Json node = {
        {"name", r.bodies[k].name.empty() ? "body" + std::to_string(k) : r.bodies[k].name}};
    if (!r.bodies[k].capsules.empty()) {
      Mesh m;
      for (const Capsule& c : r.bodies[k].capsules) add_capsule(m, c);
      node["mesh"] = add_mesh(b, m, 0, node["name"].get<std::string>(), false);
    }
    const Vec3 p = to_gltf(r.position(0, k));
    const auto q = gltf_rotation(r.orientation(0, k));
    node["translation"] = {p.x(), p.y(), p.z()};
    node["rotation"] = {q[0], q[1], q[2], q[3]};
    b.json["nodes"].push_back(node);
  }

  // The membranes and the tail: world positions at frame 0, each vertex skinned with weight 1
  // to the body that carries it; the inverse bind matrices undo those bodies' frame-0 poses.
  Mesh wing;
  auto skinned = [&](const Vec3& p, const Vec3& n, int body) {
    const int v = wing.vertex(p, n);
    wing.joints.insert(wing.joints.end(), {std::uint8_t(body), 0, 0, 0});
    wing.weights.insert(wing.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    return v;
  };
  auto triangle = [&](const std::array<Vec3, 3>& v, const std::array<int, 3>& carriers) {
    Vec3 n = (v[1] - v[0]).cross(v[2] - v[0]);
    n = n.norm() > 1e-12 ? Vec3(n.normalized()) : Vec3::UnitZ();
    const int a = skinned(v[0], n, carriers[0]), c = skinned(v[1], n, carriers[1]),
              d = skinned(v[2], n, carriers[2]);
    wing.triangle(a, c, d);
  };
  for (int m = 0; m < r.membrane_count(); ++m) {
    triangle({r.membrane_vertex(0, m, 0), r.membrane_vertex(0, m, 1), r.membrane_vertex(0, m, 2)},
             {sampler.membrane_carrier(m, 0), sampler.membrane_carrier(m, 1),
              sampler.membrane_carrier(m, 2)});
  }
  if (r.has_tail) {
    triangle({r.tail_vertex(0, 0), r.tail_vertex(0, 1), r.tail_vertex(0, 2)},
             {sampler.tail_carrier(0), sampler.tail_carrier(1), sampler.tail_carrier(2)});
  }
  Json scene_nodes = Json::array();
  for (int k = 0; k < bodies; ++k) scene_nodes.push_back(k);
  if (!wing.indices.empty()) {
    std::vector<float> inverse_bind;
    for (int k = 0; k < bodies; ++k) {
      // Column-major 4x4 of the inverse of (translation p, rotation R): (R^T, -R^T p).
      const auto q = gltf_rotation(r.orientation(0, k));
      const Mat3 rot = Quat(q[3], q[0], q[1], q[2]).toRotationMatrix();
      const Vec3 p = to_gltf(r.position(0, k));
      const Mat3 rt = rot.transpose();
      const Vec3 t = -(rt * p);
      for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) inverse_bind.push_back(float(rt(row, col)));
        inverse_bind.push_back(0.0f);
      }
      inverse_bind.insert(inverse_bind.end(), {float(t.x()), float(t.y()), float(t.z()), 1.0f});
    }
    const int ibm = b.floats(inverse_bind, 16, "MAT4", 0, false);
    Json joints = Json::array();
    for (int k = 0; k < bodies; ++k) joints.push_back(k);
    b.json["skins"] =
        Json::array({{{"name", "bodies"}, {"inverseBindMatrices", ibm}, {"joints", joints}}});
    b.json["nodes"].push_back(
        {{"name", "membranes"}, {"mesh", add_mesh(b, wing, 1, "membranes", true)}, {"skin", 0}});
    scene_nodes.push_back(bodies);
  }
  b.json["scenes"] =
      Json::array({{{"name", r.name.empty() ? "flight" : r.name}, {"nodes", scene_nodes}}});
  b.json["scene"] = 0;

  // The animation: every recorded time, a translation and a rotation per body.
  std::vector<float> times(frames);
  for (int f = 0; f < frames; ++f) times[f] = float(r.time[f]);
  const int input = b.floats(times, 1, "SCALAR", 0, true);
  Json samplers = Json::array(), channels = Json::array();
  for (int k = 0; k < bodies; ++k) {
    std::vector<float> t, q;
    t.reserve(3 * frames);
    q.reserve(4 * frames);
    for (int f = 0; f < frames; ++f) {
      const Vec3 p = to_gltf(r.position(f, k));
      t.insert(t.end(), {float(p.x()), float(p.y()), float(p.z())});
      const auto g = gltf_rotation(r.orientation(f, k));
      q.insert(q.end(), g.begin(), g.end());
    }
    for (const auto& [path, values, width, type] :
         {std::tuple{"translation", &t, 3, "VEC3"}, std::tuple{"rotation", &q, 4, "VEC4"}}) {
      samplers.push_back({{"input", input},
                          {"output", b.floats(*values, width, type, 0, false)},
                          {"interpolation", "LINEAR"}});
      channels.push_back(
          {{"sampler", samplers.size() - 1}, {"target", {{"node", k}, {"path", path}}}});
    }
  }
  b.json["animations"] =
      Json::array({{{"name", "flight"}, {"samplers", samplers}, {"channels", channels}}});

  while (b.bin.size() % 4 != 0) b.bin += '\0';
  b.json["buffers"] = Json::array({{{"byteLength", b.bin.size()}}});
  std::string text = b.json.dump();
  while (text.size() % 4 != 0) text += ' ';

  std::string out;
  auto put32 = [&](std::uint32_t v) {
    char bytes[4];
    std::memcpy(bytes, &v, 4);
    out.append(bytes, 4);
  };
  put32(0x46546C67);  // "glTF"
  put32(2);
  put32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + b.bin.size()));
  put32(static_cast<std::uint32_t>(text.size()));
  put32(0x4E4F534A);  // "JSON"
  out += text;
  put32(static_cast<std::uint32_t>(b.bin.size()));
  put32(0x004E4942);  // "BIN"
  out += b.bin;
  return out;
}

}  // namespace flyer
