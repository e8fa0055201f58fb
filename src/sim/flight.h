// Simulating a whole flight, optionally recording it (SPEC section 7).
#pragma once

#include <functional>

#include "model/creature_model.h"
#include "model/sim_options.h"
#include "recording/flight_summary.h"
#include "recording/recording.h"
#include "recording/recording_start.h"
#include "sim/flight_state.h"

namespace flyer {

/// What a flight's summary is made of, added up step by step.
class FlightTally {
 public:
  /// Starts at `state`'s launch.
  FlightTally(const CreatureModel& model, const FlightState& state);
  /// Adds the step `state` has just flown, which produced `sample`.
  void add(const FlightState& state, const StepSample& sample);
  /// The summary of the flight as it stands at `state`: a flight still going counts as
  /// completed, so after step N it is the summary of the same flight asked for N steps.
  FlightSummary summary(const FlightState& state) const;

 private:
  FlightSummary start_;
  double start_x_ = 0.0;
  double speed_sum_ = 0.0;
  bool flying_ = false;
};

/// Called after every step with the state, what the step produced and the tally so far;
/// returning false stops the flight there (the fitness's early termination). A flight flown
/// again from its launch (see simulate_flight) calls it from step 1 again: an observer that
/// adds up starts over when state.step() is 1.
using StepObserver = std::function<bool(const FlightState&, const StepSample&, const FlightTally&)>;

/// Flies `model` under `options` until the flight ends. If `recording` is not null it receives
/// the launch frame and one frame per step. Never throws for a creature that cannot fly: its
/// summary says `nonviable` or `crashed`. At the automatic sub-steps (options.substeps 0), a
/// flight that blows up (FlightState::blew_up) is flown again from its launch at twice the
/// count, as often as its integrator's rule says (SubstepRule::blow_up_doublings); the
/// summary and the recording say the count of the flight kept.
FlightSummary simulate_flight(const CreatureModel& model, const SimOptions& options,
                              FlightRecording* recording = nullptr,
                              const StepObserver& observer = nullptr);

/// Appends the state's current frame.
void record_frame(const CreatureModel& model, const FlightState& state, FlightRecording& recording);

}  // namespace flyer
