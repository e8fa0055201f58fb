// The random picks of one mating (SPEC section 10): a tournament of three over the whole grid
// for parent 1, three picks from its neighbourhood for parent 2 and the cell to replace, and
// the 20% elitism weight on the current best individual.
#pragma once

#include <vector>

#include "evolve/grid.h"
#include "evolve/random.h"

namespace flyer {

/// Weight of the current best individual in every random pick (the others weigh 1).
inline constexpr double kElitismWeight = 1.2;
/// Chance that a neighbourhood pick comes from the ring of 16 instead of the ring of 8.
inline constexpr double kOuterRingChance = 0.25;

/// One of `cells`, uniformly but with the cell `best` (if among them) weighted kElitismWeight.
int pick_from(const std::vector<int>& cells, int best, Random& rng);
/// Any cell of a grid of `size` cells, `best` weighted kElitismWeight.
int pick_anywhere(int size, int best, Random& rng);
/// A cell of the neighbourhood of `centre`: from the ring of 8, or with 25% chance from the
/// ring of 16.
int pick_neighbour(const Grid& grid, int centre, int best, Random& rng);

/// The cells of one mating.
struct MatingCells {
  int parent1 = 0;   ///< Best of three picks from the whole grid.
  int parent2 = 0;   ///< Best of three picks from parent 1's neighbourhood.
  int replaced = 0;  ///< Worst of those three: the child goes here.
};

/// Draws a mating. `fitness[c]` is the fitness of cell c; ties go to the lower cell index for
/// the best and the higher for the worst, so draws are deterministic.
/// With `distinct`, a neighbour pick that repeats an earlier one of the mating is drawn again.
MatingCells draw_mating(const Grid& grid, const std::vector<double>& fitness, int best, Random& rng,
                        bool distinct = true);

/// The cell of the fittest individual (the lowest index among equals).
int best_cell(const std::vector<double>& fitness);

}  // namespace flyer
