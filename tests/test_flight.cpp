#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/hash.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "recording/recording.h"
#include "sim/flight.h"
#include "test_helpers.h"

namespace flyer {
namespace {

using test::data_creature;
using test::sample_genome;
using test::shipped_creature;

TEST(FreeFall, FollowsParabolaToFirstOrder) {
  const CreatureModel m = develop(sample_genome(), load_species("medium"));
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 1.0;
  o.aerodynamics = false;
  o.start_altitude = 100.0;
  o.start_speed = 0.0;
  FlightState s(m, o);
  ASSERT_GT(s.substeps(), 1);
  const double z0 = s.com().z(), dt = s.physics_dt();
  while (!s.ended()) {
    step_flight(m, o, s);
    const double t = s.time();
    const double exact = z0 - 0.5 * kGravity * t * t;
    // Semi-implicit Euler at the physics step h: z_n = z0 - g h^2 n (n + 1) / 2, first-order
    // error g t h / 2.
    EXPECT_NEAR(s.com().z(), exact - 0.5 * kGravity * t * dt, 1e-9) << "t = " << t;
    EXPECT_LE(std::abs(s.com().z() - exact), 0.5 * kGravity * t * dt + 1e-9);
  }
  EXPECT_EQ(s.end_reason(), EndReason::kCompleted);
}

TEST(Motors, PositiveDihedralRaisesBothWingtips) {
  Genome g = sample_genome();
  for (auto& s : g.segments) {
    s.joint = JointType::kDihedral;
    s.sweep.clear();
    s.dihedral = {{0.4, 0.0}};
  }
  const CreatureModel m = develop(g, load_species("medium"));
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 0.5;
  o.gravity = false;
  o.aerodynamics = false;
  o.start_speed = 0.0;
  FlightState s(m, o);
  const double z0 = s.point(m.right_tip).z();
  while (!s.ended()) step_flight(m, o, s);
  const double body_z = s.body_pose(0).position.z();
  EXPECT_GT(s.point(m.right_tip).z() - body_z, z0 - body_z + 0.05);
  EXPECT_NEAR(s.point(m.right_tip).z(), s.point(m.left_tip).z(), 1e-9);
  for (double a : s.dof_angles()) EXPECT_NEAR(a, 0.4 * kPi / 2, 0.02);
}

TEST(Motors, FeedbackTorqueEqualsStaticLoad) {
  Genome g = sample_genome();
  for (auto& s : g.segments) {
    s.joint = JointType::kDihedral;
    s.sweep.clear();
    s.dihedral = {{0.0, 0.0}};  // hold the neutral pose
  }
  const CreatureModel m = develop(g, load_species("medium"));
  ASSERT_TRUE(m.viable);
  // Support the central body so that the whole creature is in static equilibrium: a force
  // equal to the weight and a torque that cancels the wings' moment about its centre of mass.
  const double weight = m.morphometrics.mass_kg * kGravity;
  Vec3 moment = Vec3::Zero();
  for (const BodyModel& b : m.bodies) {
    moment += (b.com - m.bodies[0].com).cross(Vec3(0, 0, -b.mass * kGravity));
  }
  SimOptions o;
  o.seconds = 2.0;
  o.aerodynamics = false;
  o.start_altitude = 50.0;
  o.start_speed = 0.0;
  o.impulses.push_back({Impulse::Kind::kForce, 0, 1000, Vec3(0, 0, weight), false});
  o.impulses.push_back({Impulse::Kind::kTorque, 0, 1000, -moment, false});
  FlightState s(m, o);
  while (!s.ended()) step_flight(m, o, s);
  ASSERT_EQ(s.end_reason(), EndReason::kCompleted);
  EXPECT_LT((s.body_pose(0).position - (m.bodies[0].com + Vec3(0, 0, 50))).norm(), 1e-6);
  const int n = m.segment_count();
  for (std::size_t d = 0; d < m.dofs.size(); ++d) {
    const JointModel& j = m.joints[m.dofs[d].joint];
    // The segment and every segment outboard of it (a chain) hang on this joint.
    const int first = j.child, last = j.child <= n ? n : 2 * n;
    double load = 0.0;
    for (int b = first; b <= last; ++b) {
      const BodyModel& body = m.bodies[b];
      load += j.dihedral_axis.dot((body.com - j.anchor).cross(Vec3(0, 0, -body.mass * kGravity)));
    }
    EXPECT_NEAR(s.dof_torques()[d], -load, 1e-6 * std::max(1.0, std::abs(load))) << m.dofs[d].name;
    EXPECT_GT(std::abs(load), 1e-3);  // a real load, not a trivially zero one
  }
}

TEST(Flight, ABankedLaunchTurnsTheWholePoseAboutTheForwardAxis) {
  const CreatureModel m = shipped_creature("medium", "M1");
  SimOptions o;
  o.seconds = 1.0;
  const FlightState level(m, o);
  o.start_bank_deg = 10.0;
  FlightState banked(m, o);
  const Quat turn(Eigen::AngleAxisd(deg_to_rad(10.0), Vec3::UnitX()));
  const Vec3 origin(0, 0, m.morphometrics.start_altitude_m);
  for (int b = 0; b < level.body_count(); ++b) {
    const Pose l = level.body_pose(b), k = banked.body_pose(b);
    EXPECT_LT((k.position - (origin + turn * (l.position - origin))).norm(), 1e-12) << b;
    EXPECT_LT(k.orientation.angularDistance(turn * l.orientation), 1e-12) << b;
  }
  // Right wing down (a positive roll), and the velocity stays level.
  EXPECT_NEAR(rad_to_deg(attitude_of(banked.body_pose(0).orientation).roll), 10.0, 1e-9);
  double right_z = 0.0, left_z = 0.0;
  for (int b = 0; b < banked.body_count(); ++b) {
    if (m.bodies[b].side == Side::kRight) right_z += banked.body_pose(b).position.z();
    if (m.bodies[b].side == Side::kLeft) left_z += banked.body_pose(b).position.z();
  }
  EXPECT_LT(right_z, left_z - 0.1);
  EXPECT_LT((banked.com_velocity() - level.com_velocity()).norm(), 1e-12);
  // Flown one step the joints hold their neutral pose as the level flight's do (the pose is
  // the developed one, turned).
  SimOptions flat = o;
  flat.start_bank_deg = 0.0;
  FlightState level1(m, flat), banked1(m, o);
  step_flight(m, flat, level1);
  step_flight(m, o, banked1);
  for (std::size_t d = 0; d < m.dofs.size(); ++d) {
    EXPECT_NEAR(banked1.dof_angles()[d], level1.dof_angles()[d], 1e-6) << m.dofs[d].name;
  }
  // Recorded in the options only when banked, so level recordings keep their bytes.
  EXPECT_FALSE(sim_options_to_json(SimOptions{}).contains("start_bank_deg"));
  EXPECT_EQ(sim_options_from_json(sim_options_to_json(o), "rt").start_bank_deg, 10.0);
}

TEST(Flight, NanWindEndsNonviableWithoutAborting) {
  const CreatureModel m = develop(sample_genome(), load_species("medium"));
  SimOptions o;
  o.seconds = 1.0;
  o.wind = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const FlightSummary s = simulate_flight(m, o);
  EXPECT_EQ(s.end_reason, EndReason::kNonviable);
  EXPECT_EQ(s.steps, 0);  // the first step's forces are already NaN
}

TEST(Flight, HugeForceEndsNonviableAboveMaximumSpeed) {
  const CreatureModel m = develop(sample_genome(), load_species("medium"));
  SimOptions o;
  o.seconds = 1.0;
  o.impulses.push_back({Impulse::Kind::kForce, 3, 1, Vec3(1e9, 0, 0), true});
  const FlightSummary s = simulate_flight(m, o);
  EXPECT_EQ(s.end_reason, EndReason::kNonviable);
  EXPECT_EQ(s.steps, 4);
}

TEST(Flight, NonviableCreatureEndsAtOnce) {
  Genome g = sample_genome();
  g.body_length = std::numeric_limits<double>::infinity();
  const CreatureModel m = develop(g, load_species("medium"));
  FlightRecording rec;
  const FlightSummary s = simulate_flight(m, SimOptions{}, &rec);
  EXPECT_EQ(s.end_reason, EndReason::kNonviable);
  EXPECT_EQ(s.steps, 0);
  EXPECT_EQ(rec.frame_count(), 0);
}

TEST(Flight, OdeSolverFailureEndsNonviableInEveryThread) {
  // A genome (found by an evolution) whose tiny segments make ODE's LCP factorisation hit a
  // zero pivot at step 102; ODE would abort the process.
  const Genome g = read_genome_file(test::data_path("genomes/ode_singular.json"));
  const CreatureModel m = develop(g, load_species(g.species));
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 2.0;
  // The bare species step and the first runs' servo it was found with: with the default
  // sub-steps the same creature flies on, its failure being a coarse-step artefact too.
  o.substeps = 1;
  o.servo = Servo::kEuler;
  o.integrator = Integrator::kExplicit;
  const FlightSummary alone = simulate_flight(m, o);
  EXPECT_EQ(alone.end_reason, EndReason::kNonviable);
  EXPECT_NE(alone.detail.find("ODE error"), std::string::npos) << alone.detail;
  EXPECT_EQ(alone.steps, 101);
  std::vector<std::thread> threads;
  std::vector<int> steps(4);
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      for (int k = 0; k < 5; ++k) steps[i] = simulate_flight(develop(g, m.species), o).steps;
    });
  }
  for (auto& t : threads) t.join();
  for (int s : steps) EXPECT_EQ(s, 101);
}

TEST(Flight, AFailedConstraintSolveEndsTheFlightNonviable) {
  // A young creature of the article-setting small run (generation 13, id 2933): at step 158
  // ODE's LCP solver meets s <= 0 and would go on with the step's remaining constraint forces
  // set to zero; the flight ends there instead. With the explicit step it was evolved under
  // (the corrected default flies it again at twice the sub-steps, where it crashes instead).
  const CreatureModel m = test::data_creature("ode_lcp_error.json");
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 2.0;
  o.integrator = Integrator::kExplicit;
  const FlightSummary s = simulate_flight(m, o);
  EXPECT_EQ(s.end_reason, EndReason::kNonviable);
  EXPECT_NE(s.detail.find("LCP internal error"), std::string::npos) << s.detail;
  EXPECT_EQ(s.steps, 157);
  // The same in another thread (the handler is process-wide).
  FlightSummary other;
  std::thread([&] { other = simulate_flight(develop(m.genome, m.species), o); }).join();
  EXPECT_EQ(other.steps, 157);
  EXPECT_EQ(other.detail, s.detail);
}

struct Attitudes {
  double max_roll = 0, max_pitch = 0;
};

Attitudes worst_attitude(const FlightRecording& r) {
  Attitudes a;
  for (int f = 0; f < r.frame_count(); ++f) {
    const Attitude at = attitude_of(r.orientation(f, 0));
    a.max_roll = std::max(a.max_roll, std::abs(at.roll));
    a.max_pitch = std::max(a.max_pitch, std::abs(at.pitch));
  }
  return a;
}

class ShippedCreatures : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedCreatures, GliderGlidesWithoutTumbling) {
  const CreatureModel m = shipped_creature(GetParam(), "glider");
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 10.0;
  o.start_altitude = 500.0;  // high enough to glide the whole 10 s
  FlightRecording r;
  const FlightSummary s = simulate_flight(m, o, &r);
  ASSERT_EQ(s.end_reason, EndReason::kCompleted);
  const Attitudes a = worst_attitude(r);
  EXPECT_LT(a.max_roll, deg_to_rad(10.0));
  EXPECT_LT(a.max_pitch, deg_to_rad(45.0));
  // Over the last five seconds: descending, no better than the best glide ratio a membrane
  // with C_D0 = 0.1 allows (L/D <= 1/2 sqrt(pi AR / C_D0)), and no dive either.
  const int last = r.frame_count() - 1, mid = last / 2;
  const Vec3 d = r.com_at(last) - r.com_at(mid);
  const double sink = -d.z(), forward = d.x();
  ASSERT_GT(forward, 0.0);
  const double best_ld = 0.5 * std::sqrt(kPi * m.morphometrics.aspect_ratio / 0.1);
  EXPECT_GT(sink / forward, 1.0 / best_ld);
  EXPECT_LT(sink / forward, 1.0);
  // Still flying near V_mp rather than stalled or diving.
  const double speed = d.norm() / (r.time[last] - r.time[mid]);
  EXPECT_GT(speed, 0.5 * m.morphometrics.v_mp_m_s);
  EXPECT_LT(speed, 2.0 * m.morphometrics.v_mp_m_s);
}

TEST_P(ShippedCreatures, FlapperStaysAloftTenSeconds) {
  const CreatureModel m = shipped_creature(GetParam(), "flapper");
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 10.0;
  const FlightSummary s = simulate_flight(m, o);
  EXPECT_EQ(s.end_reason, EndReason::kCompleted) << s.detail;
  EXPECT_GT(s.altitude_min_m, 0.0);
  EXPECT_NEAR(s.flight_time_s, 10.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllSpecies, ShippedCreatures,
                         ::testing::Values("small", "medium", "heavy"));

// The first runs' evolved creatures (S1-S4 and H1-H4, kept in tests/data/genomes as the article
// runs replace them; docs/RESULTS.md) were bred at the bare species step with the Euler servo:
// there each flies the whole 45 s evaluation at 0.8 V_mp or more, with its wing loading and
// aspect ratio in range. (The article runs' creatures: cli.test_shipped_qualify holds them to
// the shipping rule.)
class FirstRunsCreatures : public ::testing::TestWithParam<std::string> {
 protected:
  /// The parameter: a genome file of tests/data/genomes.
  CreatureModel creature() const { return data_creature(GetParam()); }
};

TEST_P(FirstRunsCreatures, FliesTheFullEvaluationNearVmpAtTheCoarseStep) {
  const CreatureModel m = creature();
  ASSERT_TRUE(m.viable);
  SimOptions o;
  o.seconds = 45.0;
  o.substeps = 1;
  o.servo = Servo::kEuler;
  o.integrator = Integrator::kExplicit;
  const FlightSummary s = simulate_flight(m, o);
  EXPECT_EQ(s.end_reason, EndReason::kCompleted) << s.detail;
  EXPECT_GE(s.mean_speed_m_s, 0.8 * m.morphometrics.v_mp_m_s);
  EXPECT_TRUE(m.species.wing_loading_g_cm2.contains(m.morphometrics.wing_loading_g_cm2()));
  EXPECT_TRUE(m.species.aspect_ratio.contains(m.morphometrics.aspect_ratio));
}

// With converged physics (the default sub-steps and servo) they crash (docs/RESULTS.md): why
// the article runs replace them.
TEST_P(FirstRunsCreatures, CrashesUnderConvergedPhysicsAsDocsResultsSays) {
  const CreatureModel m = creature();
  SimOptions o;
  o.seconds = 45.0;
  const FlightSummary s = simulate_flight(m, o);
  EXPECT_EQ(s.end_reason, EndReason::kCrashed) << s.detail;
}

INSTANTIATE_TEST_SUITE_P(Shipped, FirstRunsCreatures,
                         ::testing::Values("first_runs_S1.json", "first_runs_S2.json",
                                           "first_runs_S3.json", "first_runs_S4.json",
                                           "coarse_step_H1.json", "first_runs_H2.json",
                                           "first_runs_H3.json", "first_runs_H4.json"));

std::string flight_bytes(const CreatureModel& m, double seconds) {
  SimOptions o;
  o.seconds = seconds;
  FlightRecording r;
  simulate_flight(m, o, &r);
  return encode_recording(r);
}

TEST(Determinism, SameGenomeGivesIdenticalRecordingBytes) {
  const CreatureModel m = shipped_creature("medium", "flapper");
  const std::string a = flight_bytes(m, 3.0), b = flight_bytes(m, 3.0);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(fnv1a(a), fnv1a(b));
  EXPECT_TRUE(a == b);
}

TEST(Determinism, FourThreadsGiveTheBytesOfOne) {
  const CreatureModel m = shipped_creature("medium", "flapper");
  const std::uint64_t alone = fnv1a(flight_bytes(m, 3.0));
  std::vector<std::uint64_t> hashes(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      // Each thread develops its own model from the genome, as the evaluators will.
      const CreatureModel mine = develop(m.genome, m.species);
      hashes[i] = fnv1a(flight_bytes(mine, 3.0));
    });
  }
  for (auto& t : threads) t.join();
  for (auto h : hashes) EXPECT_EQ(h, alone);
}

}  // namespace
}  // namespace flyer
