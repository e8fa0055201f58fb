#include <gtest/gtest.h>

#include <cmath>

#include "model/development.h"
#include "model/genome_io.h"
#include "model/geometry.h"
#include "test_helpers.h"

namespace flyer {
namespace {

// A genome whose geometry is worked out by hand below: four segments mixing ap = 0 and 1.
Genome hand_genome() {
  Genome g;
  g.species = "medium";
  g.body_length = 0.4;
  g.body_radius_ratio = 0.15;
  g.root_length = 0.2;
  g.root_height = 0.05;
  g.root_forward = 0.02;
  g.tail_radius = 0.15;
  g.cycle_period = 0.4;
  auto seg = [](double len, int ap, double psi) {
    SegmentGene s;
    s.length = len;
    s.ap = ap;
    s.psi = psi;
    s.joint = JointType::kDihedral;
    s.dihedral = {{0.5, 0.0}, {-0.5, 0.5}};
    return s;
  };
  g.segments = {seg(0.3, 1, 1.2), seg(0.25, 0, 0.3), seg(0.2, 1, 1.4), seg(0.15, 0, 0.5)};
  return g;
}

Vec3 along(double angle, double len) {
  return len * Vec3(std::cos(angle), std::sin(angle), 0);
}

TEST(Development, MorphometricsMatchHandComputation) {
  const Species medium = load_species("medium");
  const CreatureModel m = develop(hand_genome(), medium);
  ASSERT_TRUE(m.viable) << (m.problems.empty() ? "" : m.problems[0]);

  // Directions (angle from +f toward +l) chosen by hand with the "farther outward" rule:
  //  s0: ap 1 from the root's end, reference +f, -1.2 (outward) rather than +1.2.
  //  s1: ap 0 from s0's start, reference -1.2, -1.5 rather than -0.9.
  //  s2: ap 1 from s1's end, reference -1.5 + pi, +1.4 -> 3.0416 (l = +0.0998) beats 0.2416.
  //  s3: ap 0 from s2's start, reference 3.0416, +0.5 -> 3.5416 (l = -0.389) beats 2.5416.
  const Vec3 root_start(0.02, 0, 0.05), root_end(-0.18, 0, 0.05);
  const double t0 = -1.2, t1 = -1.5, t2 = -1.5 + kPi + 1.4, t3 = t2 + 0.5;
  const Vec3 s0a = root_end, s0b = s0a + along(t0, 0.3);
  const Vec3 s1a = s0a, s1b = s1a + along(t1, 0.25);
  const Vec3 s2a = s1b, s2b = s2a + along(t2, 0.2);
  const Vec3 s3a = s2a, s3b = s3a + along(t3, 0.15);
  const Vec3 ends[] = {s0b, s1b, s2b, s3b};
  for (int i = 0; i < 4; ++i) {
    const BodyModel& b = m.bodies[1 + i];
    EXPECT_NEAR((b.capsules[0].end + b.com - ends[i]).norm(), 0.0, 1e-12) << "segment " << i;
    // The left wing is the mirror image.
    const BodyModel& l = m.bodies[5 + i];
    const Vec3 mirrored(ends[i].x(), -ends[i].y(), ends[i].z());
    EXPECT_NEAR((l.capsules[0].end + l.com - mirrored).norm(), 0.0, 1e-12) << "segment " << i;
  }

  const double rho = 300.0, R = 0.06, r = 0.01;
  auto cap = [&](double radius, double len) {
    return rho * (kPi * radius * radius * len + 4.0 / 3.0 * kPi * radius * radius * radius);
  };
  const double mass =
      cap(R, 0.4) + cap(r, 0.2) + 2 * (cap(r, 0.3) + cap(r, 0.25) + cap(r, 0.2) + cap(r, 0.15));
  auto tri = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  };
  const double area = 2 * (tri(root_start, root_end, s0b) + tri(s0a, s0b, s1b) +
                           tri(s1a, s1b, s2b) + tri(s2a, s2b, s3b));
  double b = 0.0;
  for (const Vec3& e : ends) b = std::max(b, -e.y());
  const Morphometrics& mm = m.morphometrics;
  EXPECT_NEAR(mm.mass_kg, mass, 1e-9);
  EXPECT_NEAR(mm.wing_area_m2, area, 1e-9);
  EXPECT_NEAR(mm.half_span_m, b, 1e-9);
  EXPECT_NEAR(mm.aspect_ratio, 4 * b * b / area, 1e-9);
  EXPECT_NEAR(mm.wing_loading_kg_m2, mass / area, 1e-9);
  EXPECT_NEAR(mm.wing_loading_g_cm2(), mass / area / 10.0, 1e-9);
  EXPECT_NEAR(mm.body_frontal_area_m2, kPi * R * R, 1e-12);
  EXPECT_NEAR(mm.frequency_hz, 2.5, 1e-12);
  EXPECT_NEAR(mm.start_altitude_m, 2 * 10.0 / 1.3 * (mass / area / 10.0), 1e-9);
  EXPECT_NEAR(m.tail.area, 0.5 * 0.15 * 0.15 * deg_to_rad(22.5), 1e-12);
}

// A creature bred with a fixed launch starts at the species' height, whatever its loading.
TEST(Development, AFixedLaunchStartsAtTheSpeciesHeightAndEq14ScalesWithTheLoading) {
  const Species medium = load_species("medium");
  Genome g = hand_genome();
  const Morphometrics eq14 = develop(g, medium).morphometrics;
  ASSERT_GT(std::abs(eq14.start_altitude_m - medium.start_height_m), 1.0);
  g.launch = Launch::kFixed;
  const Morphometrics fixed = develop(g, medium).morphometrics;
  EXPECT_EQ(fixed.start_altitude_m, medium.start_height_m);
  EXPECT_EQ(fixed.mass_kg, eq14.mass_kg);  // only where it starts differs
}

TEST(Development, MembranesFaceUpOnBothWings) {
  const CreatureModel m = develop(hand_genome(), load_species("medium"));
  for (const MembraneModel& mem : m.membranes) {
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) v[k] = mem.vertices[k].local + m.bodies[mem.vertices[k].body].com;
    EXPECT_GT((v[1] - v[0]).cross(v[2] - v[0]).z(), 0.0);
  }
}

TEST(Development, BodyZeroCarriesWingRootAndHasBothWings) {
  const CreatureModel m = develop(hand_genome(), load_species("medium"));
  ASSERT_EQ(m.bodies.size(), 9u);
  EXPECT_EQ(m.bodies[0].capsules.size(), 2u);
  EXPECT_EQ(m.joints.size(), 8u);
  EXPECT_EQ(m.dofs.size(), 8u);
  EXPECT_EQ(m.membranes.size(), 8u);
  EXPECT_EQ(m.joints[0].parent, 0);  // the first segment hangs on the wing root
  EXPECT_EQ(m.joints[1].parent, 1);
}

Genome with_planform(std::initializer_list<std::array<double, 3>> planform) {
  Genome g = hand_genome();
  int i = 0;
  for (const auto& [ap, psi, length] : planform) {
    g.segments[i].ap = static_cast<int>(ap);
    g.segments[i].psi = psi;
    g.segments[i].length = length;
    ++i;
  }
  return g;
}

TEST(Viability, IntersectingSegmentsAreNotViable) {
  // A zigzag whose fourth segment fans back across the first (found by a search; 13 mm apart,
  // under the 20 mm sum of radii).
  const Genome g =
      with_planform({{1, 1.45, 0.46}, {1, 0.69, 0.45}, {1, 1.04, 0.34}, {0, 1.01, 0.48}});
  const CreatureModel m = develop(g, load_species("medium"));
  EXPECT_FALSE(m.viable);
  ASSERT_EQ(m.problems.size(), 1u);
  EXPECT_NE(m.problems[0].find("R1 and R4 intersect"), std::string::npos) << m.problems[0];
}

TEST(Viability, MassOutsideSpeciesRangeIsNotViable) {
  Genome g = hand_genome();
  Species s = load_species("medium");
  s.mass_kg = {0.1, 0.5};  // the hand genome weighs about 1.3 kg
  const CreatureModel m = develop(g, s);
  EXPECT_FALSE(m.viable);
  ASSERT_EQ(m.problems.size(), 1u);
  EXPECT_NE(m.problems[0].find("mass"), std::string::npos);
}

TEST(Viability, WingsCrossingThePlaneOfSymmetryAreNotViable) {
  // The second segment runs back inward from a short first one, over the body to the other
  // side.
  const Genome g =
      with_planform({{0, 1.44, 0.11}, {1, 0.53, 0.28}, {1, 0.43, 0.17}, {1, 1.3, 0.21}});
  const CreatureModel m = develop(g, load_species("medium"));
  EXPECT_FALSE(m.viable);
  ASSERT_EQ(m.problems.size(), 1u);
  EXPECT_NE(m.problems[0].find("plane of symmetry"), std::string::npos) << m.problems[0];
}

TEST(Viability, NonFiniteGenomeIsNotViableAndDoesNotThrow) {
  Genome g = hand_genome();
  g.body_length = std::numeric_limits<double>::quiet_NaN();
  CreatureModel m;
  EXPECT_NO_THROW(m = develop(g, load_species("medium")));
  EXPECT_FALSE(m.viable);
}

TEST(Patches, FourPatchesSplitAtEdgeMidpoints) {
  const auto p = triangle_patches(4);
  ASSERT_EQ(p.size(), 4u);
  double total = 0;
  Vec3 centroid = Vec3::Zero();
  for (const auto& s : p) {
    total += s.area_fraction;
    centroid += s.area_fraction * Vec3(s.weights[0], s.weights[1], s.weights[2]);
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  // The area-weighted centre of the patches is the triangle's centroid.
  EXPECT_NEAR((centroid - Vec3(1, 1, 1) / 3.0).norm(), 0.0, 1e-15);
  // The corner patch at vertex 0 has its centre at (2/3, 1/6, 1/6).
  EXPECT_NEAR(p[0].weights[0], 2.0 / 3.0, 1e-15);
  EXPECT_EQ(triangle_patches(16).size(), 16u);
}

}  // namespace
}  // namespace flyer
