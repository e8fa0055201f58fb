#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/math.h"
#include "experiments/creature_table.h"
#include "experiments/disturbance.h"
#include "experiments/strouhal.h"
#include "model/development.h"
#include "model/species.h"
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

TEST(CreatureTable, ANameWithACommaAndQuotesStaysOneField) {
  CreatureRow row;
  row.name = "runs/a, b/\"M1\"";
  row.species = "medium";
  const std::vector<CsvRecord> back = parse_csv(creature_table_csv({row}), "table.csv");
  ASSERT_EQ(back.size(), 2u);
  ASSERT_EQ(back[1].fields.size(), back[0].fields.size());
  EXPECT_EQ(back[1].fields[0], row.name);
  EXPECT_EQ(back[1].fields[1], "medium");
}

TEST(CreatureTable, TheArticlesTablesReadWithTheirOwnLoadingAndSt) {
  const std::vector<CreatureRow> rows =
      read_article_creatures(asset_dir() / "data" / "article_creatures.csv");
  ASSERT_EQ(rows.size(), 12u);
  int per_species[3] = {0, 0, 0};
  for (const CreatureRow& r : rows) {
    EXPECT_TRUE(r.article) << r.name;
    EXPECT_EQ(r.source, "article");
    per_species[0] += r.species == "small";
    per_species[1] += r.species == "medium";
    per_species[2] += r.species == "heavy";
    ASSERT_TRUE(r.strouhal.has_value());
    // The article's loading is its mass over its area, to its three decimals.
    EXPECT_NEAR(r.morphometrics.wing_loading_g_cm2(),
                r.morphometrics.mass_kg / r.morphometrics.wing_area_m2 / 10.0, 0.0025)
        << r.name;
  }
  EXPECT_EQ(per_species[0], 4);
  EXPECT_EQ(per_species[1], 4);
  EXPECT_EQ(per_species[2], 4);
  // H1: 15.268 kg, 0.515 g/cm^2, 1.136 Hz, St 0.184 at 15 m/s.
  EXPECT_EQ(rows[0].name, "H1");
  EXPECT_DOUBLE_EQ(rows[0].morphometrics.mass_kg, 15.268);
  EXPECT_DOUBLE_EQ(rows[0].morphometrics.wing_loading_g_cm2(), 0.515);
  EXPECT_DOUBLE_EQ(rows[0].strouhal->frequency_hz, 1.136);
  EXPECT_DOUBLE_EQ(rows[0].strouhal->speed_m_s, 15.0);
  EXPECT_DOUBLE_EQ(rows[0].strouhal->st, 0.184);
  // In the CSV, the article's rows carry no flight.
  const std::vector<CsvRecord> back = parse_csv(creature_table_csv({rows[0]}), "table.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].fields.back(), "article");
  EXPECT_EQ(back[1].fields[back[1].fields.size() - 2], "");  // fitness
  EXPECT_EQ(back[1].fields[back[1].fields.size() - 3], "");  // end_reason
}

TEST(CreatureTable, ABrokenArticleTableNamesItsLineAndField) {
  const std::filesystem::path dir = test::temp_dir("article_table");
  const std::string header =
      "name,species,mass_kg,wing_area_m2,half_span_m,wing_loading_g_cm2,aspect_ratio,"
      "frequency_hz,average_speed_m_s,v_mp_m_s,strouhal_amplitude_m,strouhal_number\n";
  auto message = [&](const std::string& text) -> std::string {
    write_file_atomically(dir / "a.csv", text);
    try {
      read_article_creatures(dir / "a.csv");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(header + "H1,heavy,15,3,2.4,0.5,8,1.1,15,14,2.4,0.18\n"
                             "H2,heavy,16,3,2.8,0.5,10,fast,14,13.5,2.8,0.16\n")
                .find("a.csv: line 3: field frequency_hz: \"fast\" is not a positive number"),
            std::string::npos);
  EXPECT_NE(message(header + "H1,heavy,0,3,2.4,0.5,8,1.1,15,14,2.4,0.18\n")
                .find("line 2: field mass_kg: \"0\" is not a positive number"),
            std::string::npos);
  EXPECT_NE(message(header + "H1,heavy,15,3\n").find("line 2: 4 fields, expected 12"),
            std::string::npos);
  EXPECT_NE(message("name,species,mass\n").find("line 1: expected the header name,species,"),
            std::string::npos);
}

TEST(CreatureTable, TheArticlesRowsFollowTheLastRowOfTheirSpecies) {
  auto row = [](const std::string& name, const std::string& species, bool article) {
    CreatureRow r;
    r.name = name;
    r.species = species;
    r.article = article;
    return r;
  };
  const std::vector<CreatureRow> ours = {row("M1", "medium", false), row("M2", "medium", false),
                                         row("H1", "heavy", false), row("M9", "medium", false)};
  const std::vector<CreatureRow> article = {row("H1", "heavy", true), row("M1", "medium", true),
                                            row("S1", "small", true), row("M2", "medium", true)};
  std::string order;
  for (const CreatureRow& r : beside_article(ours, article))
    order += (r.article ? "a" : "") + r.name + " ";
  EXPECT_EQ(order, "M1 M2 H1 aH1 M9 aM1 aM2 ");
  const std::string md = creature_table_markdown(beside_article(ours, article));
  EXPECT_NE(md.find("| article M2 |"), std::string::npos);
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
  const CreatureModel m = test::data_creature("first_runs_M1.json");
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
  const CreatureModel m = test::data_creature("first_runs_M1.json");
  DisturbanceSpec spec;
  spec.axis = DisturbanceAxis::kPitchDown;
  spec.gravity = false;
  spec.after_steps = 50;
  EXPECT_LT(run_disturbance(m, spec).metrics["deviation_at_release_deg"].get<double>(), -2.0);
}

// Two hand-made flights of one body for measure_disturbance: both fly level along x at 10 m and
// 5 m/s; from the impulse at step kStart the disturbed one rolls (right wing down) by
// roll_deg(k), turns its heading by yaw_rate_deg per step and sinks linearly by `drop_m` over
// the window; both hold their nose `pitch_deg` up. Every metric has an answer worked out by hand.
constexpr int kStart = 100, kAfter = 200;
constexpr double kDt = 0.01;

FlightRecording one_body_flight(int frames, const std::function<double(int)>& roll_deg,
                                double yaw_rate_deg, double drop_m, double yaw0_deg = 0.0,
                                double pitch_deg = 0.0) {
  FlightRecording r;
  r.time_step_s = kDt;
  r.cycle_period_s = 0.5;
  r.bodies.push_back({"body", Side::kCentre, {}});
  r.right_tip = {0, Vec3(0, -1, 0)};
  r.left_tip = {0, Vec3(0, 1, 0)};
  for (int f = 0; f < frames; ++f) {
    const int k = std::max(0, f - kStart);
    const double z = 10.0 - drop_m * k / kAfter;
    const Quat q = Quat(Eigen::AngleAxisd(deg_to_rad(yaw0_deg + yaw_rate_deg * k), Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(deg_to_rad(-pitch_deg), Vec3::UnitY())) *
                   Quat(Eigen::AngleAxisd(deg_to_rad(roll_deg(k)), Vec3::UnitX()));
    r.time.push_back(f * kDt);
    r.com.insert(r.com.end(), {5.0 * f * kDt, 0.0, z});
    r.com_velocity.insert(r.com_velocity.end(), {5.0, 0.0, 0.0});
    r.poses.insert(r.poses.end(), {float(5.0 * f * kDt), 0.0f, float(z), float(q.w()), float(q.x()),
                                   float(q.y()), float(q.z())});
    r.aero_forces.insert(r.aero_forces.end(), {0.0f, 0.0f, 0.0f});
  }
  r.summary.end_reason = EndReason::kCompleted;
  return r;
}

DisturbanceSpec roll_spec() {
  DisturbanceSpec spec;
  spec.axis = DisturbanceAxis::kRoll;
  spec.torque = 100.0;
  spec.steps = 1;
  spec.after_steps = kAfter;
  return spec;
}

// 2 degrees a step up to 20 at step 10, back to 0 at step 60.
double roll_and_return(int k) {
  return k <= 10 ? 2.0 * k : std::max(0.0, 20.0 * (60 - k) / 50.0);
}

TEST(Disturbance, MetricsOfAHandMadeRollAreTheWorkedOutOnes) {
  const int frames = kStart + kAfter + 1;
  const FlightRecording level = one_body_flight(
      frames, [](int) { return 0.0; }, 0.0, 0.0);
  const DisturbanceResult r = measure_disturbance(
      roll_spec(), kStart, kDt, one_body_flight(frames, roll_and_return, 0.0, 3.0), level);
  ASSERT_EQ(r.profile.size(), std::size_t(kAfter + 1));
  EXPECT_NEAR(r.metrics["deviation_at_release_deg"].get<double>(), 2.0, 1e-4);
  EXPECT_NEAR(r.metrics["peak_deviation_deg"].get<double>(), 20.0, 1e-4);
  EXPECT_EQ(r.metrics["peak_step"].get<int>(), 10);
  // Within 10% of the 20 degree peak (2 degrees) from step 55 on.
  EXPECT_NEAR(r.metrics["return_within_10pct_s"].get<double>(), 0.55, 1e-12);
  EXPECT_NEAR(r.metrics["altitude_lost_m"].get<double>(), 3.0, 1e-6);
  EXPECT_NEAR(r.metrics["heading_change_deg"].get<double>(), 0.0, 1e-3);
  // Back to level from step 55 of 200, 3 m lower: it levels out, whatever height it lost.
  EXPECT_EQ(r.metrics["path"].get<std::string>(), "levels_out");
  EXPECT_FALSE(r.metrics["crashed"].get<bool>());
  EXPECT_NEAR(r.profile[30].deviation_deg, 12.0, 1e-4);
}

// The roll of a creature that levels out on a new heading, nose up: its bank angle is back,
// though its attitude is not the undisturbed one (turned 100 degrees, a rotation about its
// forward axis would count a third of that turn).
TEST(Disturbance, ARollIsTheBankAngleWhateverTheHeading) {
  const int frames = kStart + kAfter + 1;
  const FlightRecording level = one_body_flight(
      frames, [](int) { return 0.0; }, 0.0, 0.0, 0.0, 20.0);
  const FlightRecording turned = one_body_flight(frames, roll_and_return, 0.5, 0.0, 0.0, 20.0);
  const DisturbanceResult r = measure_disturbance(roll_spec(), kStart, kDt, turned, level);
  EXPECT_NEAR(r.profile[30].deviation_deg, 12.0, 1e-4);
  EXPECT_NEAR(r.metrics["peak_deviation_deg"].get<double>(), 20.0, 1e-4);
  // Within 2 degrees from step 55 on, where the roll is 2 degrees to the float of the poses.
  EXPECT_NEAR(r.metrics["return_within_10pct_s"].get<double>(), 0.555, 0.0051);
  EXPECT_NEAR(r.metrics["heading_change_deg"].get<double>(), 100.0, 1e-3);
}

TEST(Disturbance, HeadingChangeIsTheTurnSummedOverTheWindow) {
  // Half a degree a step for 200 steps: 100 degrees, through the +-180 wrap of the yaw angle
  // when it starts at 120 (the sum must not jump by 360).
  const int frames = kStart + kAfter + 1;
  const FlightRecording level = one_body_flight(
      frames, [](int) { return 0.0; }, 0.0, 0.0);
  FlightRecording turning = one_body_flight(
      frames, [](int) { return 0.0; }, 0.5, 1.0, 120.0);
  const DisturbanceResult r = measure_disturbance(roll_spec(), kStart, kDt, turning, level);
  EXPECT_NEAR(r.metrics["heading_change_deg"].get<double>(), 100.0, 1e-3);
  EXPECT_EQ(r.metrics["path"].get<std::string>(), "flat_spiral");  // 1 m of 10 is kept height
}

// Level again only in the window's last tenth: a swing through level, not levelling out.
TEST(Disturbance, ARollBackOnlyAtTheWindowsEndIsNoLevellingOut) {
  const int frames = kStart + kAfter + 1;
  const FlightRecording level = one_body_flight(
      frames, [](int) { return 0.0; }, 0.0, 0.0);
  const auto late = [](int k) { return k < kAfter * 9 / 10 ? 20.0 : 0.0; };
  const DisturbanceResult r =
      measure_disturbance(roll_spec(), kStart, kDt, one_body_flight(frames, late, 0.0, 0.0), level);
  EXPECT_NEAR(r.metrics["return_within_10pct_s"].get<double>(), kAfter * 9 / 10 * kDt, 1e-12);
  EXPECT_EQ(r.metrics["path"].get<std::string>(), "flat_spiral");
}

TEST(Disturbance, AFlightThatEndsEarlyIsACrashWithNoReturn) {
  const int frames = kStart + kAfter + 1;
  const FlightRecording level = one_body_flight(
      frames, [](int) { return 0.0; }, 0.0, 0.0);
  FlightRecording fell = one_body_flight(kStart + 40, roll_and_return, 0.0, 0.0);
  fell.summary.end_reason = EndReason::kCrashed;
  const DisturbanceResult r = measure_disturbance(roll_spec(), kStart, kDt, fell, level);
  EXPECT_EQ(r.metrics["path"].get<std::string>(), "crash");
  EXPECT_TRUE(r.metrics["crashed"].get<bool>());
  EXPECT_TRUE(r.metrics["return_within_10pct_s"].is_null());
  EXPECT_NEAR(r.metrics["flown_after_impulse_s"].get<double>(), 0.39, 1e-12);
  EXPECT_THROW(measure_disturbance(roll_spec(), kStart, kDt,
                                   one_body_flight(kStart, roll_and_return, 0.0, 0.0), level),
               InputError);
}

TEST(Disturbance, RollPathRuleSplitsAtAQuarterOfTheStartingHeight) {
  EXPECT_EQ(classify_roll_path(true, false, 0.0, 10.0), RollPath::kCrash);
  EXPECT_EQ(classify_roll_path(false, false, 2.5, 10.0), RollPath::kFlatSpiral);
  EXPECT_EQ(classify_roll_path(false, false, 2.51, 10.0), RollPath::kFallingSpiral);
  EXPECT_EQ(classify_roll_path(false, false, -4.0, 10.0), RollPath::kFlatSpiral);  // it climbed
  EXPECT_STREQ(roll_path_name(RollPath::kFallingSpiral), "falling_spiral");
}

TEST(Disturbance, ARollThatComesBackLevelLevelsOutUnlessItCrashed) {
  EXPECT_EQ(classify_roll_path(false, true, 0.0, 10.0), RollPath::kLevelsOut);
  EXPECT_EQ(classify_roll_path(false, true, 6.0, 10.0), RollPath::kLevelsOut);
  EXPECT_EQ(classify_roll_path(true, true, 0.0, 10.0), RollPath::kCrash);
  EXPECT_STREQ(roll_path_name(RollPath::kLevelsOut), "levels_out");
}

// Pinned outcome of the first runs' M1 (tests/data; a converged 45 s flyer, shipped until the
// article runs replaced it) rolled by 100 N m for one step. A change of the physics or of the
// experiment moves these on purpose, and then the pins are updated with the reason in the commit.
TEST(Disturbance, RollOfTheFirstRunsM1IsPinned) {
  const CreatureModel m = test::data_creature("first_runs_M1.json");
  DisturbanceSpec spec = roll_spec();
  spec.after_steps = 500;
  const DisturbanceResult r = run_disturbance(m, spec);
  // 100 N m is the smallest of Fig. 21's torques, meant for the heavy species: it throws the
  // 1.75 kg M1 over (4.7 degrees at release) and it crashes. Pinned at the corrected default
  // (6 sub-steps; 4.42 degrees at issue 10's 11: a torque held over a step of n sub-steps
  // turns the body by (n + 1) / 2n of its exact half alpha dt^2).
  EXPECT_EQ(r.metrics["path"].get<std::string>(), "crash");
  EXPECT_EQ(r.metrics["crashed"].get<bool>(), true);
  EXPECT_NEAR(r.metrics["deviation_at_release_deg"].get<double>(), 4.74124988, 1e-6);
  EXPECT_EQ(fnv1a(encode_recording(r.disturbed)), 2158328868702697185ULL);
}

// The figures disturb a creature after flyer disturb's 2 s of steady flight when it flies
// that long (the article's Figs. 18-22 are of cruising creatures), and a poor flyer at 0.3 of
// its flight, before it crashes.
TEST(Disturbance, SettlesTwoSecondsBeforeTheImpulseUnlessTheCreatureCrashesFirst) {
  EXPECT_EQ(settle_before_impulse_s(test::shipped_creature("medium", "M1"), 0, true), 2.0);
  EXPECT_EQ(settle_before_impulse_s(test::shipped_creature("medium", "M1"), 0, false), 2.0);
  // The first runs' H1 crashes at 3.3 s under converged physics.
  const CreatureModel h1 = test::data_creature("coarse_step_H1.json");
  SimOptions o;
  o.seconds = 10.0;
  const double flown = simulate_flight(h1, o).flight_time_s;
  ASSERT_LT(flown, 2.0 / 0.3);
  EXPECT_DOUBLE_EQ(settle_before_impulse_s(h1, 0, true), 0.3 * flown);
}

// docs/RESULTS.md, "Lateral stability": a roll 10,000 times smaller than the article's smallest
// grows on the level-bred M1 (tests/data/genomes/level_bred_M1.json) into a spiral that
// crashes it (its 120 s cruise needs the mirror symmetry of an undisturbed flight), and dies
// away on the shipped M1, bred with a banked launch; H1 damps even the article's 100 N m away.
double roll_deg_at(const FlightRecording& r, int frame) {
  return rad_to_deg(attitude_of(r.orientation(frame, 0)).roll);
}

TEST(Disturbance, ATinyRollCrashesTheLevelBredM1AndDiesAwayOnTheShippedM1AndH1) {
  DisturbanceSpec spec = roll_spec();
  spec.torque = 0.01;
  spec.after_steps = 11800;  // to 120 s at M1's 10 ms step
  const DisturbanceResult m1 = run_disturbance(test::data_creature("level_bred_M1.json"), spec);
  EXPECT_LT(m1.metrics["deviation_at_release_deg"].get<double>(), 0.001);
  EXPECT_EQ(m1.metrics["crashed"].get<bool>(), true);
  EXPECT_GT(m1.metrics["peak_deviation_deg"].get<double>(), 30.0);
  EXPECT_EQ(m1.undisturbed.summary.end_reason, EndReason::kCompleted);
  const DisturbanceResult bred = run_disturbance(test::shipped_creature("medium", "M1"), spec);
  EXPECT_EQ(bred.metrics["crashed"].get<bool>(), false);
  EXPECT_LT(std::abs(bred.metrics["peak_deviation_deg"].get<double>()), 1.0);

  spec.torque = 100.0;
  spec.after_steps = 5900;  // to 120 s at H1's 20 ms step
  const DisturbanceResult h1 = run_disturbance(test::shipped_creature("heavy", "H1"), spec);
  EXPECT_EQ(h1.metrics["crashed"].get<bool>(), false);
  const int impulse = h1.metrics["impulse_step"].get<int>();
  const double early = std::abs(roll_deg_at(h1.disturbed, impulse + 10));
  EXPECT_GT(early, 1.0);
  EXPECT_LT(std::abs(roll_deg_at(h1.disturbed, h1.disturbed.frame_count() - 1)), 0.001 * early);
}

}  // namespace
}  // namespace flyer
