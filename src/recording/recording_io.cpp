// Version 1 of the flight recording file (docs/FORMATS.md).
#include <bit>
#include <cmath>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "recording/recording.h"

namespace flyer {

static_assert(std::endian::native == std::endian::little,
              "recordings are little-endian; add byte swapping for this platform");

namespace {

constexpr char kMagic[8] = {'F', 'L', 'Y', 'E', 'R', 'R', 'E', 'C'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 40;
constexpr std::size_t kChecksumBytes = 8;

struct Sizes {
  std::uint32_t metadata_bytes = 0;
  std::uint32_t frames = 0;
  std::uint32_t bodies = 0;
  std::uint32_t membranes = 0;
  std::uint32_t dofs = 0;
  std::uint32_t tail_vertices = 0;

  std::size_t frame_bytes() const {
    return 7 * 8 +
           4 * (7 * std::size_t{bodies} + 9 * std::size_t{membranes} +
                3 * std::size_t{tail_vertices} + 2 * std::size_t{dofs} + 3 * std::size_t{bodies});
  }
  std::size_t file_bytes() const {
    return kHeaderBytes + metadata_bytes + std::size_t{frames} * frame_bytes() + kChecksumBytes;
  }
};

template <typename T>
void put(std::string& out, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
void put_array(std::string& out, const T* data, std::size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

template <typename T>
T get(const std::string& in, std::size_t& at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  at += sizeof(T);
  return value;
}

template <typename T>
void get_array(const std::string& in, std::size_t& at, T* data, std::size_t count) {
  std::memcpy(data, in.data() + at, count * sizeof(T));
  at += count * sizeof(T);
}

Json vec_json(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

// Reads the metadata object into `r`, recording every problem in `fr`.
void read_metadata(const Json& j, FieldReader& fr, FlightRecording& r) {
  auto vec = [&](const Json& obj, const std::string& path, const char* key) {
    const Json* v = fr.member(obj, path, key);
    Vec3 out = Vec3::Zero();
    if (v == nullptr) return out;
    if (!v->is_array() || v->size() != 3) {
      fr.problem(join_path(path, key), "expected [x, y, z]");
      return out;
    }
    for (int i = 0; i < 3; ++i) {
      if (!(*v)[i].is_number()) {
        fr.problem(join_path(path, key), "expected numbers");
        return out;
      }
      out[i] = (*v)[i].get<double>();
    }
    return out;
  };
  if (const Json* c = fr.object(j, "", "creature")) {
    r.name = fr.string(*c, "creature", "name").value_or("");
    r.species = fr.string(*c, "creature", "species").value_or("");
    r.time_step_s = fr.number(*c, "creature", "time_step_s").value_or(0.0);
    r.cycle_period_s = fr.number(*c, "creature", "cycle_period_s").value_or(0.0);
    if (const Json* m = fr.object(*c, "creature", "morphometrics")) {
      r.morphometrics = morphometrics_from_json(*m, fr.source() + " (creature.morphometrics)");
    }
    if (!(r.time_step_s > 0.0)) fr.problem("creature.time_step_s", "expected a positive step");
  }
  if (const Json* g = fr.object(j, "", "genome")) r.genome = *g;
  r.species_text = fr.string(j, "", "species").value_or("");
  if (const Json* o = fr.object(j, "", "options")) r.options = *o;
  if (const Json* bodies = fr.member(j, "", "bodies"); bodies && bodies->is_array()) {
    for (std::size_t i = 0; i < bodies->size(); ++i) {
      const Json& jb = (*bodies)[i];
      const std::string p = "bodies[" + std::to_string(i) + "]";
      RecordedBody b;
      b.name = fr.string(jb, p, "name").value_or("");
      b.side = fr.choice(jb, p, "side", kSideNames).value_or(Side::kCentre);
      if (const Json* caps = fr.member(jb, p, "capsules"); caps && caps->is_array()) {
        for (std::size_t k = 0; k < caps->size(); ++k) {
          const std::string cp = p + ".capsules[" + std::to_string(k) + "]";
          Capsule c;
          c.start = vec((*caps)[k], cp, "start");
          c.end = vec((*caps)[k], cp, "end");
          c.radius = fr.number((*caps)[k], cp, "radius").value_or(0.0);
          b.capsules.push_back(c);
        }
      }
      r.bodies.push_back(b);
    }
  } else {
    fr.problem("bodies", "expected an array");
  }
  if (const Json* owners = fr.member(j, "", "membrane_owners"); owners && owners->is_array()) {
    for (const Json& o : *owners) {
      if (!o.is_number_integer()) {
        fr.problem("membrane_owners", "expected body indices");
        break;
      }
      r.membrane_owner.push_back(o.get<int>());
    }
  }
  if (const Json* t = fr.member(j, "", "tail"); t && t->is_boolean()) r.has_tail = t->get<bool>();
  if (const Json* tips = fr.object(j, "", "tips")) {
    for (const char* side : {"right", "left"}) {
      if (const Json* tip = fr.object(*tips, "tips", side)) {
        BodyPoint& bp = std::string(side) == "right" ? r.right_tip : r.left_tip;
        bp.body =
            static_cast<int>(fr.integer(*tip, std::string("tips.") + side, "body").value_or(0));
        bp.local = vec(*tip, std::string("tips.") + side, "point");
      }
    }
  }
  if (const Json* dofs = fr.member(j, "", "dofs"); dofs && dofs->is_array()) {
    for (const Json& d : *dofs) r.dof_names.push_back(d.is_string() ? d.get<std::string>() : "");
  }
  if (const Json* s = fr.object(j, "", "summary")) {
    r.summary = flight_summary_from_json(*s, fr.source() + " (summary)");
  }
  if (const Json* events = fr.member(j, "", "events"); events && events->is_array()) {
    for (std::size_t i = 0; i < events->size(); ++i) {
      const std::string p = "events[" + std::to_string(i) + "]";
      RecordedEvent e;
      e.step = static_cast<int>(fr.integer((*events)[i], p, "step").value_or(0));
      e.kind = fr.string((*events)[i], p, "kind").value_or("");
      e.value = vec((*events)[i], p, "value");
      e.detail = fr.string((*events)[i], p, "detail").value_or("");
      r.events.push_back(e);
    }
  }
}

}  // namespace

Json recording_metadata(const FlightRecording& r) {
  Json j;
  j["creature"] = {{"name", r.name},
                   {"species", r.species},
                   {"time_step_s", r.time_step_s},
                   {"cycle_period_s", r.cycle_period_s},
                   {"morphometrics", morphometrics_to_json(r.morphometrics)}};
  j["genome"] = r.genome;
  j["species"] = r.species_text;
  j["options"] = r.options;
  Json bodies = Json::array();
  for (const RecordedBody& b : r.bodies) {
    Json caps = Json::array();
    for (const Capsule& c : b.capsules) {
      caps.push_back(
          {{"start", vec_json(c.start)}, {"end", vec_json(c.end)}, {"radius", c.radius}});
    }
    bodies.push_back(
        {{"name", b.name}, {"side", enum_name(kSideNames, b.side)}, {"capsules", caps}});
  }
  j["bodies"] = bodies;
  j["membrane_owners"] = r.membrane_owner;
  j["tail"] = r.has_tail;
  j["tips"] = {{"right", {{"body", r.right_tip.body}, {"point", vec_json(r.right_tip.local)}}},
               {"left", {{"body", r.left_tip.body}, {"point", vec_json(r.left_tip.local)}}}};
  j["dofs"] = r.dof_names;
  j["summary"] = flight_summary_to_json(r.summary);
  Json events = Json::array();
  for (const RecordedEvent& e : r.events) {
    events.push_back(
        {{"step", e.step}, {"kind", e.kind}, {"value", vec_json(e.value)}, {"detail", e.detail}});
  }
  j["events"] = events;
  return j;
}

Vec3 FlightRecording::position(int frame, int body) const {
  const float* p = &poses[(static_cast<std::size_t>(frame) * bodies.size() + body) * 7];
  return {p[0], p[1], p[2]};
}

Quat FlightRecording::orientation(int frame, int body) const {
  const float* p = &poses[(static_cast<std::size_t>(frame) * bodies.size() + body) * 7];
  return Quat(p[3], p[4], p[5], p[6]).normalized();
}

Vec3 FlightRecording::point(int frame, const BodyPoint& bp) const {
  return position(frame, bp.body) + orientation(frame, bp.body) * bp.local;
}

Vec3 FlightRecording::membrane_vertex(int frame, int m, int k) const {
  const float* v =
      &membranes[(static_cast<std::size_t>(frame) * membrane_owner.size() + m) * 9 + 3 * k];
  return {v[0], v[1], v[2]};
}

Vec3 FlightRecording::tail_vertex(int frame, int k) const {
  const float* v = &tail[static_cast<std::size_t>(frame) * 9 + 3 * k];
  return {v[0], v[1], v[2]};
}

Attitude attitude_of(const Quat& q) {
  const Mat3 R = q.toRotationMatrix();
  const Vec3 f = R.col(0), l = R.col(1), u = R.col(2);
  Attitude a;
  a.pitch = std::asin(std::clamp(f.z(), -1.0, 1.0));
  a.yaw = std::atan2(f.y(), f.x());
  a.roll = std::atan2(l.z(), u.z());
  return a;
}

std::string encode_recording(const FlightRecording& r) {
  Sizes s;
  const std::string meta = recording_metadata(r).dump();
  s.metadata_bytes = static_cast<std::uint32_t>(meta.size());
  s.frames = static_cast<std::uint32_t>(r.frame_count());
  s.bodies = static_cast<std::uint32_t>(r.body_count());
  s.membranes = static_cast<std::uint32_t>(r.membrane_count());
  s.dofs = static_cast<std::uint32_t>(r.dof_count());
  s.tail_vertices = r.has_tail ? 3 : 0;

  std::string out;
  out.reserve(s.file_bytes());
  out.append(kMagic, sizeof(kMagic));
  put(out, kVersion);
  put(out, s.metadata_bytes);
  put(out, s.frames);
  put(out, s.bodies);
  put(out, s.membranes);
  put(out, s.dofs);
  put(out, s.tail_vertices);
  put(out, std::uint32_t{0});
  out += meta;
  for (std::size_t f = 0; f < s.frames; ++f) {
    put(out, r.time[f]);
    put_array(out, &r.com[3 * f], 3);
    put_array(out, &r.com_velocity[3 * f], 3);
    put_array(out, &r.poses[f * 7 * s.bodies], 7 * s.bodies);
    put_array(out, r.membranes.data() + f * 9 * s.membranes, 9 * s.membranes);
    put_array(out, r.tail.data() + f * 3 * s.tail_vertices, 3 * s.tail_vertices);
    put_array(out, r.dof_angles.data() + f * s.dofs, s.dofs);
    put_array(out, r.dof_torques.data() + f * s.dofs, s.dofs);
    put_array(out, &r.aero_forces[f * 3 * s.bodies], 3 * s.bodies);
  }
  put(out, fnv1a(out.data(), out.size()));
  return out;
}

FlightRecording decode_recording(const std::string& in, const std::string& source) {
  auto fail = [&](const std::string& why) -> FlightRecording {
    throw InputError(source + ": " + why);
  };
  if (const std::size_t first = in.find_first_not_of(" \t\r\n");
      first != std::string::npos && in[first] == '{') {
    return fail(
        "is a JSON file (a genome?), not a flight recording: flyer simulate GENOME --out "
        "FLIGHT.rec records one");
  }
  if (in.size() < kHeaderBytes + kChecksumBytes) {
    return fail("truncated or not a flyer recording (" + std::to_string(in.size()) +
                " bytes, a recording has at least " +
                std::to_string(kHeaderBytes + kChecksumBytes) + ")");
  }
  if (std::memcmp(in.data(), kMagic, sizeof(kMagic)) != 0) {
    return fail("not a flyer recording (expected the magic bytes FLYERREC)");
  }
  std::size_t at = sizeof(kMagic);
  const auto version = get<std::uint32_t>(in, at);
  if (version != kVersion) {
    return fail("recording version " + std::to_string(version) + " is not supported (expected " +
                std::to_string(kVersion) + ")");
  }
  Sizes s;
  s.metadata_bytes = get<std::uint32_t>(in, at);
  s.frames = get<std::uint32_t>(in, at);
  s.bodies = get<std::uint32_t>(in, at);
  s.membranes = get<std::uint32_t>(in, at);
  s.dofs = get<std::uint32_t>(in, at);
  s.tail_vertices = get<std::uint32_t>(in, at);
  at += 4;
  if (s.tail_vertices != 0 && s.tail_vertices != 3)
    return fail("field tail_vertices: expected 0 or 3");
  if (s.bodies == 0 || s.bodies > 10000 || s.membranes > 10000 || s.dofs > 10000) {
    return fail("header sizes are implausible (corrupted header)");
  }
  if (in.size() != s.file_bytes()) {
    return fail((in.size() < s.file_bytes() ? "truncated: " : "unexpected trailing bytes: ") +
                std::string("the header announces ") + std::to_string(s.file_bytes()) +
                " bytes, the file has " + std::to_string(in.size()));
  }
  std::uint64_t stored;
  std::memcpy(&stored, in.data() + in.size() - kChecksumBytes, kChecksumBytes);
  if (fnv1a(in.data(), in.size() - kChecksumBytes) != stored) {
    return fail("checksum mismatch: the file is corrupted");
  }

  FlightRecording r;
  FieldReader fr(source + " (metadata)");
  read_metadata(parse_json(in.substr(at, s.metadata_bytes), source + " (metadata)"), fr, r);
  at += s.metadata_bytes;
  if (r.bodies.size() != s.bodies) fr.problem("bodies", "count does not match the header");
  if (r.membrane_owner.size() != s.membranes) {
    fr.problem("membrane_owners", "count does not match the header");
  }
  if (r.dof_names.size() != s.dofs) fr.problem("dofs", "count does not match the header");
  if (r.has_tail != (s.tail_vertices == 3)) fr.problem("tail", "does not match the header");
  for (int o : r.membrane_owner) {
    if (o < 0 || o >= static_cast<int>(s.bodies))
      fr.problem("membrane_owners", "index out of range");
  }
  for (const BodyPoint* tip : {&r.right_tip, &r.left_tip}) {
    if (tip->body < 0 || tip->body >= static_cast<int>(s.bodies))
      fr.problem("tips", "body out of range");
  }
  fr.throw_if_problems();

  const std::size_t n = s.frames;
  r.time.resize(n);
  r.com.resize(3 * n);
  r.com_velocity.resize(3 * n);
  r.poses.resize(n * 7 * s.bodies);
  r.membranes.resize(n * 9 * s.membranes);
  r.tail.resize(n * 3 * s.tail_vertices);
  r.dof_angles.resize(n * s.dofs);
  r.dof_torques.resize(n * s.dofs);
  r.aero_forces.resize(n * 3 * s.bodies);
  for (std::size_t f = 0; f < n; ++f) {
    r.time[f] = get<double>(in, at);
    get_array(in, at, &r.com[3 * f], 3);
    get_array(in, at, &r.com_velocity[3 * f], 3);
    get_array(in, at, &r.poses[f * 7 * s.bodies], 7 * s.bodies);
    get_array(in, at, r.membranes.data() + f * 9 * s.membranes, 9 * s.membranes);
    get_array(in, at, r.tail.data() + f * 3 * s.tail_vertices, 3 * s.tail_vertices);
    get_array(in, at, r.dof_angles.data() + f * s.dofs, s.dofs);
    get_array(in, at, r.dof_torques.data() + f * s.dofs, s.dofs);
    get_array(in, at, &r.aero_forces[f * 3 * s.bodies], 3 * s.bodies);
  }
  return r;
}

void write_recording_file(const std::filesystem::path& path, const FlightRecording& recording) {
  write_file_atomically(path, encode_recording(recording));
}

FlightRecording read_recording_file(const std::filesystem::path& path) {
  return decode_recording(read_file(path), path.string());
}

}  // namespace flyer
