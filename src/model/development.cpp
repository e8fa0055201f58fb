#include "model/development.h"

#include <algorithm>
#include <cmath>

#include "model/geometry.h"
#include "model/power_curve.h"
#include "model/viability.h"

namespace flyer {
namespace {

// One cylinder of the right wing at the neutral pose, in the creature frame.
struct WingPart {
  Vec3 start;
  Vec3 end;
  double sense = 1.0;  // Rotation sense about +u that turned the reference direction by psi.
};

Vec3 mirror(const Vec3& v) {
  return {v.x(), -v.y(), v.z()};
}

// The wing root (index 0) and the right wing's segments (1..n), SPEC section 4.
std::vector<WingPart> right_wing(const Genome& g) {
  std::vector<WingPart> parts;
  const Vec3 root_start(g.root_forward, 0.0, g.root_height);
  parts.push_back({root_start, root_start - g.root_length * Vec3::UnitX(), 1.0});
  for (const SegmentGene& s : g.segments) {
    const WingPart& p = parts.back();
    const Vec3 p_dir = (p.end - p.start).normalized();
    WingPart part;
    part.start = s.ap == 0 ? p.start : p.end;
    const Vec3 ref = s.ap == 0 ? p_dir : Vec3(-p_dir);
    const Vec3 plus = rotate_about_up(ref, s.psi);
    const Vec3 minus = rotate_about_up(ref, -s.psi);
    // Outward for the right wing is -l; an exact tie turns toward the rear (-f).
    bool use_plus = plus.y() < minus.y();
    if (plus.y() == minus.y()) use_plus = plus.x() < minus.x();
    part.sense = use_plus ? 1.0 : -1.0;
    part.end = part.start + s.length * (use_plus ? plus : minus);
    parts.push_back(part);
  }
  return parts;
}

std::vector<std::array<Vec3, 3>> subdivide(const std::array<Vec3, 3>& t) {
  const Vec3 ab = 0.5 * (t[0] + t[1]), bc = 0.5 * (t[1] + t[2]), ca = 0.5 * (t[2] + t[0]);
  return {{t[0], ab, ca}, {ab, t[1], bc}, {ca, bc, t[2]}, {ab, bc, ca}};
}

}  // namespace

std::vector<PatchShape> triangle_patches(int count) {
  std::vector<std::array<Vec3, 3>> tris = {{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}};
  while (static_cast<int>(tris.size()) < count) {
    std::vector<std::array<Vec3, 3>> next;
    for (const auto& t : tris) {
      for (const auto& s : subdivide(t)) next.push_back(s);
    }
    tris = std::move(next);
  }
  std::vector<PatchShape> out;
  for (const auto& t : tris) {
    const Vec3 c = (t[0] + t[1] + t[2]) / 3.0;
    out.push_back({{c.x(), c.y(), c.z()}, 1.0 / static_cast<double>(tris.size())});
  }
  return out;
}

CreatureModel develop(const Genome& genome, const Species& species) {
  CreatureModel m;
  m.genome = genome;
  m.species = species;
  const int n = static_cast<int>(genome.segments.size());
  const double L = genome.body_length;
  const double R = genome.body_radius();
  const double r = species.segment_radius_m;
  const std::vector<WingPart> right = right_wing(genome);

  // Body 0: the central body with the wing root fused to it (its mass counts once).
  {
    BodyModel body;
    body.name = "body";
    const Capsule trunk{Vec3(-0.5 * L, 0, 0), Vec3(0.5 * L, 0, 0), R};
    const Capsule root{right[0].start, right[0].end, r};
    const double m_trunk = capsule_mass(R, L);
    const double m_root = capsule_mass(r, genome.root_length);
    body.mass = m_trunk + m_root;
    body.com = (m_root * 0.5 * (root.start + root.end)) / body.mass;
    for (Capsule c : {trunk, root}) {
      c.start -= body.com;
      c.end -= body.com;
      body.capsules.push_back(c);
    }
    m.bodies.push_back(body);
  }
  // Segment bodies, right wing then its mirror image.
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < n; ++i) {
      const WingPart& p = right[i + 1];
      BodyModel b;
      b.side = side == 0 ? Side::kRight : Side::kLeft;
      b.segment = i;
      b.name = (side == 0 ? "R" : "L") + std::to_string(i + 1);
      const Vec3 start = side == 0 ? p.start : mirror(p.start);
      const Vec3 end = side == 0 ? p.end : mirror(p.end);
      b.mass = capsule_mass(r, genome.segments[i].length);
      b.com = 0.5 * (start + end);
      b.capsules.push_back({start - b.com, end - b.com, r});
      m.bodies.push_back(b);
    }
  }
  auto body_of = [n](int side, int part) {  // part 0 = wing root, i + 1 = segment i
    return part == 0 ? 0 : 1 + side * n + (part - 1);
  };
  auto point = [&](int side, const Vec3& p) { return side == 0 ? p : mirror(p); };
  auto local = [&](int body, const Vec3& p) { return BodyPoint{body, p - m.bodies[body].com}; };

  // Joints, degrees of freedom and membranes.
  const double range = species.joint_range_rad;
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < n; ++i) {
      const SegmentGene& gene = genome.segments[i];
      const int parent_part = i;  // The wing root is part 0, segment k is part k + 1.
      const WingPart& P = right[parent_part];
      const WingPart& S = right[i + 1];
      const Vec3 p_start = point(side, P.start), p_end = point(side, P.end);
      const Vec3 s_start = point(side, S.start), s_end = point(side, S.end);
      JointModel j;
      j.parent = body_of(side, parent_part);
      j.child = body_of(side, i + 1);
      j.type = gene.joint;
      j.anchor = s_start;
      const Vec3 p_dir = (p_end - p_start).normalized();
      const Vec3 arm = s_end - s_start;
      j.dihedral_axis = p_dir.cross(arm).z() >= 0.0 ? p_dir : Vec3(-p_dir);
      // Mirroring reverses the sense of rotation about +u.
      j.sweep_axis = (side == 0 ? S.sense : -S.sense) * Vec3::UnitZ();
      const int joint_index = static_cast<int>(m.joints.size());
      const std::string name = m.bodies[j.child].name;
      if (gene.has_dihedral()) {
        j.dihedral_dof = static_cast<int>(m.dofs.size());
        m.dofs.push_back({joint_index,
                          DofKind::kDihedral,
                          Controller(gene.dihedral),
                          {-range, range},
                          name + ".dihedral"});
      }
      if (gene.has_sweep()) {
        // Ours: the sweep keeps the angle between parent and segment in [10, 90] degrees.
        const Range a{deg_to_rad(species.sweep_angle_deg.lo),
                      deg_to_rad(species.sweep_angle_deg.hi)};
        const Range lim{std::max(-range, a.lo - gene.psi), std::min(range, a.hi - gene.psi)};
        j.sweep_dof = static_cast<int>(m.dofs.size());
        m.dofs.push_back(
            {joint_index, DofKind::kSweep, Controller(gene.sweep), lim, name + ".sweep"});
      }
      m.joints.push_back(j);

      MembraneModel mem;
      mem.owner = j.child;
      mem.vertices = {local(j.parent, p_start), local(j.parent, p_end), local(j.child, s_end)};
      const Vec3 normal = (p_end - p_start).cross(s_end - p_start);
      if (normal.z() < 0.0) std::swap(mem.vertices[1], mem.vertices[2]);
      mem.neutral_area = triangle_area(p_start, p_end, s_end);
      m.membranes.push_back(mem);
    }
  }

  // Tail fan: apex at the body's rear end point, opening backward, horizontal.
  const double spread = deg_to_rad(species.tail_spread_deg);
  if (genome.tail_radius > 0.0) {
    m.tail.present = true;
    const Vec3 apex(-0.5 * L, 0.0, 0.0);
    const double tr = genome.tail_radius;
    const Vec3 left = apex + tr * Vec3(-std::cos(0.5 * spread), std::sin(0.5 * spread), 0.0);
    const Vec3 right_end = apex + tr * Vec3(-std::cos(0.5 * spread), -std::sin(0.5 * spread), 0.0);
    // (right - apex) x (left - apex) points up.
    m.tail.vertices = {apex - m.bodies[0].com, right_end - m.bodies[0].com, left - m.bodies[0].com};
    m.tail.area = 0.5 * tr * tr * spread;
    const double chord = (left - right_end).norm();
    m.tail.aspect_ratio = chord * chord / m.tail.area;
  }
  m.patches = triangle_patches(species.patches_per_membrane);

  // Morphometrics at the neutral pose.
  Morphometrics& mm = m.morphometrics;
  for (const BodyModel& b : m.bodies) mm.mass_kg += b.mass;
  for (const MembraneModel& mem : m.membranes) mm.wing_area_m2 += mem.neutral_area;
  int tip = 1;
  for (int i = 1; i <= n; ++i) {
    const double reach = -right[i].end.y();
    if (reach > mm.half_span_m) {
      mm.half_span_m = reach;
      tip = i;
    }
  }
  m.right_tip = local(body_of(0, tip), right[tip].end);
  m.left_tip = local(body_of(1, tip), mirror(right[tip].end));
  mm.aspect_ratio = 4.0 * mm.half_span_m * mm.half_span_m / mm.wing_area_m2;
  mm.wing_loading_kg_m2 = mm.mass_kg / mm.wing_area_m2;
  mm.body_frontal_area_m2 = kPi * R * R;
  mm.v_mp_m_s = minimum_power_speed(mm.mass_kg, mm.half_span_m, mm.body_frontal_area_m2);
  mm.v_mc_m_s = maximum_range_speed(mm.mass_kg, mm.half_span_m, mm.body_frontal_area_m2);
  mm.frequency_hz = 1.0 / genome.cycle_period;
  const Range w = species.wing_loading_g_cm2;
  mm.start_altitude_m =
      genome.launch == Launch::kFixed
          ? species.start_height_m
          : 2.0 * species.start_height_m / (w.lo + w.hi) * mm.wing_loading_g_cm2();

  m.wing_curves = LiftDragCurves(mm.aspect_ratio);
  m.tail_curves = LiftDragCurves(m.tail.present ? m.tail.aspect_ratio : 1.0);
  m.motor_max_torque = species.motor_max_torque_mgb * mm.mass_kg * kGravity * mm.half_span_m;

  m.problems = viability_problems(m);
  m.viable = m.problems.empty();
  return m;
}

}  // namespace flyer
