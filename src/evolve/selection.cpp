#include "evolve/selection.h"

namespace flyer {

int pick_from(const std::vector<int>& cells, int best, Random& rng) {
  bool has_best = false;
  for (int c : cells) has_best = has_best || c == best;
  if (!has_best) return cells[rng.below(cells.size())];
  // Lay the weights end to end: the best first (1.2), then the others (1 each).
  const double total = static_cast<double>(cells.size()) - 1.0 + kElitismWeight;
  double x = rng.uniform() * total;
  if (x < kElitismWeight) return best;
  x -= kElitismWeight;
  int k = static_cast<int>(x);
  for (int c : cells) {
    if (c == best) continue;
    if (k-- == 0) return c;
  }
  return cells.back() == best ? cells.front() : cells.back();  // x at the very end: rounding
}

int pick_anywhere(int size, int best, Random& rng) {
  const double total = size - 1.0 + kElitismWeight;
  double x = rng.uniform() * total;
  if (x < kElitismWeight) return best;
  int k = static_cast<int>(x - kElitismWeight);
  if (k >= size - 1) k = size - 2;
  return k < best ? k : k + 1;  // skip the best cell
}

int pick_neighbour(const Grid& grid, int centre, int best, Random& rng) {
  const bool outer = rng.chance(kOuterRingChance);
  return pick_from(outer ? grid.ring2(centre) : grid.ring1(centre), best, rng);
}

int best_cell(const std::vector<double>& fitness) {
  int best = 0;
  for (int c = 1; c < static_cast<int>(fitness.size()); ++c) {
    if (fitness[c] > fitness[best]) best = c;
  }
  return best;
}

MatingCells draw_mating(const Grid& grid, const std::vector<double>& fitness, int best, Random& rng,
                        bool distinct) {
  auto better = [&](int a, int b) {  // a fitter than b
    return fitness[a] > fitness[b] || (fitness[a] == fitness[b] && a < b);
  };
  MatingCells m;
  m.parent1 = pick_anywhere(grid.size(), best, rng);
  for (int i = 0; i < 2; ++i) {
    const int c = pick_anywhere(grid.size(), best, rng);
    if (better(c, m.parent1)) m.parent1 = c;
  }
  int picks[3];
  for (int i = 0; i < 3; ++i) {
    // Either ring holds at least 8 cells, so a redraw ends.
    bool repeated = false;
    do {
      picks[i] = pick_neighbour(grid, m.parent1, best, rng);
      repeated = false;
      for (int j = 0; j < i; ++j) repeated = repeated || picks[j] == picks[i];
    } while (distinct && repeated);
  }
  m.parent2 = m.replaced = picks[0];
  for (int p : {picks[1], picks[2]}) {
    if (better(p, m.parent2)) m.parent2 = p;
    if (better(m.replaced, p)) m.replaced = p;
  }
  return m;
}

}  // namespace flyer
