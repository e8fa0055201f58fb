// The physics sub-step's integrator (src/model/sim_options.h, Integrator): what each one
// sets, how files name it, that the corrected and midpoint steps are the more accurate at
// equal cost, and
// that the automatic rule flies a blown-up flight again at twice the sub-steps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "evolve/evaluation.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/substeps.h"
#include "recording/recording.h"
#include "sim/flight.h"
#include "test_helpers.h"

namespace flyer {
namespace {

using test::data_creature;
using test::shipped_creature;

TEST(Integrator, CorrectedIsTheDefaultAndMidpointAddsMidStepForces) {
  EXPECT_EQ(SimOptions{}.integrator, Integrator::kCorrected);
  EXPECT_EQ(EvalOptions{}.integrator, Integrator::kCorrected);
  const StepTerms corrected = step_terms(Integrator::kCorrected);
  EXPECT_FALSE(corrected.midstep_forces);
  EXPECT_EQ(corrected.erp, 1.0);
  EXPECT_FALSE(corrected.finite_rotation);
  EXPECT_FALSE(corrected.project_joints);
  EXPECT_TRUE(corrected.gyroscopic);
  StepTerms mid = step_terms(Integrator::kMidpoint);
  EXPECT_TRUE(mid.midstep_forces);
  mid.midstep_forces = false;
  EXPECT_EQ(mid, corrected);
  // The explicit step is issue 10's: ODE's defaults and forces from the sub-step's start.
  const StepTerms old = step_terms(Integrator::kExplicit);
  EXPECT_FALSE(old.midstep_forces);
  EXPECT_EQ(old.erp, 0.2);
  EXPECT_FALSE(old.finite_rotation);
  EXPECT_EQ(StepTerms{}, old);
}

TEST(Integrator, FilesNameItAndFilesWithoutItWereFlownExplicit) {
  SimOptions o;
  const Json j = sim_options_to_json(o);
  EXPECT_EQ(j["integrator"], "corrected");
  EXPECT_EQ(sim_options_from_json(j, "t").integrator, Integrator::kCorrected);
  o.integrator = Integrator::kMidpoint;
  EXPECT_EQ(sim_options_from_json(sim_options_to_json(o), "t").integrator, Integrator::kMidpoint);
  o.integrator = Integrator::kExplicit;
  EXPECT_FALSE(sim_options_to_json(o).contains("integrator"));  // the bytes of old files
  EXPECT_EQ(sim_options_from_json(sim_options_to_json(o), "t").integrator, Integrator::kExplicit);
  Json old = sim_options_to_json(SimOptions{});
  old.erase("integrator");
  EXPECT_EQ(sim_options_from_json(old, "t").integrator, Integrator::kExplicit);
  Json bad = sim_options_to_json(SimOptions{});
  bad["integrator"] = "rk4";
  EXPECT_THROW(sim_options_from_json(bad, "t"), InputError);

  // A run's evaluation options: a config made before the integrator existed resumes explicit.
  Json eval = eval_options_to_json(EvalOptions{});
  EXPECT_EQ(eval["integrator"], "corrected");
  eval.erase("integrator");
  EXPECT_EQ(eval_options_from_json(eval, "t").integrator, Integrator::kExplicit);
}

TEST(Integrator, StudyTermsRoundTripThroughTheRecordingsOptions) {
  SimOptions o;
  StepTerms t;
  t.midstep_forces = true;
  t.erp = 0.8;
  t.project_joints = true;
  t.gyroscopic = false;
  o.terms = t;
  const SimOptions back = sim_options_from_json(sim_options_to_json(o), "t");
  ASSERT_TRUE(back.terms.has_value());
  EXPECT_EQ(*back.terms, t);
  EXPECT_EQ(back.resolved_terms(), t);
  EXPECT_FALSE(sim_options_from_json(sim_options_to_json(SimOptions{}), "t").terms.has_value());
  Json bad = sim_options_to_json(o);
  bad["terms"]["erp"] = 1.5;
  EXPECT_THROW(sim_options_from_json(bad, "t"), InputError);
  // A terms object missing a term is refused, naming it, rather than read as false.
  Json partial = sim_options_to_json(o);
  partial["terms"].erase("gyroscopic");
  try {
    sim_options_from_json(partial, "t");
    ADD_FAILURE() << "a terms object without gyroscopic was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("terms.gyroscopic"), std::string::npos) << e.what();
  }
}

FlightSummary fly(const CreatureModel& m, double seconds, int substeps, Integrator integrator) {
  SimOptions o;
  o.seconds = seconds;
  o.substeps = substeps;
  o.integrator = integrator;
  return simulate_flight(m, o);
}

// The error budget of docs/RESULTS.md in one case: the M1 of the level-launched runs
// (tests/data/genomes/level_bred_M1.json) over 20 s at two sub-steps against the
// explicit step at 48 (four times its automatic 12), the reference. The joint correction
// halves the altitude's error; forces at mid-step halve the speed's too.
TEST(Integrator, CorrectedAndMidpointAtTwoSubstepsAreCloserToTheFineFlightThanExplicit) {
  const CreatureModel m = test::data_creature("level_bred_M1.json");
  const FlightSummary fine = fly(m, 20.0, 48, Integrator::kExplicit);
  ASSERT_EQ(fine.end_reason, EndReason::kCompleted);
  auto errors = [&](Integrator i) {
    const FlightSummary s = fly(m, 20.0, 2, i);
    EXPECT_EQ(s.end_reason, EndReason::kCompleted);
    return std::pair(std::abs(s.altitude_end_m - fine.altitude_end_m),
                     std::abs(s.mean_speed_m_s - fine.mean_speed_m_s));
  };
  const auto [expl_altitude, expl_speed] = errors(Integrator::kExplicit);
  const auto [corrected_altitude, corrected_speed] = errors(Integrator::kCorrected);
  const auto [mid_altitude, mid_speed] = errors(Integrator::kMidpoint);
  EXPECT_LT(corrected_altitude, 0.5 * expl_altitude) << corrected_altitude << " " << expl_altitude;
  EXPECT_LT(corrected_speed, expl_speed) << corrected_speed << " vs " << expl_speed;
  EXPECT_LT(mid_altitude, 0.5 * expl_altitude) << mid_altitude << " vs " << expl_altitude;
  EXPECT_LT(mid_speed, 0.5 * expl_speed) << mid_speed << " vs " << expl_speed;
}

// tests/data/genomes/blows_up_small.json (a random small genome of the convergence study)
// dives and blows up within 2 s at 1, 2 and 4 corrected sub-steps and crashes at 8.
TEST(Integrator, AutomaticFlightThatBlowsUpIsFlownAgainAtTwiceTheSubsteps) {
  const CreatureModel m = data_creature("blows_up_small.json");
  ASSERT_TRUE(m.viable);
  ASSERT_EQ(substep_needs(m, Integrator::kCorrected).substeps, 1);
  for (int n : {1, 2, 4}) {
    const FlightSummary s = fly(m, 5.0, n, Integrator::kCorrected);
    EXPECT_TRUE(s.blew_up) << n;
    EXPECT_EQ(s.end_reason, EndReason::kNonviable) << n;
  }
  SimOptions o;
  o.seconds = 5.0;
  FlightRecording r;
  const FlightSummary automatic = simulate_flight(m, o, &r);
  EXPECT_FALSE(automatic.blew_up);
  EXPECT_EQ(automatic.end_reason, EndReason::kCrashed);
  EXPECT_EQ(automatic.substeps, 8);
  EXPECT_EQ(r.options["substeps"], 8);              // the recording says the count flown
  EXPECT_EQ(r.frame_count(), automatic.steps + 1);  // started over: one launch frame
  const FlightSummary eight = fly(m, 5.0, 8, Integrator::kCorrected);
  EXPECT_EQ(automatic.steps, eight.steps);
  EXPECT_EQ(automatic.altitude_end_m, eight.altitude_end_m);

  // The evaluation starts its fitness over too: the same as evaluating at 8 sub-steps.
  EvalOptions how;
  how.fitness.eval_seconds = 5.0;
  EvalOptions at8 = how;
  at8.substeps = 8;
  const EvalResult a = evaluate_genome(m.genome, m.species, how);
  const EvalResult b = evaluate_genome(m.genome, m.species, at8);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.flight_time_s, 2.0);

  // The explicit step's rule (issue 10's) never flies again: old runs stay as they were.
  SimOptions old = o;
  old.integrator = Integrator::kExplicit;
  const FlightSummary explicit_auto = simulate_flight(m, old);
  EXPECT_EQ(explicit_auto.substeps, substep_needs(m, Integrator::kExplicit).substeps);
  EXPECT_TRUE(explicit_auto.blew_up);
}

}  // namespace
}  // namespace flyer
