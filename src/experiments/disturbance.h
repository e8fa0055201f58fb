// The disturbance experiments of SPEC section 11: a pitch or roll torque impulse on the central
// body during steady flight, against the same flight undisturbed.
#pragma once

#include <string>
#include <vector>

#include "core/json_fields.h"
#include "model/creature_model.h"
#include "recording/recording.h"

namespace flyer {

enum class DisturbanceAxis { kPitchUp, kPitchDown, kRoll };

struct DisturbanceSpec {
  DisturbanceAxis axis = DisturbanceAxis::kPitchUp;
  double torque = 10.0;    ///< N m, about the body's lateral axis (pitch) or forward axis (roll).
  int steps = 10;          ///< How many steps it acts.
  double settle_s = 2.0;   ///< Steady flight before the impulse (s).
  int after_steps = 2000;  ///< Steps recorded after the impulse starts.
  bool gravity = true;
  int substeps = 0;  ///< Physics sub-steps per step (0: the automatic rule).
};

/// One profile row: the disturbed and the undisturbed flight at the same step.
struct ProfileRow {
  int step = 0;  ///< From the impulse's first step.
  double time_s = 0.0;
  /// Pitch: the disturbed body's rotation away from the undisturbed one about its lateral
  /// axis (nose up positive); roll: the disturbed bank angle minus the undisturbed one (right
  /// wing down positive, whatever the heading), degrees.
  double deviation_deg = 0.0;
  struct State {
    double altitude_m, pitch_deg, roll_deg, yaw_deg, speed_m_s;
    Vec3 com, tip_right, tip_left;
  } disturbed, undisturbed;
};

struct DisturbanceResult {
  DisturbanceSpec spec;
  FlightRecording disturbed;
  FlightRecording undisturbed;
  std::vector<ProfileRow> profile;
  /// deviation_at_release_deg (when the torque stops), peak_deviation_deg and peak_step over
  /// the window, return_within_10pct_s (from the impulse until the deviation stays within 10%
  /// of its peak; null if never), altitude_lost_m (undisturbed minus disturbed at the end),
  /// crashed, and for a roll heading_change_deg and path (levels_out, flat_spiral, falling_spiral,
  /// crash).
  Json metrics;
};

/// The torque vector in the body frame: pitch up turns the nose up (about -l), roll turns the
/// right wing down (about +f).
Vec3 disturbance_torque(const DisturbanceSpec& spec);

/// The steady flight a disturbance of this creature can have before its impulse (s): `settle_s`
/// (flyer disturb's 2 s by default) for a creature that flies at least settle_s / 0.3, else 0.3
/// of what it flies, so that a poor flyer is disturbed before it crashes (the figures).
double settle_before_impulse_s(const CreatureModel& model, int substeps, bool gravity,
                               double settle_s = 2.0);

/// Flies the creature twice, with and without the impulse, and measures the response.
DisturbanceResult run_disturbance(const CreatureModel& model, const DisturbanceSpec& spec);

/// The response measured from two flights already flown, `disturbed` having received the
/// impulse of `spec` from step `impulse_step` on (steps of `time_step_s`). InputError unless
/// both reach that step.
DisturbanceResult measure_disturbance(const DisturbanceSpec& spec, int impulse_step,
                                      double time_step_s, FlightRecording disturbed,
                                      FlightRecording undisturbed);

/// The path after a roll: a crash; levelling out (the bank comes back within 10% of its peak
/// and stays there for the last quarter of the window at least: the article's "stabilises",
/// whatever height it lost); else a falling spiral (more than a quarter of the starting height
/// lost against the undisturbed flight) or a flat spiral.
enum class RollPath { kFlatSpiral, kFallingSpiral, kCrash, kLevelsOut };
inline constexpr EnumName<RollPath> kRollPathNames[] = {
    {RollPath::kFlatSpiral, "flat_spiral"},
    {RollPath::kFallingSpiral, "falling_spiral"},
    {RollPath::kCrash, "crash"},
    {RollPath::kLevelsOut, "levels_out"}};
const char* roll_path_name(RollPath path);
RollPath classify_roll_path(bool crashed, bool levelled, double altitude_lost_m,
                            double start_altitude_m);

/// profile.csv: step, time and the two flights' altitude, pitch, roll, yaw, speed, centre of
/// mass and wingtips.
std::string profile_csv(const DisturbanceResult& result);

}  // namespace flyer
