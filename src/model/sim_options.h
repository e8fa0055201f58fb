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

/// How a physics sub-step treats what ODE's first-order step leaves to us: the aerodynamic
/// forces and the joints' error correction (docs/RESULTS.md, "The step's error budget").
enum class Integrator {
  /// Ours, the default since the cost issue: joint errors corrected in full each step (ERP 1),
  /// everything else as the explicit step.
  kCorrected,
  /// The corrected step with forces extrapolated to mid-step as well: the closest to the fine
  /// flight in cruise at one or two sub-steps, but slower to converge in a tumble (the
  /// extrapolation of a fast-changing force overshoots; docs/RESULTS.md).
  kMidpoint,
  /// Issue 10's (every run and flight before the cost issue): forces from the sub-step's
  /// start state, ODE's default joint correction (ERP 0.2), ODE's linearised rotation.
  kExplicit,
};

/// The terms an integrator sets. The error-budget study (bench/probe_substeps) sets them one
/// at a time; everything else takes them from the integrator (step_terms).
struct StepTerms {
  /// Aerodynamic forces extrapolated to the sub-step's middle, 1.5 f(n) - 0.5 f(n-1), where
  /// the explicit step applies f(n) from its start: an error of order h removed, no extra
  /// ODE step.
  bool midstep_forces = false;
  /// ODE's world error reduction parameter: the fraction of a joint's position error
  /// corrected per step. Each step's rotation moves a joint apart by O(h^2), and the
  /// correction velocity it takes to close it is O(h).
  double erp = 0.2;
  /// ODE's finite rotation mode on every body: the orientation turns by |omega| h exactly
  /// instead of along the tangent of the quaternion (the study's: it changes no flight's
  /// error measurably, docs/RESULTS.md).
  bool finite_rotation = false;
  /// After each ODE step, move every segment (parent first) so that its joint's anchor meets
  /// its parent's again: the O(h^2) drift removed from positions, not corrected by velocity.
  bool project_joints = false;
  /// ODE's gyroscopic term (on in ODE 0.16, as the first runs flew): off for the study only.
  bool gyroscopic = true;

  bool operator==(const StepTerms&) const = default;
};

/// The terms of `integrator`.
StepTerms step_terms(Integrator integrator);

/// Names in files and options.
inline constexpr EnumName<Stepper> kStepperNames[] = {{Stepper::kWorldStep, "world"},
                                                      {Stepper::kQuickStep, "quick"}};
inline constexpr EnumName<Servo> kServoNames[] = {{Servo::kExact, "exact"},
                                                  {Servo::kEuler, "euler"}};
inline constexpr EnumName<Integrator> kIntegratorNames[] = {{Integrator::kCorrected, "corrected"},
                                                            {Integrator::kMidpoint, "midpoint"},
                                                            {Integrator::kExplicit, "explicit"}};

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
  Integrator integrator = Integrator::kCorrected;
  /// For the error-budget study only: terms that replace the integrator's.
  std::optional<StepTerms> terms;
  /// The terms this flight is stepped with: `terms` when set, else the integrator's.
  StepTerms resolved_terms() const { return terms.value_or(step_terms(integrator)); }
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

/// How a flight is stepped: the members of flight and evaluation options that say so.
struct StepFields {
  int substeps = 0;  ///< 0: the automatic rule.
  Servo servo = Servo::kExact;
  Integrator integrator = Integrator::kCorrected;
};

/// The "substeps" ("auto" for 0), "servo" and "integrator" members of an options object,
/// shared by flight and evaluation options. Read back as 1, euler and explicit when absent, so
/// a file made before a member existed reads as it was made; each is written only when not
/// that value, so such a flight's file keeps the bytes it had.
void put_step_fields(Json& j, const StepFields& f);
StepFields read_step_fields(FieldReader& r, const Json& j);

/// Parses "torque|force:STEP:COUNT:X,Y,Z[:world|body]" (the --impulse option).
Impulse parse_impulse(const std::string& text);
/// Parses "X,Y,Z" into a vector; throws InputError naming `what`.
Vec3 parse_vec3(const std::string& text, const std::string& what);

}  // namespace flyer
