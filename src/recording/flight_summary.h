// How a flight went, in a few numbers.
#pragma once

#include <string>

#include "core/json_fields.h"

namespace flyer {

/// The three ways a flight ends (SPEC section 7).
enum class EndReason {
  kCompleted,  ///< Flew the whole requested time.
  kCrashed,    ///< The central body's centre of mass reached altitude 0.
  kNonviable,  ///< Not viable at development, a non-finite state, or a body above max speed.
};

inline constexpr EnumName<EndReason> kEndReasonNames[] = {{EndReason::kCompleted, "completed"},
                                                          {EndReason::kCrashed, "crashed"},
                                                          {EndReason::kNonviable, "nonviable"}};

/// "completed", "crashed" or "nonviable".
const char* end_reason_name(EndReason reason);
/// The reason named `name`; throws InputError for another name.
EndReason end_reason_from_name(const std::string& name);

/// A flight's outcome.
struct FlightSummary {
  EndReason end_reason = EndReason::kCompleted;
  std::string detail;             ///< Why it ended early, in words (empty when completed).
  int steps = 0;                  ///< Steps flown.
  double flight_time_s = 0.0;     ///< steps * dt.
  double mean_speed_m_s = 0.0;    ///< Mean forward speed (along +x) of the centre of mass.
  double v_mp_m_s = 0.0;          ///< Minimum-power speed of the creature.
  double altitude_start_m = 0.0;  ///< Centre-of-mass altitude at launch.
  double altitude_end_m = 0.0;    ///< At the end.
  double altitude_min_m = 0.0;    ///< Lowest along the way.
  double distance_m = 0.0;        ///< Forward distance covered (m).
  bool clapped = false;           ///< The wings crossed the plane of symmetry at some step.
  int substeps = 1;               ///< Physics sub-steps per recorded step it was flown with.
  /// Ended in a sub-step (FlightState::blew_up); in memory only, files say it in `detail`.
  bool blew_up = false;
};

/// The summary as JSON (the object `flyer simulate --json` prints).
Json flight_summary_to_json(const FlightSummary& summary);
/// Reads a summary written by flight_summary_to_json.
FlightSummary flight_summary_from_json(const Json& json, const std::string& source);

}  // namespace flyer
