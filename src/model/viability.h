// Viability checks at development (SPEC section 4).
#pragma once

#include <string>
#include <vector>

#include "model/creature_model.h"

namespace flyer {

/// Why a developed creature cannot live, one reason per entry (empty when viable):
/// - non-finite geometry or mass;
/// - total mass outside the species' range;
/// - a membrane of zero area;
/// - two cylinders of one wing (the wing root counts as part of each) that are neither parent
///   and child nor share an end point, closer than the sum of their radii;
/// - a cylinder of one wing closer than that to one of the other wing's, unless they share an
///   end point (the wings cross the plane of symmetry).
std::vector<std::string> viability_problems(const CreatureModel& model);

}  // namespace flyer
