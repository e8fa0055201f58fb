#include <gtest/gtest.h>

#include <set>

#include "evolve/genetics.h"
#include "evolve/grid.h"
#include "evolve/selection.h"
#include "model/controller.h"
#include "model/genome_io.h"

namespace flyer {
namespace {

TEST(Grid, NeighbourhoodsWrapAtTheCorners) {
  const Grid g(10, 10);
  for (int cell : {0, 9, 90, 99, 45}) {
    const std::set<int> r1(g.ring1(cell).begin(), g.ring1(cell).end());
    const std::set<int> r2(g.ring2(cell).begin(), g.ring2(cell).end());
    EXPECT_EQ(r1.size(), 8u);
    EXPECT_EQ(r2.size(), 16u);
    for (int c : r1) EXPECT_EQ(r2.count(c), 0u);
    EXPECT_EQ(r1.count(cell) + r2.count(cell), 0u);
  }
  // Corner (0, 0): its ring of 8 reaches across both edges to (9, 9), (9, 0) and (0, 9).
  const std::set<int> r1(g.ring1(0).begin(), g.ring1(0).end());
  EXPECT_EQ(r1, (std::set<int>{1, 9, 10, 11, 19, 90, 91, 99}));
  const std::set<int> r2(g.ring2(0).begin(), g.ring2(0).end());
  EXPECT_TRUE(r2.count(88) && r2.count(22) && r2.count(8) && r2.count(80));
}

TEST(Selection, EliteIsPickedTwentyPercentMoreOften) {
  Random rng(42);
  const int n = 100, best = 37, draws = 2000000;
  int best_hits = 0, other_hits = 0;
  for (int i = 0; i < draws; ++i) {
    const int c = pick_anywhere(n, best, rng);
    best_hits += c == best;
    other_hits += c == 38;
  }
  EXPECT_NEAR(best_hits / double(draws), 1.2 / 100.2, 0.0006);
  EXPECT_NEAR(other_hits / double(draws), 1.0 / 100.2, 0.0006);
  EXPECT_NEAR(best_hits / double(other_hits), kElitismWeight, 0.08);
}

TEST(Selection, NeighbourPicksComeFromTheOuterRingOneTimeInFour) {
  const Grid g(10, 10);
  Random rng(7);
  const int centre = 55, draws = 400000;
  const std::set<int> r2(g.ring2(centre).begin(), g.ring2(centre).end());
  int outer = 0;
  for (int i = 0; i < draws; ++i) outer += r2.count(pick_neighbour(g, centre, -1, rng));
  EXPECT_NEAR(outer / double(draws), 0.25, 0.004);
}

TEST(Selection, EliteWeightInsideANeighbourhood) {
  const std::vector<int> cells = {3, 4, 5, 6, 7, 8, 9, 10};
  Random rng(9);
  int best = 0, other = 0;
  const int draws = 1000000;
  for (int i = 0; i < draws; ++i) {
    const int c = pick_from(cells, 6, rng);
    best += c == 6;
    other += c == 9;
  }
  EXPECT_NEAR(best / double(draws), 1.2 / 8.2, 0.002);
  EXPECT_NEAR(other / double(draws), 1.0 / 8.2, 0.002);
}

TEST(Selection, MatingTakesTheBestOfThreeAndReplacesTheWorstNeighbour) {
  const Grid g(10, 10);
  std::vector<double> fitness(100);
  for (int c = 0; c < 100; ++c) fitness[c] = (c * 37) % 100;  // a permutation
  Random rng(3);
  for (int i = 0; i < 2000; ++i) {
    const MatingCells m = draw_mating(g, fitness, best_cell(fitness), rng);
    const auto& r1 = g.ring1(m.parent1);
    const auto& r2 = g.ring2(m.parent1);
    for (int c : {m.parent2, m.replaced}) {
      EXPECT_TRUE(std::count(r1.begin(), r1.end(), c) + std::count(r2.begin(), r2.end(), c) == 1);
    }
    EXPECT_GE(fitness[m.parent2], fitness[m.replaced]);
  }
}

class Genetics : public ::testing::Test {
 protected:
  Species species = load_species("medium");
  Random rng{2024};
};

TEST_F(Genetics, RandomGenomesAreValidAndFlap) {
  for (int i = 0; i < 300; ++i) {
    const Genome g = random_genome(species, rng);
    const auto problems = genome_problems(g, species);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_TRUE(has_oscillating_pair(g));
  }
  EXPECT_TRUE(is_viable(random_viable_genome(species, rng), species));
}

TEST_F(Genetics, CrossoverAndGraftingYieldValidGenomes) {
  for (int i = 0; i < 400; ++i) {
    const Genome a = random_genome(species, rng), b = random_genome(species, rng);
    for (const Genome& c : {crossover(a, b, species, rng), graft(a, b, species, rng)}) {
      const auto problems = genome_problems(c, species);
      ASSERT_TRUE(problems.empty()) << problems.front();
      EXPECT_TRUE(has_oscillating_pair(c));
      EXPECT_DOUBLE_EQ(c.mutation_rate, 0.5 * (a.mutation_rate + b.mutation_rate));
    }
  }
}

TEST_F(Genetics, GraftingJoinsTheHeadOfOneToTheTailOfTheOther) {
  Genome a = random_genome(species, rng), b = random_genome(species, rng);
  a.segments.resize(5);
  b.segments.resize(5);
  for (auto& s : a.segments) s.length = 0.1;
  for (auto& s : b.segments) s.length = 0.2;
  bool mixed = false;
  for (int i = 0; i < 50; ++i) {
    const Genome c = graft(a, b, species, rng);
    EXPECT_DOUBLE_EQ(c.body_length, a.body_length);  // the body is always parent 1's
    // Parent 1's segments come first, then parent 2's: never a 0.1 after a 0.2.
    bool seen_b = false;
    for (const auto& s : c.segments) {
      if (s.length == 0.2) seen_b = true;
      if (seen_b) {
        EXPECT_NE(s.length, 0.1);
      }
    }
    mixed = mixed || (c.segments.front().length == 0.1 && c.segments.back().length == 0.2);
  }
  EXPECT_TRUE(mixed);
}

TEST_F(Genetics, EveryMutationKeepsGenomesValidAndInRange) {
  Genome g = random_genome(species, rng);
  g.mutation_rate = 1.0;  // every step, every time
  int changed = 0;
  for (int i = 0; i < 2000; ++i) {
    const Genome before = g;
    mutate(g, species, rng);
    const auto problems = genome_problems(g, species);
    ASSERT_TRUE(problems.empty()) << "after mutation " << i << ": " << problems.front();
    EXPECT_TRUE(has_oscillating_pair(g));
    changed += !(g == before);
  }
  EXPECT_GT(changed, 1900);
}

TEST_F(Genetics, MutationRateZeroChangesNothing) {
  Genome g = random_genome(species, rng);
  g.mutation_rate = 0.0;
  const Genome before = g;
  for (int i = 0; i < 100; ++i) mutate(g, species, rng);
  EXPECT_TRUE(g == before);
}

TEST(Random, StateRoundTripsAndStreamsAreReproducible) {
  Random a(5), b(5);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
  Random c;
  ASSERT_TRUE(c.set_state(a.state()));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), c.next());
  EXPECT_FALSE(c.set_state("1 2 3"));
  EXPECT_FALSE(c.set_state("0 0 0 0"));
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = a.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / 200000, 0.0, 0.01);
  EXPECT_NEAR(sum2 / 200000, 1.0, 0.01);
}

}  // namespace
}  // namespace flyer

namespace flyer {
namespace {

TEST(Selection, DistinctNeighbourPicksNeverUseACellTwice) {
  const Grid grid(5, 5);
  std::vector<double> fitness(grid.size());
  for (int c = 0; c < grid.size(); ++c) fitness[c] = 0.01 * c;
  const int best = grid.size() - 1;
  Random rng(4242);
  int repeats_independent = 0;
  for (int k = 0; k < 20000; ++k) {
    const MatingCells m = draw_mating(grid, fitness, best, rng, true);
    ASSERT_NE(m.parent2, m.replaced) << "draw " << k;
    ASSERT_NE(m.parent1, m.parent2);
    ASSERT_NE(m.parent1, m.replaced);
    const MatingCells i = draw_mating(grid, fitness, best, rng, false);
    repeats_independent += i.parent2 == i.replaced;
  }
  // Independent picks (the first runs') do land three times on one cell: what the fix removes.
  EXPECT_GT(repeats_independent, 0);
}

TEST(Selection, TheBestNeighbourIsNeverReplacedByDistinctPicks) {
  // The best cell of the grid, inside parent 1's neighbourhood, is the best of any three
  // distinct picks there, so it can be parent 2 but never the replaced worst.
  const Grid grid(6, 6);
  std::vector<double> fitness(grid.size(), 0.5);
  const int best = 7;
  fitness[best] = 2.0;
  Random rng(7);
  for (int k = 0; k < 20000; ++k) {
    EXPECT_NE(draw_mating(grid, fitness, best, rng, true).replaced, best) << "draw " << k;
  }
}

}  // namespace
}  // namespace flyer
