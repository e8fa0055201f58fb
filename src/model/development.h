// Development: genotype to creature model (SPEC section 4).
#pragma once

#include "model/creature_model.h"
#include "model/genome.h"
#include "model/species.h"

namespace flyer {

/// Develops a genome into its creature model: geometry at the neutral pose in the creature
/// frame, rigid bodies, joints and their degrees of freedom, membranes, tail, morphometrics and
/// the viability checks. Never throws for a genome of any values: a creature that cannot be
/// built (intersections, zero-area membranes, mass out of range, non-finite values) comes back
/// with viable == false and its problems listed.
CreatureModel develop(const Genome& genome, const Species& species);

/// The centres and area shares of `count` patches (1, 4, 16 or 64) of a triangle, made by
/// splitting it at its edge midpoints (SPEC section 6).
std::vector<PatchShape> triangle_patches(int count);

}  // namespace flyer
