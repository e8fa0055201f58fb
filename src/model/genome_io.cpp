#include "model/genome_io.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/controller.h"

namespace flyer {

const char* joint_type_name(JointType type) {
  return enum_name(kJointTypeNames, type);
}

namespace {

std::string range_text(Range r) {
  return "[" + format_number(r.lo) + ", " + format_number(r.hi) + "]";
}

class RangeChecker {
 public:
  RangeChecker(std::string source, std::vector<std::string>& out)
      : source_(std::move(source)), out_(out) {}

  void problem(const std::string& path, const std::string& what) {
    out_.push_back(source_ + ": field " + path + ": " + what);
  }
  void check(const std::string& path, double x, Range r, const char* unit = "") {
    if (!std::isfinite(x)) {
      problem(path, "expected a finite number, got " + format_number(x));
    } else if (!r.contains(x)) {
      problem(path, format_number(x) + " is out of range " + range_text(r) + unit);
    }
  }

 private:
  std::string source_;
  std::vector<std::string>& out_;
};

void check_controller(RangeChecker& c, const std::string& path, const ControlPoints& points,
                      const Species& species) {
  const int n = static_cast<int>(points.size());
  if (n < species.min_control_points || n > species.max_control_points) {
    c.problem(path, std::to_string(n) + " control points, expected " +
                        std::to_string(species.min_control_points) + " to " +
                        std::to_string(species.max_control_points));
  }
  for (int i = 0; i < n; ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    c.check(p + ".u", points[i].u, {-1.0, 1.0});
    const double ph = points[i].phase;
    if (!std::isfinite(ph) || ph < 0.0 || ph >= 1.0) {
      c.problem(p + ".phase", format_number(ph) + " is out of range [0, 1)");
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double d = phase_distance(points[i].phase, points[j].phase);
      if (d < kMinPhaseSpacing - kPhaseTolerance) {
        c.problem(path, "control points " + std::to_string(i) + " and " + std::to_string(j) +
                            " are " + format_number(d) +
                            " of the cycle apart (expected at least 0.1, measured around the "
                            "cycle)");
      }
    }
  }
}

}  // namespace

std::vector<std::string> genome_problems(const Genome& g, const Species& species,
                                         const std::string& source) {
  std::vector<std::string> out;
  RangeChecker c(source, out);
  if (g.species.empty()) c.problem("species", "missing (required)");
  const double L = g.body_length;
  c.check("body.length", L, species.body_length_m, " m");
  c.check("body.radius_ratio", g.body_radius_ratio, species.body_radius_ratio);
  const double R = g.body_radius();
  auto scaled = [](Range r, double k) { return Range{r.lo * k, r.hi * k}; };
  // Ranges relative to L and R mean nothing when L or R is itself broken (reported above).
  if (std::isfinite(L) && std::isfinite(R)) {
    c.check("wing_root.length", g.root_length, scaled(species.wing_root_length_ratio, L), " m");
    c.check("wing_root.height", g.root_height, scaled(species.wing_root_height_ratio, R), " m");
    c.check("wing_root.forward", g.root_forward, scaled(species.wing_root_forward_ratio, L), " m");
    c.check("tail.radius", g.tail_radius, scaled(species.tail_radius_ratio, L), " m");
  }
  c.check("cycle_period", g.cycle_period, species.cycle_period_s(), " s");
  c.check("mutation_rate", g.mutation_rate, {0.0, 1.0});
  const int n = static_cast<int>(g.segments.size());
  if (n < species.min_segments || n > species.max_segments) {
    c.problem("segments", std::to_string(n) + " segments, expected " +
                              std::to_string(species.min_segments) + " to " +
                              std::to_string(species.max_segments));
  }
  for (int i = 0; i < n; ++i) {
    const SegmentGene& s = g.segments[i];
    const std::string p = "segments[" + std::to_string(i) + "]";
    c.check(p + ".length", s.length, species.segment_length_m, " m");
    if (s.ap != 0 && s.ap != 1) c.problem(p + ".ap", std::to_string(s.ap) + " is not 0 or 1");
    c.check(p + ".psi", s.psi, species.psi_rad, " rad");
    if (s.has_dihedral()) {
      check_controller(c, p + ".dihedral", s.dihedral, species);
    } else if (!s.dihedral.empty()) {
      c.problem(p + ".dihedral", std::string("a ") + joint_type_name(s.joint) +
                                     " joint has no dihedral degree of freedom");
    }
    if (s.has_sweep()) {
      check_controller(c, p + ".sweep", s.sweep, species);
    } else if (!s.sweep.empty()) {
      c.problem(p + ".sweep", std::string("a ") + joint_type_name(s.joint) +
                                  " joint has no sweep degree of freedom");
    }
  }
  return out;
}

namespace {

// Reads the structure of a genome (types and presence); ranges are left to genome_problems.
Genome read_structure(const Json& doc, FieldReader& r) {
  Genome g;
  if (!doc.is_object()) {
    r.problem("(top level)", "expected a JSON object");
    return g;
  }
  r.expect_format(doc, "flyer-genome", 1);
  // A foreign file: its other fields mean nothing to us.
  if (!r.ok()) r.throw_if_problems();

  r.reject_unknown(doc, "",
                   {"format", "version", "name", "species", "launch", "body", "wing_root", "tail",
                    "cycle_period", "mutation_rate", "segments", "meta"});
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  auto num = [&](const Json& obj, const std::string& path, const char* key) {
    return r.number(obj, path, key).value_or(kNaN);
  };
  if (doc.contains("name")) g.name = r.string(doc, "", "name").value_or("");
  g.species = r.string(doc, "", "species").value_or("");
  if (doc.contains("launch")) {
    if (auto l = r.choice(doc, "", "launch", kLaunchNames)) g.launch = *l;
  }
  if (const Json* body = r.object(doc, "", "body")) {
    g.body_length = num(*body, "body", "length");
    g.body_radius_ratio = num(*body, "body", "radius_ratio");
    r.reject_unknown(*body, "body", {"length", "radius_ratio"});
  }
  if (const Json* root = r.object(doc, "", "wing_root")) {
    g.root_length = num(*root, "wing_root", "length");
    g.root_height = num(*root, "wing_root", "height");
    g.root_forward = num(*root, "wing_root", "forward");
    r.reject_unknown(*root, "wing_root", {"length", "height", "forward"});
  }
  if (const Json* tail = r.object(doc, "", "tail")) {
    g.tail_radius = num(*tail, "tail", "radius");
    r.reject_unknown(*tail, "tail", {"radius"});
  }
  g.cycle_period = num(doc, "", "cycle_period");
  g.mutation_rate = num(doc, "", "mutation_rate");
  if (doc.contains("meta") && !doc["meta"].is_object()) {
    r.problem("meta", "expected an object");
  }

  const Json* segs = r.member(doc, "", "segments");
  if (segs != nullptr && !segs->is_array()) {
    r.problem("segments", "expected an array of segment objects");
    segs = nullptr;
  }
  if (segs == nullptr) return g;
  for (std::size_t i = 0; i < segs->size(); ++i) {
    const Json& js = (*segs)[i];
    const std::string p = "segments[" + std::to_string(i) + "]";
    SegmentGene s;
    if (!js.is_object()) {
      r.problem(p, "expected an object");
      g.segments.push_back(s);
      continue;
    }
    s.length = num(js, p, "length");
    s.ap = static_cast<int>(r.integer(js, p, "ap").value_or(0));
    s.psi = num(js, p, "psi");
    const auto joint = r.choice(js, p, "joint", kJointTypeNames);
    if (joint) s.joint = *joint;
    auto controller = [&](const char* key, ControlPoints& out) {
      const std::string cp = p + "." + key;
      if (!js.contains(key)) {
        const bool needed = joint && ((std::string(key) == "dihedral" && s.has_dihedral()) ||
                                      (std::string(key) == "sweep" && s.has_sweep()));
        if (needed) {
          r.problem(cp, std::string("missing: a ") + joint_type_name(s.joint) + " joint needs a " +
                            key + " controller");
        }
        return;
      }
      const Json& arr = js[key];
      if (!arr.is_array()) {
        r.problem(cp, "expected an array of {\"u\", \"phase\"} points");
        return;
      }
      for (std::size_t k = 0; k < arr.size(); ++k) {
        const std::string kp = cp + "[" + std::to_string(k) + "]";
        ControlPoint pt;
        pt.u = num(arr[k], kp, "u");
        pt.phase = num(arr[k], kp, "phase");
        r.reject_unknown(arr[k], kp, {"u", "phase"});
        out.push_back(pt);
      }
    };
    controller("dihedral", s.dihedral);
    controller("sweep", s.sweep);
    r.reject_unknown(js, p, {"length", "ap", "psi", "joint", "dihedral", "sweep"});
    g.segments.push_back(s);
  }
  return g;
}

Genome finish(const Genome& g, FieldReader& r, const Species& species) {
  // Range problems of fields already reported (missing, wrong type) would only repeat them.
  std::set<std::string> reported;
  for (const auto& line : r.problems()) {
    const auto at = line.find(": field ");
    const auto end = line.find(": ", at + 8);
    if (at != std::string::npos && end != std::string::npos) {
      reported.insert(line.substr(at + 8, end - at - 8));
    }
  }
  for (const auto& line : genome_problems(g, species, r.source())) {
    bool repeat = false;
    for (const auto& path : reported) {
      if (line.find(": field " + path) != std::string::npos) repeat = true;
    }
    if (!repeat) r.add_line(line);
  }
  r.throw_if_problems();
  return g;
}

}  // namespace

Genome parse_genome(const std::string& text, const std::string& source, const Species& species) {
  FieldReader r(source);
  const Genome g = read_structure(parse_json(text, source), r);
  return finish(g, r, species);
}

Genome parse_genome(const std::string& text, const std::string& source) {
  FieldReader r(source);
  const Genome g = read_structure(parse_json(text, source), r);
  // Without a known species there are no ranges to check against: report what is wrong so far.
  if (g.species.empty()) r.throw_if_problems();
  Species species;
  try {
    species = load_species(g.species);
  } catch (const InputError& e) {
    r.problem("species", e.what());
    r.throw_if_problems();
  }
  return finish(g, r, species);
}

Genome read_genome_file(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(path.string() + ": empty file, expected a flyer-genome JSON document");
  }
  return parse_genome(text, path.string());
}

Json genome_to_json(const Genome& g, const Json& meta) {
  Json doc;
  doc["format"] = "flyer-genome";
  doc["version"] = 1;
  if (!g.name.empty()) doc["name"] = g.name;
  doc["species"] = g.species;
  // Absent: eq. (14), so a file of an eq. (14) creature reads as every file before it did.
  if (g.launch != Launch::kEq14) doc["launch"] = enum_name(kLaunchNames, g.launch);
  doc["body"] = {{"length", g.body_length}, {"radius_ratio", g.body_radius_ratio}};
  doc["wing_root"] = {
      {"length", g.root_length}, {"height", g.root_height}, {"forward", g.root_forward}};
  doc["tail"] = {{"radius", g.tail_radius}};
  doc["cycle_period"] = g.cycle_period;
  doc["mutation_rate"] = g.mutation_rate;
  Json segs = Json::array();
  for (const SegmentGene& s : g.segments) {
    Json js;
    js["length"] = s.length;
    js["ap"] = s.ap;
    js["psi"] = s.psi;
    js["joint"] = joint_type_name(s.joint);
    auto points = [](const ControlPoints& pts) {
      Json arr = Json::array();
      for (const auto& p : pts) arr.push_back({{"u", p.u}, {"phase", p.phase}});
      return arr;
    };
    if (s.has_dihedral()) js["dihedral"] = points(s.dihedral);
    if (s.has_sweep()) js["sweep"] = points(s.sweep);
    segs.push_back(js);
  }
  doc["segments"] = segs;
  if (!meta.is_null()) doc["meta"] = meta;
  return doc;
}

std::string genome_to_text(const Genome& genome, const Json& meta) {
  return genome_to_json(genome, meta).dump(2) + "\n";
}

void write_genome_file(const std::filesystem::path& path, const Genome& genome, const Json& meta) {
  write_file_atomically(path, genome_to_text(genome, meta));
}

}  // namespace flyer
