// Making and changing genotypes (SPEC section 10): random genomes, the five mutation steps,
// two-point crossover and grafting, and the repairs that keep every result valid.
#pragma once

#include "evolve/random.h"
#include "model/genome.h"
#include "model/species.h"

namespace flyer {

/// Mutation step size: a gaussian with this fraction of a parameter's range as its deviation
/// (ours).
inline constexpr double kMutationScale = 0.1;

/// A random controller of 1-4 points (species' limits) at least 0.1 of the cycle apart.
ControlPoints random_control_points(const Species& species, Random& rng);
/// A random wing-segment node within the species' ranges.
SegmentGene random_segment(const Species& species, Random& rng);
/// A random genome within the species' ranges with at least one oscillating pair. It may
/// still develop into a non-viable creature; random_viable_genome redraws until it does not.
Genome random_genome(const Species& species, Random& rng);
/// A random genome whose creature is viable (redrawn as often as needed).
Genome random_viable_genome(const Species& species, Random& rng);

/// True if the genome develops into a viable creature.
bool is_viable(const Genome& genome, const Species& species);

/// Mutates in place with the genome's own rate: each of the five steps of SPEC section 10
/// happens with that probability. The result is repaired: within range, valid controllers,
/// an oscillating pair.
void mutate(Genome& genome, const Species& species, Random& rng);

/// Two-point crossover of the node lists (body, wing root, segments): parent 1 with the nodes
/// between two cuts taken from parent 2.
Genome crossover(const Genome& a, const Genome& b, const Species& species, Random& rng);
/// Grafting: parent 1's list up to one cut, then parent 2's from another.
Genome graft(const Genome& a, const Genome& b, const Species& species, Random& rng);

/// Clamps every value into the species' ranges (the wing-root and tail ranges follow L),
/// mends controllers (spacing, DOFs that match the joint) and ensures an oscillating pair.
void repair(Genome& genome, const Species& species, Random& rng);

}  // namespace flyer
