#include "model/viability.h"

#include <cmath>

#include "core/json_fields.h"
#include "model/geometry.h"

namespace flyer {
namespace {

struct Cylinder {
  Vec3 a, b;
  double radius;
  std::string name;
};

bool share_end_point(const Cylinder& p, const Cylinder& q, double tolerance) {
  for (const Vec3& x : {p.a, p.b}) {
    for (const Vec3& y : {q.a, q.b}) {
      if ((x - y).norm() <= tolerance) return true;
    }
  }
  return false;
}

bool finite(const Vec3& v) {
  return v.allFinite();
}

}  // namespace

std::vector<std::string> viability_problems(const CreatureModel& m) {
  std::vector<std::string> problems;
  const Morphometrics& mm = m.morphometrics;
  bool all_finite = std::isfinite(mm.mass_kg) && std::isfinite(mm.wing_area_m2) &&
                    std::isfinite(mm.half_span_m) && std::isfinite(m.genome.cycle_period) &&
                    m.genome.cycle_period > 0.0;
  for (const BodyModel& b : m.bodies) {
    all_finite = all_finite && std::isfinite(b.mass) && b.mass > 0.0 && finite(b.com);
    for (const Capsule& c : b.capsules) all_finite = all_finite && finite(c.start) && finite(c.end);
  }
  if (!all_finite) {
    problems.push_back("geometry or mass is not finite and positive");
    return problems;
  }
  if (!m.species.mass_kg.contains(mm.mass_kg)) {
    problems.push_back("mass " + format_number(mm.mass_kg) + " kg is outside the species range [" +
                       format_number(m.species.mass_kg.lo) + ", " +
                       format_number(m.species.mass_kg.hi) + "] kg");
  }
  for (std::size_t i = 0; i < m.membranes.size(); ++i) {
    if (!(m.membranes[i].neutral_area > 1e-12)) {
      problems.push_back("membrane of " + m.bodies[m.membranes[i].owner].name + " has zero area");
    }
  }

  // Cylinders of each wing in the creature frame: the wing root, then the segments in order,
  // so that consecutive entries are parent and child.
  const int n = m.segment_count();
  const BodyModel& trunk = m.bodies[0];
  const Cylinder root{trunk.capsules[1].start + trunk.com, trunk.capsules[1].end + trunk.com,
                      trunk.capsules[1].radius, "wing root"};
  auto wing = [&](int first_body) {
    std::vector<Cylinder> out{root};
    for (int i = 0; i < n; ++i) {
      const BodyModel& b = m.bodies[first_body + i];
      out.push_back(
          {b.capsules[0].start + b.com, b.capsules[0].end + b.com, b.capsules[0].radius, b.name});
    }
    return out;
  };
  const std::vector<Cylinder> right = wing(1), left = wing(1 + n);
  const double tol = 1e-9 * std::max(1.0, m.genome.body_length);

  for (int i = 0; i <= n; ++i) {
    for (int j = i + 2; j <= n; ++j) {  // j = i + 1 is i's child.
      const Cylinder &p = right[i], &q = right[j];
      if (share_end_point(p, q, tol)) continue;
      const double d = segment_distance(p.a, p.b, q.a, q.b);
      if (d < p.radius + q.radius) {
        problems.push_back("cylinders " + p.name + " and " + q.name + " intersect (" +
                           format_number(d) + " m apart)");
      }
    }
  }
  for (int i = 1; i <= n; ++i) {
    for (int j = 1; j <= n; ++j) {
      const Cylinder &p = right[i], &q = left[j];
      if (share_end_point(p, q, tol)) continue;
      const double d = segment_distance(p.a, p.b, q.a, q.b);
      if (d < p.radius + q.radius) {
        problems.push_back("the wings cross the plane of symmetry (" + p.name + " meets " + q.name +
                           ")");
        i = n + 1;  // One line is enough.
        break;
      }
    }
  }
  return problems;
}

}  // namespace flyer
