#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "experiments/disturbance.h"
#include "experiments/strouhal.h"
#include "model/development.h"
#include "recording/recording_start.h"
#include "sim/flight.h"
#include "test_helpers.h"

namespace flyer {
namespace {

// A recording written by hand: the centre of mass moves forward at U, the right wingtip bobs
// about it as a sine of frequency f and peak-to-peak amplitude A.
FlightRecording synthetic(double f, double A, double U, double seconds, double dt) {
  FlightRecording r;
  r.time_step_s = dt;
  r.cycle_period_s = 1.0 / f;
  r.bodies.push_back({"tip", Side::kRight, {}});
  r.right_tip = {0, Vec3::Zero()};
  r.left_tip = {0, Vec3::Zero()};
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    r.time.push_back(t);
    r.com.insert(r.com.end(), {U * t, 0.0, 10.0});
    r.com_velocity.insert(r.com_velocity.end(), {U, 0.0, 0.0});
    const double z = 10.0 + 0.5 * A * std::sin(2.0 * kPi * f * t);
    r.poses.insert(r.poses.end(), {float(U * t), -1.0f, float(z), 1.0f, 0.0f, 0.0f, 0.0f});
    r.aero_forces.insert(r.aero_forces.end(), {0.0f, 0.0f, 0.0f});
  }
  return r;
}

TEST(Strouhal, SyntheticFlightGivesItsNumber) {
  // f = 2 Hz sampled at 200 Hz: every peak and trough falls on a sample.
  const double f = 2.0, A = 0.4, U = 8.0;
  const StrouhalResult s = strouhal_number(synthetic(f, A, U, 10.0, 0.005), 2.0);
  EXPECT_DOUBLE_EQ(s.frequency_hz, 2.0);
  EXPECT_NEAR(s.amplitude_m, A, 1e-6);  // positions are stored as 32-bit floats
  EXPECT_DOUBLE_EQ(s.speed_m_s, U);
  EXPECT_NEAR(s.st, f * A / U, 1e-6);
  EXPECT_EQ(s.cycles, 16);
}

TEST(Strouhal, TooShortAFlightIsRefused) {
  EXPECT_THROW(strouhal_number(synthetic(2.0, 0.4, 8.0, 2.2, 0.005), 2.0), InputError);
}

TEST(Disturbance, PitchUpWithoutGravityTurnsTheNoseUpAndTheTwinIsUntouched) {
  const CreatureModel m = test::shipped_creature("medium", "M1");
  DisturbanceSpec spec;
  spec.axis = DisturbanceAxis::kPitchUp;
  spec.torque = 10.0;
  spec.steps = 10;
  spec.gravity = false;
  spec.after_steps = 300;
  const DisturbanceResult r = run_disturbance(m, spec);
  const int start = r.metrics["impulse_step"].get<int>();
  ASSERT_EQ(start, 200);
  // Before the impulse the two flights are the same flight, bit for bit.
  for (int f = 0; f <= start; ++f) {
    ASSERT_EQ(r.disturbed.com_at(f), r.undisturbed.com_at(f)) << f;
  }
  // The twin is the plain flight with the same options: no impulse touched it.
  SimOptions o;
  o.gravity = false;
  o.seconds = (start + spec.after_steps) * m.species.time_step_s;
  FlightRecording plain;
  simulate_flight(m, o, &plain);
  EXPECT_EQ(plain.poses, r.undisturbed.poses);
  // A 10 N m pitch-up torque for 10 steps turns the nose up by degrees, not hundredths.
  const double release = r.metrics["deviation_at_release_deg"].get<double>();
  EXPECT_GT(release, 2.0);
  // The metrics are read off the profile.
  const ProfileRow& row = r.profile[spec.steps];
  EXPECT_NEAR(release, row.deviation_deg, 1e-12);
  const int peak_step = r.metrics["peak_step"].get<int>();
  const ProfileRow& peak = r.profile[peak_step];
  EXPECT_NEAR(r.metrics["peak_deviation_deg"].get<double>(), peak.deviation_deg, 1e-12);
  for (const ProfileRow& p : r.profile) {
    EXPECT_LE(std::abs(p.deviation_deg),
              std::abs(r.metrics["peak_deviation_deg"].get<double>()) + 1e-9);
  }
  EXPECT_NEAR(r.profile[0].deviation_deg, 0.0, 1e-9);  // the state before the impulse acts
  EXPECT_EQ(r.metrics["crashed"].get<bool>(), false);
  const ProfileRow& last = r.profile.back();
  EXPECT_NEAR(r.metrics["altitude_lost_m"].get<double>(),
              last.undisturbed.altitude_m - last.disturbed.altitude_m, 1e-12);
}

TEST(Disturbance, PitchDownTurnsTheNoseDown) {
  const CreatureModel m = test::shipped_creature("medium", "M1");
  DisturbanceSpec spec;
  spec.axis = DisturbanceAxis::kPitchDown;
  spec.gravity = false;
  spec.after_steps = 50;
  EXPECT_LT(run_disturbance(m, spec).metrics["deviation_at_release_deg"].get<double>(), -2.0);
}

TEST(Disturbance, RollClassifiesThePath) {
  const CreatureModel m = test::shipped_creature("heavy", "H1");
  DisturbanceSpec spec;
  spec.axis = DisturbanceAxis::kRoll;
  spec.torque = 100.0;
  spec.steps = 1;
  spec.after_steps = 500;
  const DisturbanceResult r = run_disturbance(m, spec);
  const std::string path = r.metrics["path"].get<std::string>();
  EXPECT_TRUE(path == "flat_spiral" || path == "falling_spiral" || path == "crash") << path;
  EXPECT_EQ(path == "crash", r.metrics["crashed"].get<bool>());
  EXPECT_GT(r.metrics["deviation_at_release_deg"].get<double>(), 0.0);  // right wing down
}

}  // namespace
}  // namespace flyer
