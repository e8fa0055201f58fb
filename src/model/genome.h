// The genotype (SPEC section 3): a multiconnected list of the central body, the wing root and
// 4-10 wing-segment nodes of the right wing; the left wing is its mirror image.
#pragma once

#include <string>
#include <vector>

#include "core/enum_names.h"

namespace flyer {

/// The degrees of freedom of a segment's joint with its parent.
enum class JointType { kDihedral, kSweep, kBoth };
inline constexpr EnumName<JointType> kJointTypeNames[] = {
    {JointType::kDihedral, "dihedral"}, {JointType::kSweep, "sweep"}, {JointType::kBoth, "both"}};

/// "dihedral", "sweep" or "both".
const char* joint_type_name(JointType type);

/// Where a creature starts its flights (SPEC section 7).
enum class Launch {
  kEq14,   ///< Eq. (14): higher the heavier its wings are loaded (the article's).
  kFixed,  ///< Ours: at the species' start_height_m, whatever its loading.
};
inline constexpr EnumName<Launch> kLaunchNames[] = {{Launch::kEq14, "eq14"},
                                                    {Launch::kFixed, "fixed"}};

/// One control point of a controller: u in [-1, 1] (scaled by the joint range), phase in [0, 1)
/// (scaled by the cycle period).
struct ControlPoint {
  double u = 0.0;
  double phase = 0.0;
  bool operator==(const ControlPoint&) const = default;
};

/// The control points of one degree of freedom, in file order (sorted by phase when used).
using ControlPoints = std::vector<ControlPoint>;

/// One wing-segment node.
struct SegmentGene {
  double length = 0.1;  ///< Segment length (m).
  int ap = 1;           ///< 0: starts at the parent's start point; 1: at its end point.
  double psi = 0.8;     ///< Neutral angle from the reference direction (rad).
  JointType joint = JointType::kDihedral;
  ControlPoints dihedral;  ///< Controller of the dihedral DOF (empty when the joint lacks it).
  ControlPoints sweep;     ///< Controller of the sweep DOF (empty when the joint lacks it).

  bool has_dihedral() const { return joint != JointType::kSweep; }
  bool has_sweep() const { return joint != JointType::kDihedral; }
  bool operator==(const SegmentGene&) const = default;
};

/// A whole genotype. Lengths in metres, angles in radians, the period in seconds.
struct Genome {
  std::string name;                ///< Optional label ("M1"); empty when unnamed.
  std::string species;             ///< Species name or path, as written in the file.
  double body_length = 0.4;        ///< Central body length L (m).
  double body_radius_ratio = 0.2;  ///< R / L.
  double root_length = 0.2;        ///< Wing-root length (m).
  double root_height = 0.05;       ///< wh: wing-root height above the body's centre (m).
  double root_forward = 0.0;       ///< wf: fore-aft offset of the wing root's start point (m).
  double tail_radius = 0.1;        ///< Radius of the tail fan (m); 0 for no tail.
  double cycle_period = 0.5;       ///< Wingbeat period T (s), shared by all controllers.
  double mutation_rate = 0.5;      ///< The genotype's own adaptive mutation rate.
  std::vector<SegmentGene> segments;
  /// Where its flights start: as the run that bred it launched it (the genome file's "launch",
  /// eq14 where the file names none, as every file did before fixed launches).
  Launch launch = Launch::kEq14;

  double body_radius() const { return body_radius_ratio * body_length; }
  bool operator==(const Genome&) const = default;
};

}  // namespace flyer
