// A flight recording as a NumPy archive: the arrays tools/flyer_rec.py reads (docs/FORMATS.md).
#pragma once

#include <string>

#include "recording/recording.h"

namespace flyer {

/// The .npz bytes of `r`: time, com, com_velocity (f8); body_position, body_quaternion,
/// membrane_vertices, tail_vertices, joint_angle, joint_torque, aero_force (f4); metadata_json
/// (u1, the recording's metadata block as UTF-8 JSON).
std::string recording_to_npz(const FlightRecording& r);

}  // namespace flyer
