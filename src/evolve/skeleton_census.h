// How many skeletons a run's population holds: the count docs/RUNS.md gives for each run's
// final population, and the commonest skeleton's share of it.
#pragma once

#include <vector>

#include "evolve/evolution.h"

namespace flyer {

/// One skeleton of a population (what DesignKey::kSkeleton tells apart): each wing segment's
/// joint type, root first, how many of the population's creatures have it, and the fittest
/// of them.
struct SkeletonCount {
  std::vector<JointType> joints;  ///< Root first; its size is the segment count.
  int creatures = 0;              ///< How many cells of the grid hold this skeleton.
  Individual fittest;             ///< The fittest of them (ties: the lower id).
};

/// The skeletons of the population's cells (the hall of fame is not counted: it holds
/// earlier generations' creatures), commonest first; ties: the fitter fittest first. Every
/// cell counts, viable or not: its genome has a skeleton either way.
std::vector<SkeletonCount> skeleton_census(const EvolutionState& state);

}  // namespace flyer
