// A flight recording (SPEC section 7): everything the renderer and the experiments need to
// replay a flight without simulating it again. Its file format is in docs/FORMATS.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_fields.h"
#include "core/math.h"
#include "model/creature_model.h"
#include "model/morphometrics.h"
#include "recording/flight_summary.h"

namespace flyer {

/// Something that happened at a step: "impulse_start", "impulse_end", "crashed",
/// "nonviable", "completed".
struct RecordedEvent {
  int step = 0;  ///< Step index (frame `step` is the state after it).
  std::string kind;
  Vec3 value = Vec3::Zero();  ///< The impulse's vector (N m or N), else zero.
  std::string detail;         ///< Free text (the impulse's kind and frame, the crash cause).
};

/// A rigid body's shape, for drawing: capsules in the body frame.
struct RecordedBody {
  std::string name;
  Side side = Side::kCentre;
  std::vector<Capsule> capsules;
};

/// A recorded flight. Frame k is the state at time k * dt: frame 0 the launch, frame k the
/// state after step k. Per-frame arrays are flat, frame-major.
struct FlightRecording {
  // What flew, and how.
  Json genome;               ///< The genome document (genome_to_json).
  std::string species_text;  ///< The species file it was developed with.
  Json options;              ///< The simulation options (sim_options_to_json).
  std::string name;          ///< The creature's name (may be empty).
  std::string species;       ///< The species name.
  double time_step_s = 0.0;  ///< dt between frames (s).
  double cycle_period_s = 0.0;
  Morphometrics morphometrics;
  std::vector<RecordedBody> bodies;
  std::vector<int> membrane_owner;  ///< Owner body of each membrane.
  bool has_tail = false;
  BodyPoint right_tip;  ///< Wingtip points (body frame).
  BodyPoint left_tip;
  std::vector<std::string> dof_names;
  FlightSummary summary;
  std::vector<RecordedEvent> events;

  // Per frame.
  std::vector<double> time;          ///< s
  std::vector<double> com;           ///< 3 per frame: whole-creature centre of mass (m).
  std::vector<double> com_velocity;  ///< 3 per frame (m/s).
  std::vector<float> poses;          ///< 7 per body: x, y, z (m), qw, qx, qy, qz.
  std::vector<float> membranes;      ///< 9 per membrane: three vertices (m).
  std::vector<float> tail;           ///< 9 per frame when has_tail: apex, right, left (m).
  std::vector<float> dof_angles;     ///< 1 per DOF: angle from neutral (rad).
  std::vector<float> dof_torques;    ///< 1 per DOF: motor torque from joint feedback (N m).
  std::vector<float> aero_forces;    ///< 3 per body: aerodynamic force on the body (N).

  int frame_count() const { return static_cast<int>(time.size()); }
  int body_count() const { return static_cast<int>(bodies.size()); }
  int membrane_count() const { return static_cast<int>(membrane_owner.size()); }
  int dof_count() const { return static_cast<int>(dof_names.size()); }

  Vec3 com_at(int frame) const { return {com[3 * frame], com[3 * frame + 1], com[3 * frame + 2]}; }
  Vec3 com_velocity_at(int frame) const {
    return {com_velocity[3 * frame], com_velocity[3 * frame + 1], com_velocity[3 * frame + 2]};
  }
  /// Position of body `body`'s centre of mass at `frame` (m).
  Vec3 position(int frame, int body) const;
  /// Orientation of body `body` at `frame`.
  Quat orientation(int frame, int body) const;
  /// World position of a body-fixed point at `frame`.
  Vec3 point(int frame, const BodyPoint& p) const;
  /// Vertex k (0-2) of membrane m at `frame`.
  Vec3 membrane_vertex(int frame, int m, int k) const;
  /// Tail vertex k (0 apex, 1 right, 2 left) at `frame`; requires has_tail.
  Vec3 tail_vertex(int frame, int k) const;
};

/// Attitude of the central body (rad): roll about f (positive right wing down), pitch
/// (positive nose up) and yaw about u (positive nose left).
struct Attitude {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};
Attitude attitude_of(const Quat& q);

/// The metadata block of a recording's file (docs/FORMATS.md): creature, genome, species,
/// options, bodies, membrane owners, tail, tips, dofs, summary, events.
Json recording_metadata(const FlightRecording& recording);

/// Serialises a recording into the bytes of a version 1 file.
std::string encode_recording(const FlightRecording& recording);
/// Decodes a recording; throws InputError naming `source` when the bytes are not a complete,
/// uncorrupted version 1 recording.
FlightRecording decode_recording(const std::string& bytes, const std::string& source);

/// Writes a recording file atomically.
void write_recording_file(const std::filesystem::path& path, const FlightRecording& recording);
/// Reads and checks a recording file.
FlightRecording read_recording_file(const std::filesystem::path& path);

}  // namespace flyer
