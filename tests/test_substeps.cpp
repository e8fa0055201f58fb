#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/hash.h"
#include "evolve/convergence.h"
#include "evolve/qualification.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/substeps.h"
#include "recording/recording.h"
#include "sim/flight.h"
#include "test_helpers.h"

namespace flyer {
namespace {

using test::shipped_creature;

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Substeps, RecordingKeepsOneFramePerSpeciesStep) {
  const CreatureModel m = shipped_creature("medium", "flapper");
  SimOptions o;
  o.seconds = 2.0;
  o.substeps = 3;
  FlightRecording r;
  const FlightSummary s = simulate_flight(m, o, &r);
  ASSERT_EQ(s.end_reason, EndReason::kCompleted);
  EXPECT_EQ(s.substeps, 3);
  EXPECT_EQ(s.steps, 200);
  ASSERT_EQ(r.frame_count(), 201);
  EXPECT_DOUBLE_EQ(r.time_step_s, 0.01);
  for (int k = 0; k < r.frame_count(); ++k) EXPECT_DOUBLE_EQ(r.time[k], k * 0.01) << k;
  EXPECT_EQ(r.options["substeps"], 3);
  // The count survives the file.
  const FlightRecording back = decode_recording(encode_recording(r), "memory");
  EXPECT_EQ(back.summary.substeps, 3);
  EXPECT_EQ(sim_options_from_json(back.options, "memory").substeps, 3);
}

TEST(Substeps, AutomaticCountIsStoredResolved) {
  const CreatureModel m = shipped_creature("medium", "flapper");
  SimOptions o;  // substeps = 0: the automatic rule
  o.seconds = 0.1;
  FlightRecording r;
  const FlightSummary s = simulate_flight(m, o, &r);
  EXPECT_EQ(s.substeps, substep_needs(m).substeps);
  EXPECT_GT(s.substeps, 1);
  EXPECT_EQ(r.options["substeps"], s.substeps);
}

// tests/data/pre_substeps_heavy_flapper.rec was written by the flyer before sub-steps
// existed (`flyer simulate assets/creatures/heavy/flapper.json --seconds 2 --impulse
// torque:20:5:0,30,0`): one sub-step with its Euler servo must give those bytes exactly.
TEST(Substeps, OneSubstepWithEulerServoReproducesThePreSubstepRecording) {
  const CreatureModel m = shipped_creature("heavy", "flapper");
  SimOptions o;
  o.seconds = 2.0;
  o.substeps = 1;
  o.servo = Servo::kEuler;
  o.integrator = Integrator::kExplicit;
  o.impulses.push_back(parse_impulse("torque:20:5:0,30,0"));
  FlightRecording r;
  simulate_flight(m, o, &r);
  const std::string expected = read_bytes(test::data_path("pre_substeps_heavy_flapper.rec"));
  ASSERT_FALSE(expected.empty());
  const std::string actual = encode_recording(r);
  EXPECT_EQ(actual.size(), expected.size());
  EXPECT_TRUE(actual == expected) << "fnv1a " << fnv1a(actual) << " vs " << fnv1a(expected);
}

TEST(Substeps, SubstepsChangeTheFlightButNotItsFrames) {
  const CreatureModel m = shipped_creature("small", "flapper");
  SimOptions one, four;
  one.seconds = four.seconds = 1.0;
  one.substeps = 1;
  four.substeps = 4;
  FlightRecording a, b;
  simulate_flight(m, one, &a);
  simulate_flight(m, four, &b);
  ASSERT_EQ(a.frame_count(), b.frame_count());
  EXPECT_EQ(a.time, b.time);
  EXPECT_NE(a.com, b.com);  // the physics step is smaller, so the trajectory differs
}

TEST(Substeps, AutomaticRuleKeepsEachBound) {
  for (const Integrator integrator :
       {Integrator::kCorrected, Integrator::kMidpoint, Integrator::kExplicit}) {
    const SubstepRule rule = substep_rule(integrator);
    for (const char* species : {"small", "medium", "heavy"}) {
      for (const char* name : {"glider", "flapper"}) {
        const CreatureModel m = shipped_creature(species, name);
        const SubstepNeeds n = substep_needs(m, integrator);
        const double h = m.species.time_step_s / n.substeps;
        SCOPED_TRACE(std::string(enum_name(kIntegratorNames, integrator)) + " " + species + " " +
                     name + ": " + std::to_string(n.substeps));
        EXPECT_GE(n.steps_per_wingbeat * n.substeps, rule.min_steps_per_wingbeat - 1e-9);
        EXPECT_LE(h, rule.max_step_per_time_constant * n.aero_time_constant_s + 1e-12);
        EXPECT_LE(n.max_joint_rate_rad_s * h, rule.max_joint_turn_rad + 1e-12);
        // The smallest count that does: one fewer breaks a bound.
        if (n.substeps > 1) {
          const double h1 = m.species.time_step_s / (n.substeps - 1);
          EXPECT_TRUE(n.steps_per_wingbeat * (n.substeps - 1) < rule.min_steps_per_wingbeat ||
                      h1 > rule.max_step_per_time_constant * n.aero_time_constant_s ||
                      n.max_joint_rate_rad_s * h1 > rule.max_joint_turn_rad);
        }
      }
    }
  }
}

TEST(Substeps, ExplicitRuleIsIssueTensSoOldRunsResumeAsTheyWere) {
  const SubstepRule r = substep_rule(Integrator::kExplicit);
  EXPECT_EQ(r.min_steps_per_wingbeat, 20.0);
  EXPECT_EQ(r.max_step_per_time_constant, 0.5);
  EXPECT_EQ(r.max_joint_turn_rad, 0.05);
  // The M1 of the level-launched runs took 12 sub-steps under it (docs/RESULTS.md).
  EXPECT_EQ(
      substep_needs(test::data_creature("level_bred_M1.json"), Integrator::kExplicit).substeps, 12);
}

TEST(Substeps, JointRateIsThePeakOfEquationOne) {
  // One DOF with points (1, 0) and (-1, 0.5) over a 0.5 s cycle: U = cos(2 pi t / T), whose
  // peak rate is 2 pi / T in units of the joint range.
  Genome g = test::sample_genome();
  for (auto& s : g.segments) {
    s.joint = JointType::kDihedral;
    s.sweep.clear();
    s.dihedral = {{0.0, 0.0}};
  }
  g.segments[0].dihedral = {{1.0, 0.0}, {-1.0, 0.5}};
  g.cycle_period = 0.5;
  const CreatureModel m = develop(g, load_species("medium"));
  ASSERT_TRUE(m.viable);
  EXPECT_NEAR(substep_needs(m).max_joint_rate_rad_s, 2 * kPi / 0.5 * (kPi / 2), 1e-9);
}

TEST(Substeps, FourThreadsGiveTheBytesOfOne) {
  const CreatureModel m = shipped_creature("small", "flapper");
  auto bytes = [](const CreatureModel& c) {
    SimOptions o;
    o.seconds = 0.5;
    o.substeps = 5;
    FlightRecording r;
    simulate_flight(c, o, &r);
    return fnv1a(encode_recording(r));
  };
  const std::uint64_t alone = bytes(m);
  std::vector<std::uint64_t> hashes(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] { hashes[i] = bytes(develop(m.genome, m.species)); });
  }
  for (auto& t : threads) t.join();
  for (auto h : hashes) EXPECT_EQ(h, alone);
}

TEST(SimOptionsJson, SubstepsAndServoRoundTripAndOldFilesMeanOneEulerStep) {
  SimOptions o;
  o.substeps = 7;
  SimOptions back = sim_options_from_json(sim_options_to_json(o), "t");
  EXPECT_EQ(back.substeps, 7);
  EXPECT_EQ(back.servo, Servo::kExact);
  o.substeps = 0;
  EXPECT_EQ(sim_options_to_json(o)["substeps"], "auto");
  EXPECT_EQ(sim_options_from_json(sim_options_to_json(o), "t").substeps, 0);
  Json old = sim_options_to_json(SimOptions{});
  old.erase("substeps");
  old.erase("servo");
  back = sim_options_from_json(old, "t");
  EXPECT_EQ(back.substeps, 1);
  EXPECT_EQ(back.servo, Servo::kEuler);
  Json bad = sim_options_to_json(SimOptions{});
  bad["substeps"] = 0;
  EXPECT_THROW(sim_options_from_json(bad, "t"), InputError);
  bad["substeps"] = 1001;
  EXPECT_THROW(sim_options_from_json(bad, "t"), InputError);
}

ConvergenceFlight synthetic(EndReason end, double time, double speed, double z0, double z1,
                            double fitness) {
  ConvergenceFlight f;
  f.flight.end_reason = end;
  f.flight.flight_time_s = time;
  f.flight.steps = static_cast<int>(time * 100);
  f.flight.mean_speed_m_s = speed;
  f.flight.altitude_start_m = z0;
  f.flight.altitude_end_m = z1;
  f.eval.fitness = fitness;
  return f;
}

TEST(Convergence, CriterionNamesEachQuantityOutsideItsTolerance) {
  const auto c = EndReason::kCompleted, x = EndReason::kCrashed;
  const ConvergenceFlight base = synthetic(c, 45, 10.0, 20.0, 10.0, 1.0);
  EXPECT_TRUE(convergence_differences(base, base).empty());
  // Inside every tolerance: speed 1.9%, altitude 2.4 m (the 2.5 m floor), fitness 1.9%.
  EXPECT_TRUE(convergence_differences(base, synthetic(c, 45, 10.19, 20.0, 12.4, 0.981)).empty());
  auto one = [&](const ConvergenceFlight& other) {
    const auto d = convergence_differences(base, other);
    return d.size() == 1 ? d[0] : "(" + std::to_string(d.size()) + " differences)";
  };
  EXPECT_EQ(one(synthetic(x, 45, 10.0, 20.0, 10.0, 1.0)).rfind("ends completed vs crashed", 0), 0u);
  EXPECT_EQ(one(synthetic(c, 45, 10.3, 20.0, 10.0, 1.0)).rfind("mean speed", 0), 0u);
  EXPECT_EQ(one(synthetic(c, 45, 10.0, 20.0, 12.6, 1.0)).rfind("end altitude", 0), 0u);
  EXPECT_EQ(one(synthetic(c, 45, 10.0, 20.0, 10.0, 0.97)).rfind("fitness", 0), 0u);
  // A large altitude change widens the altitude tolerance to 20% of it.
  const ConvergenceFlight climb = synthetic(c, 45, 10.0, 20.0, 70.0, 1.0);
  EXPECT_TRUE(convergence_differences(climb, synthetic(c, 45, 10.0, 20.0, 60.5, 1.0)).empty());
  EXPECT_FALSE(convergence_differences(climb, synthetic(c, 45, 10.0, 20.0, 59.0, 1.0)).empty());
  // Two crashes agree within 5% of flight time, not beyond.
  const ConvergenceFlight crash = synthetic(x, 10.0, 10.0, 20.0, 0.0, 0.5);
  EXPECT_TRUE(convergence_differences(crash, synthetic(x, 10.4, 10.0, 20.0, 0.0, 0.5)).empty());
  EXPECT_EQ(convergence_differences(crash, synthetic(x, 10.6, 10.0, 20.0, 0.0, 0.5))[0].rfind(
                "flight time", 0),
            0u);
}

TEST(Convergence, CoarseStepArtefactIsCaughtAndTheDefaultConverges) {
  const Genome g = read_genome_file(test::data_path("genomes/coarse_step_H1.json"));
  const Species heavy = load_species("heavy");
  EvalOptions euler;
  euler.servo = Servo::kEuler;
  euler.integrator = Integrator::kExplicit;
  const ConvergenceCheck coarse = check_convergence(g, heavy, 45.0, 1, euler);
  EXPECT_FALSE(coarse.converged());
  EXPECT_EQ(coarse.flights[0].flight.end_reason, EndReason::kCompleted);
  EXPECT_EQ(coarse.flights[1].flight.end_reason, EndReason::kCrashed);
  const ConvergenceCheck fine = check_convergence(g, heavy, 45.0, 0);
  EXPECT_TRUE(fine.converged()) << fine.differences.front();
  EXPECT_EQ(fine.flights[1].substeps, 2 * fine.flights[0].substeps);
}

Qualification synthetic_qualification(const ConvergenceFlight& cruise) {
  const ConvergenceFlight evaluation = synthetic(EndReason::kCompleted, 45, 13.0, 10.0, 10.5, 1.5);
  Qualification q;
  q.viable = true;
  q.evaluation.flights = {evaluation, evaluation, evaluation};
  q.cruise.flights = {cruise, cruise, cruise};
  q.wing_loading_g_cm2 = 0.6;
  q.aspect_ratio = 12.0;
  q.speed_ratio = 0.95;
  return q;
}

TEST(Qualification, NamesEachBrokenConditionOfTheShippingRule) {
  const Species medium = load_species("medium");
  const QualificationRule rule;
  const ConvergenceFlight cruise = synthetic(EndReason::kCompleted, 120, 13.0, 10.0, 11.0, 1.5);
  Qualification q = synthetic_qualification(cruise);
  EXPECT_TRUE(qualification_failures(q, medium, rule).empty());
  auto only = [&](const Qualification& x) {
    const auto f = qualification_failures(x, medium, rule);
    return f.size() == 1 ? f[0] : "(" + std::to_string(f.size()) + " failures)";
  };
  // A converged crash before the end of the long flight.
  const ConvergenceFlight crash = synthetic(EndReason::kCrashed, 81.1, 13.0, 10.0, 0.0, 1.0);
  EXPECT_EQ(only(synthetic_qualification(crash)), "120 s flight ends crashed at 81.1 s");
  // The long flight differs at twice the sub-steps.
  Qualification unconverged = q;
  unconverged.cruise.flights[1] = synthetic(EndReason::kCompleted, 120, 13.0, 10.0, 3.0, 1.5);
  unconverged.cruise.differences =
      convergence_differences(unconverged.cruise.flights[0], unconverged.cruise.flights[1]);
  EXPECT_EQ(only(unconverged).rfind("120 s flight not converged (end altitude", 0), 0u);
  // A screened verdict flew no second flight: it says nothing of convergence.
  Qualification screened = unconverged;
  screened.screened = true;
  EXPECT_TRUE(qualification_failures(screened, medium, rule).empty());
  // Nor does a rule that tests the evaluation's convergence alone.
  QualificationRule evaluation_only;
  evaluation_only.cruise_convergence = false;
  EXPECT_TRUE(qualification_failures(unconverged, medium, evaluation_only).empty());
  // The evaluation differs at twice the sub-steps.
  Qualification evaluation = q;
  evaluation.evaluation.flights[1] = synthetic(EndReason::kCrashed, 30, 13.0, 10.0, 0.0, 1.0);
  evaluation.evaluation.differences =
      convergence_differences(evaluation.evaluation.flights[0], evaluation.evaluation.flights[1]);
  EXPECT_EQ(only(evaluation).rfind("45 s flight not converged (ends completed vs crashed", 0), 0u);
  EXPECT_EQ(qualification_failures(evaluation, medium, evaluation_only),
            qualification_failures(evaluation, medium, rule));
  // Too slow: 0.8 V_mp is the least.
  Qualification slow = q;
  slow.speed_ratio = 0.79;
  EXPECT_EQ(only(slow), "120 s flight at 0.790 V_mp (< 0.8)");
  slow.speed_ratio = 0.8;
  EXPECT_TRUE(qualification_failures(slow, medium, rule).empty());
  // A body that tilts past 90 degrees from upright tumbles: it does not cruise.
  Qualification tumbling = q;
  tumbling.max_tilt_deg = 179.6;
  EXPECT_EQ(only(tumbling), "120 s flight tumbles (tilted 180 deg from upright, > 90)");
  tumbling.max_tilt_deg = 90.0;
  EXPECT_TRUE(qualification_failures(tumbling, medium, rule).empty());
  // Wings loaded above the species' range.
  Qualification loaded = q;
  loaded.wing_loading_g_cm2 = 1.05;
  loaded.morph_error = 0.05;
  EXPECT_EQ(only(loaded).rfind("wings out of range (loading 1.050 g/cm^2, range 0.3-1;", 0), 0u);
  Qualification dead = q;
  dead.viable = false;
  EXPECT_EQ(only(dead), "not viable");
}

// The tilt the rule reads is measured over the flight: a level cruiser stays near upright,
// a creature of the heavy run that tumbles (id 19992: converged, fast and climbing 3.4 m/s,
// its body rolling through 180 degrees) goes past 90.
TEST(Qualification, MeasuresHowFarTheBodyTiltsFromUpright) {
  const Species heavy = load_species("heavy");
  const Genome cruiser = read_genome_file(test::creature_path("medium", "M1"));
  const ConvergenceFlight level = fly_for_convergence(cruiser, load_species("medium"), 5.0, 0);
  EXPECT_GT(level.max_tilt_deg, 1.0);
  EXPECT_LT(level.max_tilt_deg, 20.0);
  const Genome tumbler = read_genome_file(test::data_path("genomes/tumbling_heavy.json"));
  const ConvergenceFlight tumbling = fly_for_convergence(tumbler, heavy, 20.0, 0);
  EXPECT_EQ(tumbling.flight.end_reason, EndReason::kCompleted);
  EXPECT_GT(tumbling.max_tilt_deg, 90.0);
}

void expect_same_flight(const ConvergenceFlight& a, const ConvergenceFlight& b) {
  EXPECT_EQ(a.substeps, b.substeps);
  EXPECT_EQ(flight_summary_to_json(a.flight), flight_summary_to_json(b.flight));
  EXPECT_TRUE(a.eval == b.eval) << eval_result_to_json(a.eval) << "\n"
                                << eval_result_to_json(b.eval);
  EXPECT_EQ(a.max_tilt_deg, b.max_tilt_deg);
}

// qualify tests the 45 s evaluation on the first 45 s of the 120 s flight: that prefix must be
// the flight of that length to the bit, whether it ends inside the prefix or goes on after it.
TEST(Qualification, EvaluationTakenFromTheCruisesBeginningIsTheShorterFlight) {
  const Species medium = load_species("medium");
  const Genome m1 = read_genome_file(test::creature_path("medium", "M1"));
  ConvergenceFlight first;
  const ConvergenceFlight whole = fly_for_convergence(m1, medium, 6.0, 0, {}, 2.5, &first);
  expect_same_flight(first, fly_for_convergence(m1, medium, 2.5, 0));
  EXPECT_EQ(first.flight.steps, 250);
  EXPECT_EQ(whole.flight.steps, 600);
  EXPECT_NE(first.eval.fitness, whole.eval.fitness);
  // The first runs' H1 crashes at about 3.5 s under converged physics: inside a 5 s prefix.
  const Species heavy = load_species("heavy");
  const Genome h1 = read_genome_file(test::data_path("genomes/coarse_step_H1.json"));
  ConvergenceFlight crashed;
  fly_for_convergence(h1, heavy, 8.0, 0, {}, 5.0, &crashed);
  EXPECT_EQ(crashed.flight.end_reason, EndReason::kCrashed);
  EXPECT_LT(crashed.flight.flight_time_s, 5.0);
  expect_same_flight(crashed, fly_for_convergence(h1, heavy, 5.0, 0));
  // Through qualify, at n and 2n sub-steps.
  QualificationRule rule;
  rule.seconds = 2.5;
  rule.cruise_seconds = 4.0;
  const Qualification q = qualify({m1}, {medium}, rule, 0, 2).front();
  ASSERT_EQ(q.evaluation.flights.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    expect_same_flight(q.evaluation.flights[k],
                       fly_for_convergence(m1, medium, 2.5, first.substeps << k));
  }
  EXPECT_EQ(q.cruise.flights[0].flight.steps, 400);
}

// M1, which qualifies, and the first runs' H1, which crashes at about 3.5 s under converged
// physics, against a rule of a 2.5 s evaluation and a 5 s cruise.
struct QualifyCase {
  std::vector<Genome> genomes;
  std::vector<Species> species;
  QualificationRule rule;
};

QualifyCase m1_and_h1() {
  QualifyCase c;
  c.genomes = {read_genome_file(test::creature_path("medium", "M1")),
               read_genome_file(test::data_path("genomes/coarse_step_H1.json"))};
  c.species = {load_species("medium"), load_species("heavy")};
  c.rule.seconds = 2.5;
  c.rule.cruise_seconds = 5.0;
  return c;
}

// Without the cruise's convergence (the CI check of the shipped creatures), twice the sub-steps
// fly the evaluation alone: the same flights as the whole test's, less the finer cruise.
TEST(Qualification, WithoutTheCruisesConvergenceTwiceTheSubStepsFlyTheEvaluationAlone) {
  QualifyCase c = m1_and_h1();
  const std::vector<Qualification> whole = qualify(c.genomes, c.species, c.rule, 0, 2);
  c.rule.cruise_convergence = false;
  for (bool screen : {false, true}) {
    const std::vector<Qualification> quick =
        qualify(c.genomes, c.species, c.rule, 0, 2, {}, screen);
    // M1 qualifies either way: its evaluation at n and 2n, its cruise at n only.
    EXPECT_TRUE(quick[0].qualifies()) << screen;
    EXPECT_EQ(quick[0].flights_flown, 2);
    EXPECT_EQ(quick[0].cost_s, 5.0 + 2 * 2.5) << "the cruise not flown at twice the sub-steps";
    EXPECT_EQ(whole[0].cost_s, 3 * 5.0);
    ASSERT_EQ(quick[0].evaluation.flights.size(), 2u);
    ASSERT_EQ(quick[0].cruise.flights.size(), 1u);
    EXPECT_EQ(quick[0].evaluation.flights[1].flight.steps, 250);
    for (int k = 0; k < 2; ++k) {
      expect_same_flight(quick[0].evaluation.flights[k], whole[0].evaluation.flights[k]);
    }
    expect_same_flight(quick[0].cruise.flights[0], whole[0].cruise.flights[0]);
    // H1's crash fails it either way; unscreened, its evaluation's convergence is tested.
    EXPECT_FALSE(quick[1].qualifies());
    EXPECT_EQ(quick[1].screened, screen);
    EXPECT_EQ(quick[1].evaluation.flights.size(), screen ? 1u : 2u);
  }
}

// The screen of flyer best --qualified: what the flight at the sub-steps fails skips the flight
// at twice them, and the verdicts are those of the whole test.
TEST(Qualification, AScreenSkipsTwiceTheSubStepsForWhatTheFirstFlightFails) {
  const QualifyCase c = m1_and_h1();
  const std::vector<Qualification> whole = qualify(c.genomes, c.species, c.rule, 0, 2);
  const std::vector<Qualification> screened = qualify(c.genomes, c.species, c.rule, 0, 2, {}, true);
  ASSERT_EQ(screened.size(), 2u);
  // M1 passes the screen: its verdict is the whole test's, flight for flight.
  EXPECT_TRUE(whole[0].qualifies());
  EXPECT_FALSE(screened[0].screened);
  EXPECT_EQ(screened[0].failures, whole[0].failures);
  ASSERT_EQ(screened[0].cruise.flights.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    expect_same_flight(screened[0].cruise.flights[k], whole[0].cruise.flights[k]);
    expect_same_flight(screened[0].evaluation.flights[k], whole[0].evaluation.flights[k]);
  }
  // Its flight at the sub-steps is the screen's, not flown again: two flights, as the whole test.
  EXPECT_EQ(whole[0].flights_flown, 2);
  EXPECT_EQ(screened[0].flights_flown, 2);
  // The queue's order depends on the threads; the verdicts do not.
  for (int threads : {1, 3}) {
    const std::vector<Qualification> other =
        qualify(c.genomes, c.species, c.rule, 0, threads, {}, true);
    for (std::size_t g = 0; g < 2; ++g) {
      EXPECT_EQ(other[g].failures, screened[g].failures) << threads << " threads";
      ASSERT_EQ(other[g].cruise.flights.size(), screened[g].cruise.flights.size());
      for (std::size_t k = 0; k < other[g].cruise.flights.size(); ++k) {
        expect_same_flight(other[g].cruise.flights[k], screened[g].cruise.flights[k]);
      }
    }
  }
  // H1 is screened out by its crash, flown once: the same flight, the same crash.
  EXPECT_TRUE(screened[1].screened);
  EXPECT_EQ(screened[1].flights_flown, 1);
  ASSERT_EQ(screened[1].cruise.flights.size(), 1u);
  ASSERT_EQ(screened[1].evaluation.flights.size(), 1u);
  EXPECT_FALSE(screened[1].cruise.converged()) << "one flight tested nothing";
  expect_same_flight(screened[1].cruise.flights[0], whole[1].cruise.flights[0]);
  EXPECT_FALSE(whole[1].qualifies());
  EXPECT_FALSE(screened[1].qualifies());
  std::vector<std::string> flown_once;  // the whole test's failures, less convergence
  for (const std::string& f : whole[1].failures) {
    if (f.find("not converged") == std::string::npos) flown_once.push_back(f);
  }
  EXPECT_EQ(screened[1].failures, flown_once);
  EXPECT_EQ(screened[1].failures.front().rfind("5 s flight ends crashed at", 0), 0u)
      << screened[1].failures.front();
}

}  // namespace
}  // namespace flyer
