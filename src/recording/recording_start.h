// The parts of a recording that come from the creature model alone (no ODE): its static
// description, and a one-frame recording of the neutral pose for line-ups.
#pragma once

#include "model/creature_model.h"
#include "model/sim_options.h"
#include "recording/recording.h"

namespace flyer {

/// The static part of a recording (creature, options, shapes) for `model`; no frames.
FlightRecording start_recording(const CreatureModel& model, const SimOptions& options);

/// A recording of one frame: the creature at its neutral pose with the creature frame's origin
/// at `origin`, at rest. What `flyer lineup` draws.
FlightRecording neutral_recording(const CreatureModel& model, const Vec3& origin = Vec3::Zero());

}  // namespace flyer
