#include "evolve/skeleton_census.h"

#include <algorithm>

namespace flyer {

namespace {

std::vector<JointType> joints_of(const Genome& g) {
  std::vector<JointType> out;
  for (const SegmentGene& s : g.segments) out.push_back(s.joint);
  return out;
}

}  // namespace

std::vector<SkeletonCount> skeleton_census(const EvolutionState& state) {
  std::vector<SkeletonCount> out;
  for (const Individual& cell : state.cells) {
    const std::vector<JointType> joints = joints_of(cell.genome);
    auto at = std::find_if(out.begin(), out.end(),
                           [&](const SkeletonCount& c) { return c.joints == joints; });
    if (at == out.end()) {
      out.push_back({joints, 1, cell});
    } else {
      ++at->creatures;
      if (fitter(cell, at->fittest)) at->fittest = cell;
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const SkeletonCount& a, const SkeletonCount& b) {
    if (a.creatures != b.creatures) return a.creatures > b.creatures;
    return fitter(a.fittest, b.fittest);
  });
  return out;
}

}  // namespace flyer
