// Options of one simulated flight (SPEC section 7): everything besides the creature that
// decides its trajectory. Serialisable, so an evaluation is a pure function of
// (genome, species, options) that can travel to another process.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "json_fields.h"
#include "math.h"

namespace flyer {

/// The ODE stepper.
enum class Stepper {
  kWorldStep,  ///< dWorldStep: big-matrix, deterministic (the article's, and the default).
  kQuickStep,  ///< dWorldQuickStep: iterative; faster, but reorders constraints randomly.
};

/// An external torque or force on the central body during a range of steps.
struct Impulse {
  enum class Kind { kTorque, kForce };
  Kind kind = Kind::kTorque;
  int start_step = 0;         ///< First step (0-based) it acts during.
  int steps = 1;              ///< How many consecutive steps.
  Vec3 value = Vec3::Zero();  ///< N m (torque) or N (force).
  bool body_frame = true;     ///< In the body's frame (f, l, u) rather than the world frame.
};

/// Options of a flight.
struct SimOptions {
  double seconds = 10.0;  ///< Simulated time (s).
  Stepper stepper = Stepper::kWorldStep;
  int quick_iterations = 20;  ///< dWorldQuickStep iterations.
  bool gravity = true;
  bool aerodynamics = true;              ///< Membrane, tail and body forces.
  bool motors = true;                    ///< Controllers drive the joints.
  Vec3 wind = Vec3::Zero();              ///< Constant wind (m/s), world frame.
  std::optional<double> start_altitude;  ///< Overrides eq. (14) (m).
  std::optional<double> start_speed;     ///< Overrides V_mp as the launch speed (m/s).
  std::vector<Impulse> impulses;
  double max_speed = 1000.0;  ///< A body faster than this ends the flight (m/s).

  /// The number of steps for `seconds` at step size `dt`.
  int step_count(double dt) const;
};

/// Options as JSON (every field, so a recording says exactly how it was made).
Json sim_options_to_json(const SimOptions& options);
/// Options from JSON written by sim_options_to_json; throws InputError naming `source`.
SimOptions sim_options_from_json(const Json& json, const std::string& source);

/// Parses "torque|force:STEP:COUNT:X,Y,Z[:world|body]" (the --impulse option).
Impulse parse_impulse(const std::string& text);
/// Parses "X,Y,Z" into a vector; throws InputError naming `what`.
Vec3 parse_vec3(const std::string& text, const std::string& what);

}  // namespace flyer
