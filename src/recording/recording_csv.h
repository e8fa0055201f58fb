// Exporting a recording's trajectories as CSV.
#pragma once

#include <string>

#include "recording/recording.h"

namespace flyer {

/// One row per frame: time_s, centre of mass (com_x_m, com_y_m, com_z_m), its velocity
/// (com_vx_m_s, ...), speed_m_s, forward_speed_m_s, the central body's roll_deg, pitch_deg,
/// yaw_deg, both wingtips (tip_r_x_m ... tip_l_z_m), then each DOF's angle (<dof>_deg) and
/// motor torque (<dof>_torque_n_m).
std::string recording_to_csv(const FlightRecording& recording);

}  // namespace flyer
