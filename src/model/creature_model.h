// The immutable physical description of a creature, developed from a genome (SPEC section 4).
// Simulation state lives elsewhere (FlightState); this model is shared, read-only, by every
// flight of the creature, as MuJoCo's mjModel is by its mjData.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/math.h"
#include "core/range.h"
#include "model/aero_coefficients.h"
#include "model/controller.h"
#include "model/genome.h"
#include "model/morphometrics.h"
#include "model/species.h"

namespace flyer {

/// A capsule: a cylinder of `radius` whose hemispherical end centres are `start` and `end`.
struct Capsule {
  Vec3 start = Vec3::Zero();
  Vec3 end = Vec3::Zero();
  double radius = 0.0;  ///< m
};

/// Which side of the plane of symmetry a body belongs to.
enum class Side { kCentre, kRight, kLeft };
inline constexpr EnumName<Side> kSideNames[] = {
    {Side::kCentre, "centre"}, {Side::kRight, "right"}, {Side::kLeft, "left"}};

/// One rigid body. Its frame has its origin at the body's centre of mass and, at the neutral
/// pose, the axes of the creature frame (f, l, u).
struct BodyModel {
  std::string name;  ///< "body", "R1".."R10", "L1".."L10".
  Side side = Side::kCentre;
  int segment = -1;               ///< Segment index (0-based) for wing segments, else -1.
  double mass = 0.0;              ///< kg
  Vec3 com = Vec3::Zero();        ///< Centre of mass in the creature frame at the neutral pose.
  std::vector<Capsule> capsules;  ///< In the body frame.
};

/// Degree of freedom kinds.
enum class DofKind { kDihedral, kSweep };

/// One actuated degree of freedom: a joint axis, its controller and its limits.
struct DofModel {
  int joint = 0;  ///< Index into CreatureModel::joints.
  DofKind kind = DofKind::kDihedral;
  Controller controller;  ///< U(phase) in units of the joint range.
  Range limits;           ///< Allowed angle from neutral (rad).
  std::string name;       ///< "R1.dihedral", "L3.sweep", ...
};

/// A joint between a parent body and a wing segment, at the segment's start point.
struct JointModel {
  int parent = 0;  ///< Parent body index.
  int child = 0;   ///< Segment body index.
  JointType type = JointType::kDihedral;
  Vec3 anchor = Vec3::Zero();          ///< Creature frame, neutral pose.
  Vec3 dihedral_axis = Vec3::UnitX();  ///< Unit; positive rotation raises the segment's tip.
  Vec3 sweep_axis = Vec3::UnitZ();     ///< Unit; positive rotation opens psi.
  int dihedral_dof = -1;               ///< Index into CreatureModel::dofs, or -1.
  int sweep_dof = -1;                  ///< Index into CreatureModel::dofs, or -1.
};

/// A point fixed in a body: the body index and the point in that body's frame.
struct BodyPoint {
  int body = 0;
  Vec3 local = Vec3::Zero();
};

/// A membrane triangle (P's start, P's end, the segment's end) owned by a segment body.
/// Vertices are ordered so that (v1 - v0) x (v2 - v0) is the upper normal (+u at neutral).
struct MembraneModel {
  int owner = 0;                      ///< The segment body: patch velocities and forces.
  std::array<BodyPoint, 3> vertices;  ///< Each carried by the body it is fixed to.
  double neutral_area = 0.0;          ///< m^2
};

/// The tail fan: apex at the body's rear end point, opening backward, fused to the body.
/// Its aerodynamics use the triangle (apex, left tip, right tip) with each patch's area scaled
/// so the patches add up to the sector area (ours).
struct TailModel {
  bool present = false;
  std::array<Vec3, 3> vertices;  ///< Body-0 frame: apex, left arc end, right arc end.
  double area = 0.0;             ///< Sector area 1/2 r^2 spread (m^2).
  double aspect_ratio = 0.0;     ///< (chord across the arc ends)^2 / area (ours).
};

/// A patch of a triangle: barycentric weights of its centre and its share of the area.
struct PatchShape {
  std::array<double, 3> weights;
  double area_fraction = 0.0;
};

/// The whole developed creature. Body 0 is the central body with the wing root and tail fused
/// to it; bodies 1..n are the right wing's segments, n+1..2n the left wing's mirror images.
struct CreatureModel {
  Genome genome;
  Species species;
  std::vector<BodyModel> bodies;
  std::vector<JointModel> joints;
  std::vector<DofModel> dofs;
  std::vector<MembraneModel> membranes;
  TailModel tail;
  std::vector<PatchShape> patches;  ///< The subdivision of every membrane and the tail.
  LiftDragCurves wing_curves{7.25};
  LiftDragCurves tail_curves{1.0};
  BodyPoint right_tip;  ///< The right wing's outermost segment end point.
  BodyPoint left_tip;
  double motor_max_torque = 0.0;  ///< N m per degree of freedom.
  Morphometrics morphometrics;
  bool viable = false;
  std::vector<std::string> problems;  ///< Why it is not viable (empty when viable).

  int segment_count() const { return static_cast<int>(genome.segments.size()); }
};

}  // namespace flyer
