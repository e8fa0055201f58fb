#include "export/recording_npz.h"

#include "export/npz_writer.h"

namespace flyer {

std::string recording_to_npz(const FlightRecording& r) {
  const std::size_t f = r.frame_count(), b = r.body_count(), n = r.membrane_count(),
                    d = r.dof_count(), t = r.has_tail ? 3 : 0;
  NpzWriter z;
  z.add("time", "<f8", {f}, r.time);
  z.add("com", "<f8", {f, 3}, r.com);
  z.add("com_velocity", "<f8", {f, 3}, r.com_velocity);
  // Poses are x y z qw qx qy qz per body: split into the two arrays the reader gives.
  std::vector<float> position(f * b * 3), quaternion(f * b * 4);
  for (std::size_t i = 0; i < f * b; ++i) {
    for (int k = 0; k < 3; ++k) position[3 * i + k] = r.poses[7 * i + k];
    for (int k = 0; k < 4; ++k) quaternion[4 * i + k] = r.poses[7 * i + 3 + k];
  }
  z.add("body_position", "<f4", {f, b, 3}, position);
  z.add("body_quaternion", "<f4", {f, b, 4}, quaternion);
  z.add("membrane_vertices", "<f4", {f, n, 3, 3}, r.membranes);
  z.add("tail_vertices", "<f4", {f, t, 3}, r.tail);
  z.add("joint_angle", "<f4", {f, d}, r.dof_angles);
  z.add("joint_torque", "<f4", {f, d}, r.dof_torques);
  z.add("aero_force", "<f4", {f, b, 3}, r.aero_forces);
  const std::string meta = recording_metadata(r).dump();
  z.add("metadata_json", "|u1", {meta.size()}, meta.data(), meta.size());
  return z.bytes();
}

}  // namespace flyer
