#include "recording/recording_csv.h"

#include <cstdio>

namespace flyer {
namespace {

void add(std::string& out, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.9g", x);
  out += buf;
}

}  // namespace

std::string recording_to_csv(const FlightRecording& r) {
  std::string out =
      "time_s,com_x_m,com_y_m,com_z_m,com_vx_m_s,com_vy_m_s,com_vz_m_s,speed_m_s,"
      "forward_speed_m_s,roll_deg,pitch_deg,yaw_deg,tip_r_x_m,tip_r_y_m,tip_r_z_m,tip_l_x_m,"
      "tip_l_y_m,tip_l_z_m";
  for (const auto& d : r.dof_names) out += "," + d + "_deg";
  for (const auto& d : r.dof_names) out += "," + d + "_torque_n_m";
  out += "\n";
  const int dofs = r.dof_count();
  for (int f = 0; f < r.frame_count(); ++f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", r.time[f]);
    out += buf;
    const Vec3 c = r.com_at(f), v = r.com_velocity_at(f);
    for (double x : {c.x(), c.y(), c.z(), v.x(), v.y(), v.z(), v.norm(), v.x()}) add(out, x);
    const Attitude a = attitude_of(r.orientation(f, 0));
    for (double x : {a.roll, a.pitch, a.yaw}) add(out, rad_to_deg(x));
    const Vec3 tr = r.point(f, r.right_tip), tl = r.point(f, r.left_tip);
    for (double x : {tr.x(), tr.y(), tr.z(), tl.x(), tl.y(), tl.z()}) add(out, x);
    for (int d = 0; d < dofs; ++d) add(out, rad_to_deg(r.dof_angles[f * dofs + d]));
    for (int d = 0; d < dofs; ++d) add(out, r.dof_torques[f * dofs + d]);
    out += "\n";
  }
  return out;
}

}  // namespace flyer
