#include "best_creatures.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "development.h"

namespace flyer {

std::vector<Individual> best_distinct(const EvolutionState& state, int n, double min_difference) {
  std::vector<Individual> candidates = state.hall_of_fame;
  candidates.insert(candidates.end(), state.cells.begin(), state.cells.end());
  std::stable_sort(candidates.begin(), candidates.end(), [](const Individual& a, const Individual& b) {
    if (a.result.fitness != b.result.fitness) return a.result.fitness > b.result.fitness;
    return a.id < b.id;
  });
  struct Design {
    std::array<double, 4> numbers;
    std::size_t segments;
  };
  std::vector<Design> chosen_designs;
  std::vector<Individual> chosen;
  std::vector<std::uint64_t> seen;  // the hall of fame and the population share individuals
  for (const Individual& c : candidates) {
    if (static_cast<int>(chosen.size()) >= n) break;
    if (!c.result.viable || std::find(seen.begin(), seen.end(), c.id) != seen.end()) continue;
    seen.push_back(c.id);
    const CreatureModel m = develop(c.genome, state.config.species);
    if (!m.viable) continue;
    const Morphometrics& mm = m.morphometrics;
    const Design d{{mm.mass_kg, mm.half_span_m, mm.wing_area_m2, mm.frequency_hz},
                   c.genome.segments.size()};
    bool same = false;
    for (const Design& e : chosen_designs) {
      double largest = 0.0;
      for (int k = 0; k < 4; ++k) {
        largest = std::max(largest, std::abs(d.numbers[k] - e.numbers[k]) / std::abs(e.numbers[k]));
      }
      same = same || (largest < min_difference && d.segments == e.segments);
    }
    if (same) continue;
    chosen_designs.push_back(d);
    chosen.push_back(c);
  }
  return chosen;
}

}  // namespace flyer
