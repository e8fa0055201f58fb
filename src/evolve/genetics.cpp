#include "evolve/genetics.h"

#include <algorithm>
#include <cmath>

#include "model/controller.h"
#include "model/development.h"

namespace flyer {
namespace {

Range scaled(Range r, double k) {
  return {r.lo * k, r.hi * k};
}

double perturb(double x, Range r, Random& rng) {
  return r.clamp(x + rng.normal() * kMutationScale * r.width());
}

bool spaced(const ControlPoints& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      if (phase_distance(pts[i].phase, pts[j].phase) < kMinPhaseSpacing) return false;
    }
  }
  return true;
}

// A phase in [0, 1) at least 0.1 from every point; false if 200 tries found none.
bool free_phase(const ControlPoints& pts, Random& rng, double& out) {
  for (int tries = 0; tries < 200; ++tries) {
    const double ph = rng.uniform();
    bool ok = true;
    for (const auto& p : pts) ok = ok && phase_distance(ph, p.phase) >= kMinPhaseSpacing;
    if (ok) {
      out = ph;
      return true;
    }
  }
  return false;
}

double wrap_phase(double ph) {
  ph -= std::floor(ph);
  return ph >= 1.0 ? 0.0 : ph;
}

// Step (4): add or delete a point, then move each point within range keeping the spacing.
void mutate_controller(ControlPoints& pts, const Species& s, Random& rng) {
  const int n = static_cast<int>(pts.size());
  const bool can_add = n<s.max_control_points, can_delete = n> s.min_control_points;
  if (can_add && (!can_delete || rng.chance(0.5))) {
    double ph;
    if (free_phase(pts, rng, ph)) pts.push_back({rng.uniform(-1.0, 1.0), ph});
  } else if (can_delete) {
    pts.erase(pts.begin() + static_cast<long>(rng.below(pts.size())));
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i].u = perturb(pts[i].u, {-1.0, 1.0}, rng);
    const double old = pts[i].phase;
    pts[i].phase = wrap_phase(old + rng.normal() * kMutationScale);
    if (!spaced(pts)) pts[i].phase = old;  // the move would crowd a neighbour: keep it
  }
}

// The node list view of SPEC section 10: node 0 the body (L, R/L, tail, cycle), node 1 the
// wing root (length, height, forward), nodes 2.. the segments.
struct Nodes {
  struct Body {
    double length, ratio, tail, cycle;
  } body;
  struct Root {
    double length, height, forward;
  } root;
  std::vector<SegmentGene> segments;
};

Nodes nodes_of(const Genome& g) {
  return {{g.body_length, g.body_radius_ratio, g.tail_radius, g.cycle_period},
          {g.root_length, g.root_height, g.root_forward},
          g.segments};
}

Genome genome_of(const Nodes& n, const Genome& like) {
  Genome g = like;
  g.body_length = n.body.length;
  g.body_radius_ratio = n.body.ratio;
  g.tail_radius = n.body.tail;
  g.cycle_period = n.body.cycle;
  g.root_length = n.root.length;
  g.root_height = n.root.height;
  g.root_forward = n.root.forward;
  g.segments = n.segments;
  return g;
}

// Node k of a list (0 body, 1 root, 2.. segments) copied from `from` into `to`.
void copy_node(Nodes& to, const Nodes& from, int k_to, int k_from) {
  if (k_to == 0 && k_from == 0) {
    to.body = from.body;
  } else if (k_to == 1 && k_from == 1) {
    to.root = from.root;
  } else if (k_to >= 2 && k_from >= 2) {
    to.segments[k_to - 2] = from.segments[k_from - 2];
  }
}

void set_joint(SegmentGene& seg, JointType type, const Species& s, Random& rng) {
  seg.joint = type;
  if (seg.has_dihedral() && seg.dihedral.empty()) seg.dihedral = random_control_points(s, rng);
  if (seg.has_sweep() && seg.sweep.empty()) seg.sweep = random_control_points(s, rng);
  if (!seg.has_dihedral()) seg.dihedral.clear();
  if (!seg.has_sweep()) seg.sweep.clear();
}

void mend_points(ControlPoints& pts, const Species& s, Random& rng) {
  for (auto& p : pts) {
    p.u = std::clamp(p.u, -1.0, 1.0);
    p.phase = wrap_phase(p.phase);
  }
  // Drop points that crowd an earlier one, then make up the minimum count.
  ControlPoints kept;
  for (const auto& p : pts) {
    bool ok = true;
    for (const auto& k : kept) ok = ok && phase_distance(p.phase, k.phase) >= kMinPhaseSpacing;
    if (ok && static_cast<int>(kept.size()) < s.max_control_points) kept.push_back(p);
  }
  while (static_cast<int>(kept.size()) < s.min_control_points) {
    double ph;
    if (!free_phase(kept, rng, ph)) break;
    kept.push_back({rng.uniform(-1.0, 1.0), ph});
  }
  pts = kept;
}

}  // namespace

ControlPoints random_control_points(const Species& s, Random& rng) {
  const int n = rng.between(s.min_control_points, s.max_control_points);
  ControlPoints pts;
  for (int i = 0; i < n; ++i) {
    double ph;
    if (!free_phase(pts, rng, ph)) break;
    pts.push_back({rng.uniform(-1.0, 1.0), ph});
  }
  return pts;
}

SegmentGene random_segment(const Species& s, Random& rng) {
  SegmentGene seg;
  seg.length = rng.uniform(s.segment_length_m.lo, s.segment_length_m.hi);
  seg.ap = static_cast<int>(rng.below(2));
  seg.psi = rng.uniform(s.psi_rad.lo, s.psi_rad.hi);
  seg.dihedral.clear();
  seg.sweep.clear();
  const JointType types[] = {JointType::kDihedral, JointType::kSweep, JointType::kBoth};
  set_joint(seg, types[rng.below(3)], s, rng);
  return seg;
}

Genome random_genome(const Species& s, Random& rng) {
  Genome g;
  g.species = genome_species_reference(s);
  g.body_length = rng.uniform(s.body_length_m.lo, s.body_length_m.hi);
  g.body_radius_ratio = rng.uniform(s.body_radius_ratio.lo, s.body_radius_ratio.hi);
  const double L = g.body_length, R = g.body_radius();
  g.root_length = L * rng.uniform(s.wing_root_length_ratio.lo, s.wing_root_length_ratio.hi);
  g.root_height = R * rng.uniform(s.wing_root_height_ratio.lo, s.wing_root_height_ratio.hi);
  g.root_forward = L * rng.uniform(s.wing_root_forward_ratio.lo, s.wing_root_forward_ratio.hi);
  g.tail_radius = L * rng.uniform(s.tail_radius_ratio.lo, s.tail_radius_ratio.hi);
  const Range period = s.cycle_period_s();
  g.cycle_period = rng.uniform(period.lo, period.hi);
  g.mutation_rate = 0.5;
  const int n = rng.between(s.min_segments, s.max_segments);
  for (int i = 0; i < n; ++i) g.segments.push_back(random_segment(s, rng));
  repair(g, s, rng);
  return g;
}

bool is_viable(const Genome& genome, const Species& species) {
  return develop(genome, species).viable;
}

Genome random_viable_genome(const Species& s, Random& rng) {
  for (;;) {
    Genome g = random_genome(s, rng);
    if (is_viable(g, s)) return g;
  }
}

void repair(Genome& g, const Species& s, Random& rng) {
  g.body_length = s.body_length_m.clamp(g.body_length);
  g.body_radius_ratio = s.body_radius_ratio.clamp(g.body_radius_ratio);
  const double L = g.body_length, R = g.body_radius();
  g.root_length = scaled(s.wing_root_length_ratio, L).clamp(g.root_length);
  g.root_height = scaled(s.wing_root_height_ratio, R).clamp(g.root_height);
  g.root_forward = scaled(s.wing_root_forward_ratio, L).clamp(g.root_forward);
  g.tail_radius = scaled(s.tail_radius_ratio, L).clamp(g.tail_radius);
  g.cycle_period = s.cycle_period_s().clamp(g.cycle_period);
  g.mutation_rate = std::clamp(g.mutation_rate, 0.0, 1.0);
  while (static_cast<int>(g.segments.size()) > s.max_segments) g.segments.pop_back();
  while (static_cast<int>(g.segments.size()) < s.min_segments) {
    g.segments.push_back(random_segment(s, rng));
  }
  for (SegmentGene& seg : g.segments) {
    seg.length = s.segment_length_m.clamp(seg.length);
    seg.psi = s.psi_rad.clamp(seg.psi);
    seg.ap = seg.ap == 0 ? 0 : 1;
    set_joint(seg, seg.joint, s, rng);
    if (seg.has_dihedral()) mend_points(seg.dihedral, s, rng);
    if (seg.has_sweep()) mend_points(seg.sweep, s, rng);
  }
  if (!has_oscillating_pair(g)) {
    // Give one degree of freedom two points half a cycle apart with different u.
    SegmentGene& seg = g.segments[rng.below(g.segments.size())];
    ControlPoints& pts = seg.has_dihedral() ? seg.dihedral : seg.sweep;
    const double ph = rng.uniform(0.0, 0.5);
    const double u = rng.uniform(0.05, 1.0);
    pts = {{u, ph}, {-u, ph + 0.5}};
  }
}

void mutate(Genome& g, const Species& s, Random& rng) {
  const double p = g.mutation_rate;
  const double L = g.body_length;
  // (1) The unique parameters: one of cycle, wing-root placement, tail and body.
  if (rng.chance(p)) {
    const double R = g.body_radius();
    switch (rng.below(7)) {
      case 0:
        g.cycle_period = perturb(g.cycle_period, s.cycle_period_s(), rng);
        break;
      case 1:
        g.root_length = perturb(g.root_length, scaled(s.wing_root_length_ratio, L), rng);
        break;
      case 2:
        g.root_height = perturb(g.root_height, scaled(s.wing_root_height_ratio, R), rng);
        break;
      case 3:
        g.root_forward = perturb(g.root_forward, scaled(s.wing_root_forward_ratio, L), rng);
        break;
      case 4:
        g.tail_radius = perturb(g.tail_radius, scaled(s.tail_radius_ratio, L), rng);
        break;
      case 5:
        g.body_length = perturb(g.body_length, s.body_length_m, rng);
        break;
      default:
        g.body_radius_ratio = perturb(g.body_radius_ratio, s.body_radius_ratio, rng);
        break;
    }
  }
  // (2) Add or delete a segment node (never the body or the wing root).
  if (rng.chance(p)) {
    const int n = static_cast<int>(g.segments.size());
    const bool can_add = n<s.max_segments, can_delete = n> s.min_segments;
    if (can_add && (!can_delete || rng.chance(0.5))) {
      const auto at = static_cast<long>(rng.below(static_cast<std::uint64_t>(n + 1)));
      g.segments.insert(g.segments.begin() + at, random_segment(s, rng));
    } else if (can_delete) {
      g.segments.erase(g.segments.begin() + static_cast<long>(rng.below(g.segments.size())));
    }
  }
  // (3) A node's parameters within range, and its joint type.
  bool joint_changed = false;
  SegmentGene& node = g.segments[rng.below(g.segments.size())];
  if (rng.chance(p)) {
    node.length = perturb(node.length, s.segment_length_m, rng);
    if (rng.chance(1.0 / 3.0)) {
      const JointType types[] = {JointType::kDihedral, JointType::kSweep, JointType::kBoth};
      JointType t;
      do {
        t = types[rng.below(3)];
      } while (t == node.joint);
      set_joint(node, t, s, rng);
      joint_changed = true;
    }
  }
  // (4) Its controllers: add or delete a point, then move the points.
  if (rng.chance(p) || joint_changed) {
    ControlPoints& pts = node.joint == JointType::kBoth
                             ? (rng.chance(0.5) ? node.dihedral : node.sweep)
                         : node.has_dihedral() ? node.dihedral
                                               : node.sweep;
    mutate_controller(pts, s, rng);
  }
  // (5) The connection parameters: where the node attaches (ap) and psi.
  if (rng.chance(p)) {
    SegmentGene& c = g.segments[rng.below(g.segments.size())];
    if (rng.chance(0.5)) {
      c.ap = 1 - c.ap;
    } else {
      c.psi = perturb(c.psi, s.psi_rad, rng);
    }
  }
  repair(g, s, rng);
}

Genome crossover(const Genome& a, const Genome& b, const Species& s, Random& rng) {
  Nodes child = nodes_of(a);
  const Nodes other = nodes_of(b);
  const int m = static_cast<int>(std::min(a.segments.size(), b.segments.size())) + 2;
  const int i = static_cast<int>(rng.below(static_cast<std::uint64_t>(m)));
  const int j = rng.between(i + 1, m);
  for (int k = i; k < j; ++k) copy_node(child, other, k, k);
  Genome g = genome_of(child, a);
  g.mutation_rate = 0.5 * (a.mutation_rate + b.mutation_rate);
  repair(g, s, rng);
  return g;
}

Genome graft(const Genome& a, const Genome& b, const Species& s, Random& rng) {
  const Nodes na = nodes_of(a), nb = nodes_of(b);
  const int la = static_cast<int>(a.segments.size()) + 2,
            lb = static_cast<int>(b.segments.size()) + 2;
  for (int tries = 0; tries < 32; ++tries) {
    // Keep a's nodes [0, cut_a), then b's from cut_b on, node kinds in place: a cut after the
    // body takes b's wing root too, a cut after the wing root takes b's segments only.
    const int cut_a = rng.between(1, la - 1);
    const int cut_b = cut_a == 1 ? 1 : rng.between(2, lb - 1);
    Nodes child = na;
    child.segments.clear();
    if (cut_a == 1) child.root = nb.root;
    for (int k = 2; k < cut_a; ++k) child.segments.push_back(na.segments[k - 2]);
    for (int k = std::max(cut_b, 2); k < lb; ++k) child.segments.push_back(nb.segments[k - 2]);
    const int n = static_cast<int>(child.segments.size());
    if (n < s.min_segments || n > s.max_segments) continue;
    Genome g = genome_of(child, a);
    g.mutation_rate = 0.5 * (a.mutation_rate + b.mutation_rate);
    repair(g, s, rng);
    return g;
  }
  return crossover(a, b, s, rng);
}

}  // namespace flyer
