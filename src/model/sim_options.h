// Options of one simulated flight (SPEC section 7): everything besides the creature that
// decides its trajectory. Serialisable, so an evaluation is a pure function of
// (genome, species, options) that can travel to another process.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/json_fields.h"
#include "core/math.h"

namespace flyer {

/// The ODE stepper.
enum class Stepper {
  kWorldStep,  ///< dWorldStep: big-matrix, deterministic (the article's, and the default).
  kQuickStep,  ///< dWorldQuickStep: iterative; faster, but reorders constraints randomly.
};

/// How the joint servo of SPEC section 5 is integrated over a physics step.
enum class Servo {
  kExact,  ///< Ours, the default: the servo's exact solution towards the mid-step target.
  kEuler,  ///< The first runs': the angle error at the step's start times the gain.
};

/// Names in files and options.
inline constexpr EnumName<Stepper> kStepperNames[] = {{Stepper::kWorldStep, "world"},
                                                      {Stepper::kQuickStep, "quick"}};
inline constexpr EnumName<Servo> kServoNames[] = {{Servo::kExact, "exact"},
                                                  {Servo::kEuler, "euler"}};

/// An external torque or force on the central body during a range of steps.
struct Impulse {
  enum class Kind { kTorque, kForce };
  Kind kind = Kind::kTorque;
  int start_step = 0;         ///< First step (0-based) it acts during.
  int steps = 1;              ///< How many consecutive steps.
  Vec3 value = Vec3::Zero();  ///< N m (torque) or N (force).
  bool body_frame = true;     ///< In the body's frame (f, l, u) rather than the world frame.
};

/// The most physics sub-steps per recorded step a user may ask for.
inline constexpr int kMaxSubsteps = 1000;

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
  /// Ours: the creature starts banked by this angle about its forward axis (degrees, right
  /// wing down positive; its velocity stays level). A symmetric launch leaves a lateral mode
  /// only round-off to grow from (docs/RESULTS.md, "Lateral stability").
  double start_bank_deg = 0.0;
  std::vector<Impulse> impulses;
  double max_speed = 1000.0;  ///< A body faster than this ends the flight (m/s).
  /// Physics sub-steps per recorded (species) step: 0 is the automatic rule of substeps.h,
  /// 1..kMaxSubsteps a fixed count. Recordings keep one frame per species step whatever it is.
  int substeps = 0;
  Servo servo = Servo::kExact;
  /// For the convergence study only (bench/probe_substeps, docs/RESULTS.md): keep the
  /// aerodynamic forces, or the motor commands, of a recorded step's first sub-step for all of
  /// its sub-steps, to see which explicit term the coarse step gets wrong.
  bool hold_aero = false;
  bool hold_motors = false;

  /// The number of steps for `seconds` at step size `dt`.
  int step_count(double dt) const;
};

/// Options as JSON (every field, so a recording says exactly how it was made).
Json sim_options_to_json(const SimOptions& options);
/// Options from JSON written by sim_options_to_json; throws InputError naming `source`.
SimOptions sim_options_from_json(const Json& json, const std::string& source);

/// The "substeps" ("auto" for 0) and "servo" members of an options object, shared by flight
/// and evaluation options: written only when not 1 and euler, read back as those when absent.
void put_step_fields(Json& j, int substeps, Servo servo);
void read_step_fields(FieldReader& r, const Json& j, int& substeps, Servo& servo);

/// Parses "torque|force:STEP:COUNT:X,Y,Z[:world|body]" (the --impulse option).
Impulse parse_impulse(const std::string& text);
/// Parses "X,Y,Z" into a vector; throws InputError naming `what`.
Vec3 parse_vec3(const std::string& text, const std::string& what);

}  // namespace flyer
