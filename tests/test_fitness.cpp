#include <gtest/gtest.h>

#include "evolve/evaluation.h"
#include "evolve/fitness.h"
#include "model/development.h"
#include "test_helpers.h"

namespace flyer {
namespace {

StepSample sample(double v, double av = 0.0, double alpha = 0.0, double torque = 0.0,
                  bool clap = false) {
  StepSample s;
  s.forward_speed = v;
  s.vertical_acceleration = av;
  s.angular_acceleration = alpha;
  s.torque_sum = torque;
  s.clapping = clap;
  return s;
}

TEST(Fitness, SpeedTermSaturatesAtVmp) {
  EXPECT_DOUBLE_EQ(zeta(0.5), 0.5);
  EXPECT_DOUBLE_EQ(zeta(1.0), 1.0);
  EXPECT_DOUBLE_EQ(zeta(1.7), 1.0);
  FitnessAccumulator slow(FitnessParams{}, 1.0, 10.0, 0.01), fast(FitnessParams{}, 1.0, 10.0, 0.01);
  slow.add(sample(5.0));
  fast.add(sample(25.0));
  EXPECT_DOUBLE_EQ(slow.mean_speed_term(), 0.5);
  EXPECT_DOUBLE_EQ(fast.mean_speed_term(), 1.0);
  EXPECT_DOUBLE_EQ(fast.mean_speed_ratio(), 2.5);
}

TEST(Fitness, FallingCostsDouble) {
  EXPECT_DOUBLE_EQ(fall_cost(3.0), 3.0);
  EXPECT_DOUBLE_EQ(fall_cost(-3.0), 6.0);
  FitnessAccumulator up(FitnessParams{}, 1.0, 10.0, 0.01), down(FitnessParams{}, 1.0, 10.0, 0.01);
  up.add(sample(10, 2.0));
  down.add(sample(10, -2.0));
  EXPECT_DOUBLE_EQ(up.mean_equilibrium_term(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(down.mean_equilibrium_term(), 1.0 / 5.0);
}

TEST(Fitness, MomentTermUsesAngularAcceleration) {
  FitnessAccumulator a(FitnessParams{}, 1.0, 10.0, 0.01);
  a.add(sample(10, 0, 4.0));
  EXPECT_DOUBLE_EQ(a.mean_moment_term(), 0.2);
}

TEST(Fitness, TorqueTermDividesByMass) {
  // sum |Gamma| = 30 N m over dt = 0.01 s: 0.3 N m s; per kilogram of a 2 kg creature 0.15.
  FitnessAccumulator a(FitnessParams{}, 2.0, 10.0, 0.01);
  a.add(sample(10, 0, 0, 30.0));
  EXPECT_DOUBLE_EQ(a.mean_torque_term(), 1.0 / 1.15);
  FitnessAccumulator heavy(FitnessParams{}, 6.0, 10.0, 0.01);
  heavy.add(sample(10, 0, 0, 30.0));
  EXPECT_DOUBLE_EQ(heavy.mean_torque_term(), 1.0 / 1.05);
}

TEST(Fitness, FlightTimeTermAndMeanOfEquationTwelve) {
  FitnessParams p;  // T_eval 45 s, kb 0.9
  p.mean_over = FitnessMean::kFlownSteps;
  FitnessAccumulator a(p, 1.0, 10.0, 0.01);
  // A perfect step: V = V_mp, no acceleration, no torque: f(t) = sum k_i.
  for (int i = 0; i < 100; ++i) a.add(sample(10.0));
  EXPECT_NEAR(a.flight_fitness(1.0), 0.9 * 1.0 / 45.0 + 1.1, 1e-12);
  EXPECT_NEAR(a.flight_fitness(45.0), 2.0, 1e-12);
  // Over all T_eval steps, the unflown 4400 count zero.
  p.mean_over = FitnessMean::kEvaluationSteps;
  FitnessAccumulator b(p, 1.0, 10.0, 0.01);
  for (int i = 0; i < 100; ++i) b.add(sample(10.0));
  EXPECT_NEAR(b.flight_fitness(1.0), 0.9 / 45.0 + 1.1 * 100.0 / 4500.0, 1e-12);
}

TEST(Fitness, MorphologicalPenaltyIsRelativeDeviation) {
  const Species medium = load_species("medium");  // loading 0.3-1.0 g/cm^2, AR 3-20
  Morphometrics m;
  m.wing_loading_kg_m2 = 12.0;  // 1.2 g/cm^2: 20% above
  m.aspect_ratio = 2.4;         // 20% below 3
  EXPECT_NEAR(morphological_error(m, medium), 0.4, 1e-12);
  m.wing_loading_kg_m2 = 5.0;
  m.aspect_ratio = 8.0;
  EXPECT_DOUBLE_EQ(morphological_error(m, medium), 0.0);
  FitnessParams p;
  EXPECT_NEAR(total_fitness(1.5, false, 0.4, p), 1.5 - 0.4, 1e-12);
}

TEST(Fitness, ClappingHalves) {
  FitnessParams p;
  EXPECT_DOUBLE_EQ(total_fitness(1.6, true, 0.0, p), 0.8);
  EXPECT_DOUBLE_EQ(total_fitness(1.6, true, 0.2, p), 0.8 - 0.2);  // the penalty is not halved
}

TEST(Evaluation, FlapperScoresAboveGliderAndResultsRoundTrip) {
  const auto flapper = test::shipped_creature("medium", "flapper");
  const auto glider = test::shipped_creature("medium", "glider");
  EvalOptions o;
  o.fitness.eval_seconds = 10.0;
  const EvalResult f = evaluate_genome(flapper.genome, flapper.species, o);
  const EvalResult g = evaluate_genome(glider.genome, glider.species, o);
  EXPECT_EQ(f.end_reason, EndReason::kCompleted);
  EXPECT_NEAR(f.flight_time_s, 10.0, 1e-9);
  EXPECT_LT(g.flight_time_s, 10.0);
  EXPECT_GT(f.fitness, g.fitness);
  EXPECT_GT(f.speed_term, 0.8);  // the re-tuned flapper cruises at 0.83 V_mp
  EXPECT_EQ(f.morph_error, 0.0);
  EXPECT_TRUE(eval_result_from_json(eval_result_to_json(f), "rt") == f);
}

TEST(Evaluation, AFixedLaunchStartsEveryCreatureAtTheSpeciesHeight) {
  // The medium glider's wings are loaded 0.95 g/cm2, above the range's middle (0.65): eq. (14)
  // starts it at 14.6 m, a fixed launch at the species' 10 m.
  const auto glider = test::shipped_creature("medium", "glider");
  EvalOptions o;
  o.fitness.eval_seconds = 0.5;
  FlightSummary eq14, fixed;
  evaluate_genome(glider.genome, glider.species, o, -1e9, &eq14);
  // (The summary gives the centre of mass, millimetres off the central body placed there.)
  EXPECT_NEAR(eq14.altitude_start_m, glider.morphometrics.start_altitude_m, 0.01);
  EXPECT_GT(eq14.altitude_start_m, glider.species.start_height_m + 1.0);
  // The launch is the genome's (a run writes its own into each, Evolution's test below).
  Genome stamped = glider.genome;
  stamped.launch = Launch::kFixed;
  evaluate_genome(stamped, glider.species, o, -1e9, &fixed);
  EXPECT_NEAR(fixed.altitude_start_m, glider.species.start_height_m, 0.01);
  o.launch = Launch::kFixed;
  // Run files keep the choice; a file without it (every run before it) is eq. (14).
  EXPECT_EQ(eval_options_from_json(eval_options_to_json(o), "rt").launch, Launch::kFixed);
  Json old = eval_options_to_json(EvalOptions{});
  EXPECT_FALSE(old.contains("launch"));
  EXPECT_EQ(eval_options_from_json(old, "old").launch, Launch::kEq14);
}

// docs/RESULTS.md, "Lateral stability": the M1 of the level-launched runs flies the 120 s level
// only because nothing banks it. Launched banked 1 degree it spirals into the ground; H1 levels
// out and flies on.
TEST(Evaluation, ABankedLaunchShowsTheSpiralThatALevelOneHides) {
  const auto m1 = test::data_creature("level_bred_M1.json");
  const auto h1 = test::shipped_creature("heavy", "H1");
  EvalOptions o;
  o.fitness.eval_seconds = 120.0;
  FlightSummary level, banked, h1_banked;
  evaluate_genome(m1.genome, m1.species, o, -1e9, &level);
  EXPECT_EQ(level.end_reason, EndReason::kCompleted);
  o.launch_bank_deg = 1.0;
  const EvalResult r = evaluate_genome(m1.genome, m1.species, o, -1e9, &banked);
  EXPECT_EQ(banked.end_reason, EndReason::kCrashed);
  EXPECT_LT(r.flight_time_s, 90.0);
  evaluate_genome(h1.genome, h1.species, o, -1e9, &h1_banked);
  EXPECT_EQ(h1_banked.end_reason, EndReason::kCompleted);
  // Run files keep the bank; a file without it (every run before it) launches level.
  EXPECT_EQ(eval_options_from_json(eval_options_to_json(o), "rt").launch_bank_deg, 1.0);
  Json old = eval_options_to_json(EvalOptions{});
  EXPECT_FALSE(old.contains("launch_bank_deg"));
  EXPECT_EQ(eval_options_from_json(old, "old").launch_bank_deg, 0.0);
  old["launch_bank_deg"] = 120.0;
  EXPECT_THROW(eval_options_from_json(old, "bad"), InputError);
}

TEST(Evaluation, EarlyTerminationStopsAtAQuarterAndKeepsTheInterimFitness) {
  const auto glider = test::shipped_creature("medium", "glider");
  EvalOptions o;
  o.fitness.eval_seconds = 8.0;  // the glider lands after about 3.9 s
  const EvalResult full = evaluate_genome(glider.genome, glider.species, o);
  const EvalResult early = evaluate_genome(glider.genome, glider.species, o, 1e9);
  EXPECT_FALSE(full.early_terminated);
  EXPECT_TRUE(early.early_terminated);
  EXPECT_NEAR(early.flight_time_s, 2.0, 1e-9);
  EXPECT_LT(early.fitness, full.fitness);
  const EvalResult spared = evaluate_genome(glider.genome, glider.species, o, -1e9);
  EXPECT_TRUE(spared == full);
}

TEST(Evaluation, MorphologicalPenaltyStopsShrinkingWings) {
  // Shrinking the flapper's wings raises its wing loading past the species' 1.0 g/cm^2 and,
  // by eq. (14), its launch altitude: flight time alone would reward it; the penalty must not.
  const auto flapper = test::shipped_creature("medium", "flapper");
  Genome shrunk = flapper.genome;
  for (auto& s : shrunk.segments) s.length *= 0.5;
  const CreatureModel small_wings = develop(shrunk, flapper.species);
  ASSERT_GT(small_wings.morphometrics.wing_loading_g_cm2(), 1.2);
  ASSERT_GT(small_wings.morphometrics.start_altitude_m, flapper.morphometrics.start_altitude_m);
  EvalOptions o;
  o.fitness.eval_seconds = 10.0;
  const EvalResult a = evaluate_genome(flapper.genome, flapper.species, o);
  const EvalResult b = evaluate_genome(shrunk, flapper.species, o);
  EXPECT_GT(b.morph_error, 0.2);
  EXPECT_GT(a.fitness, b.fitness);
  o.fitness.morph_penalty = 0.0;
  const EvalResult unpenalised = evaluate_genome(shrunk, flapper.species, o);
  EXPECT_NEAR(unpenalised.fitness - b.fitness, b.morph_error, 1e-12);
}

}  // namespace
}  // namespace flyer

namespace flyer {
namespace {

// A hand-made trace: every step of a 40 s evaluation gives the same sample, good or poor.
bool trace_stops(const StepSample& sample, double threshold, int* steps_flown) {
  FitnessParams p;
  p.eval_seconds = 40.0;
  const double dt = 0.01;
  FitnessAccumulator acc(p, 1.0, 10.0, dt);
  const int decision = static_cast<int>(std::llround(p.eval_seconds * p.early_fraction / dt));
  const int total = static_cast<int>(std::llround(p.eval_seconds / dt));
  for (int step = 1; step <= total; ++step) {
    acc.add(sample);
    if (step == decision && stops_early(acc, step * dt, 0.0, threshold, p)) {
      *steps_flown = step;
      return true;
    }
  }
  *steps_flown = total;
  return false;
}

TEST(EarlyTermination, AHandMadeTraceUnderTheThresholdStopsAtAQuarter) {
  StepSample poor;  // slow, jerky, wasteful: every term of eq. (13) small
  poor.forward_speed = 0.5;
  poor.vertical_acceleration = -40.0;
  poor.angular_acceleration = 200.0;
  poor.torque_sum = 500.0;
  StepSample good;  // at V_mp, level, calm
  good.forward_speed = 10.0;
  // A population whose median penalty-free creature scored 1.4: threshold 0.28.
  FitnessParams p;
  const double threshold = early_threshold({1.4, 1.4, 1.5, -0.3, 1.2}, {0, 0, 0, 0.6, 0}, p);
  EXPECT_DOUBLE_EQ(threshold, 0.2 * 1.4);
  int flown = 0;
  EXPECT_TRUE(trace_stops(poor, threshold, &flown));
  EXPECT_EQ(flown, 1000);  // a quarter of 4000 steps
  EXPECT_FALSE(trace_stops(good, threshold, &flown));
  EXPECT_EQ(flown, 4000);
}

TEST(EarlyTermination, ThresholdIsPositiveWithPenalisedCreatures) {
  FitnessParams p;
  const std::vector<double> fitness = {-2.5, 0.3, 0.8, 1.1, -0.4};
  const std::vector<double> morph = {2.6, 0.0, 0.0, 0.0, 0.5};
  EXPECT_DOUBLE_EQ(early_threshold(fitness, morph, p), 0.2 * 0.8);
  // The SPEC's words: a fifth of the least, negative here, so nothing would ever stop.
  p.early_reference = EarlyReference::kLeast;
  EXPECT_LT(early_threshold(fitness, morph, p), 0.0);
  // Nobody without a penalty, or a reference that is not positive: no early termination.
  p.early_reference = EarlyReference::kPenaltyFreePercentile;
  EXPECT_EQ(early_threshold({-1.0, -2.0}, {1.0, 2.0}, p), -INFINITY);
  EXPECT_EQ(early_threshold({0.0, -2.0}, {0.0, 2.0}, p), -INFINITY);
}

}  // namespace
}  // namespace flyer
