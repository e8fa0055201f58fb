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

/// Called after every step with the state and what the step produced; returning false stops
/// the flight there (the fitness's early termination).
using StepObserver = std::function<bool(const FlightState&, const StepSample&)>;

/// Flies `model` under `options` until the flight ends. If `recording` is not null it receives
/// the launch frame and one frame per step. Never throws for a creature that cannot fly: its
/// summary says `nonviable` or `crashed`.
FlightSummary simulate_flight(const CreatureModel& model, const SimOptions& options,
                              FlightRecording* recording = nullptr,
                              const StepObserver& observer = nullptr);

/// Appends the state's current frame.
void record_frame(const CreatureModel& model, const FlightState& state, FlightRecording& recording);

}  // namespace flyer
