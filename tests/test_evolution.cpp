#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "evolve/evolution.h"
#include "evolve/skeleton_census.h"
#include "evolve/thread_pool_evaluator.h"
#include "model/development.h"
#include "model/species.h"
#include "scored_evaluator.h"
#include "test_helpers.h"

namespace flyer {
namespace {

EvolutionConfig small_run() {
  EvolutionConfig c;
  c.species = load_species("medium");
  c.width = 5;
  c.height = 5;
  c.generations = 4;
  c.seed = 99;
  // Short flights (random creatures crash within about 3 s): what these tests check is the
  // bookkeeping of a run, not how far its creatures fly.
  c.eval.fitness.eval_seconds = 0.5;
  return c;
}

EvolutionState run(const EvolutionConfig& c, Evaluator& evaluator) {
  EvolutionState s = start_evolution(c, evaluator);
  while (s.generation < c.generations) run_generation(s, evaluator);
  return s;
}

EvolutionState run(const EvolutionConfig& c, int threads) {
  ThreadPoolEvaluator evaluator(threads);
  return run(c, evaluator);
}

// A run's bookkeeping without flights (tests/scored_evaluator.h).
EvolutionState scored_run(const EvolutionConfig& c) {
  test::ScoredEvaluator evaluator;
  return run(c, evaluator);
}

TEST(Evolution, SameSeedSameRunWithOneTwoAndFourThreads) {
  const EvolutionConfig c = small_run();
  const EvolutionState one = run(c, 1), two = run(c, 2), four = run(c, 4);
  EXPECT_EQ(state_fingerprint(one), state_fingerprint(two));
  EXPECT_EQ(state_fingerprint(one), state_fingerprint(four));
  EXPECT_TRUE(one.cells == four.cells);
  EXPECT_TRUE(one.hall_of_fame == four.hall_of_fame);
  ASSERT_EQ(one.stats.size(), 5u);
  for (std::size_t i = 0; i < one.stats.size(); ++i) {
    EXPECT_EQ(stats_csv_row(one.stats[i], false), stats_csv_row(four.stats[i], false));
  }
  // A different seed is a different run.
  EvolutionConfig other = c;
  other.seed = 100;
  EXPECT_NE(state_fingerprint(run(other, 2)), state_fingerprint(one));
}

TEST(Evolution, GenerationDrawsHalfThePopulationAsChildren) {
  const EvolutionState s = scored_run(small_run());
  EXPECT_EQ(s.evaluations, 25 + 4 * 12);
  EXPECT_EQ(s.stats.back().generation_evaluations, 12);
  EXPECT_EQ(s.next_id, static_cast<std::uint64_t>(25 + 4 * 12));
  for (std::size_t i = 1; i < s.hall_of_fame.size(); ++i) {
    EXPECT_GE(s.hall_of_fame[i - 1].result.fitness, s.hall_of_fame[i].result.fitness);
  }
}

// Gives every child the same fitness, so the adaptive rate rule's direction is known.
class FixedEvaluator : public Evaluator {
 public:
  explicit FixedEvaluator(double fitness) : fitness_(fitness) {}
  std::vector<EvalResult> evaluate(const EvalContext&, const std::vector<EvalTask>& tasks,
                                   const EvalProgress&) override {
    std::vector<EvalResult> out(tasks.size());
    for (auto& r : out) {
      r.viable = true;
      r.fitness = fitness_;
    }
    return out;
  }
  std::string describe() const override { return "fixed"; }
  double fitness_;
};

void expect_rates_moved_by_steps(double child_fitness, int sign) {
  EvolutionConfig c = small_run();
  FixedEvaluator initial(1.0), breeding(child_fitness);
  EvolutionState s = start_evolution(c, initial);
  run_generation(s, breeding);
  int moved = 0;
  for (const Individual& i : s.cells) {
    if (i.born != 0) {
      EXPECT_DOUBLE_EQ(i.genome.mutation_rate, 0.5);  // the mean of its parents' rates
      continue;
    }
    const double steps = (i.genome.mutation_rate - 0.5) / 0.001;
    EXPECT_NEAR(steps, std::round(steps), 1e-6) << i.genome.mutation_rate;
    EXPECT_GE(sign * steps, -1e-9);
    moved += std::round(steps) != 0;
  }
  EXPECT_GT(moved, 0);
}

TEST(Evolution, GoodChildrenRaiseBothParentsRatesByAThousandth) {
  expect_rates_moved_by_steps(10.0, +1);  // 10 > 0.7 * 1
}

TEST(Evolution, PoorChildrenLowerBothParentsRatesByAThousandth) {
  expect_rates_moved_by_steps(0.1, -1);
}

TEST(Checkpoint, RoundTripRestoresTheWholeState) {
  const EvolutionState s = run(small_run(), 2);
  const EvolutionState back = checkpoint_from_json(checkpoint_to_json(s), "rt");
  EXPECT_EQ(state_fingerprint(back), state_fingerprint(s));
  EXPECT_TRUE(back.rng == s.rng);
  EXPECT_EQ(checkpoint_to_json(back).dump(), checkpoint_to_json(s).dump());
}

TEST(Checkpoint, ResumedRunEqualsUninterrupted) {
  EvolutionConfig c = small_run();
  const EvolutionState whole = scored_run(c);
  test::ScoredEvaluator evaluator;
  EvolutionState part = start_evolution(c, evaluator);
  run_generation(part, evaluator);
  EvolutionState resumed = checkpoint_from_json(checkpoint_to_json(part), "cp");
  while (resumed.generation < c.generations) run_generation(resumed, evaluator);
  EXPECT_EQ(state_fingerprint(resumed), state_fingerprint(whole));
}

// Every creature of a fixed-launch run, first and bred, carries the launch into its files;
// a checkpoint written before genomes carried it gives them the run's on reading.
TEST(Evolution, EveryCreatureOfARunCarriesTheRunsLaunch) {
  EvolutionConfig c = small_run();
  c.eval.launch = Launch::kFixed;
  const EvolutionState s = scored_run(c);
  int bred = 0;
  for (const Individual& i : s.cells) {
    EXPECT_EQ(i.genome.launch, Launch::kFixed) << "id " << i.id;
    bred += i.born > 0;
  }
  EXPECT_GT(bred, 0);
  for (const Individual& i : s.hall_of_fame) EXPECT_EQ(i.genome.launch, Launch::kFixed);
  Json old = checkpoint_to_json(s);
  for (Json& cell : old["population"]) cell["genome"].erase("launch");
  const EvolutionState back = checkpoint_from_json(old, "old");
  for (const Individual& i : back.cells) ASSERT_EQ(i.genome.launch, Launch::kFixed);
  EXPECT_EQ(state_fingerprint(back), state_fingerprint(s));
  // An eq. (14) run's creatures name no launch, as before.
  EXPECT_EQ(scored_run(small_run()).cells[0].genome.launch, Launch::kEq14);
}

TEST(Checkpoint, ForeignAndDamagedDocumentsAreRefused) {
  const Json good = checkpoint_to_json(scored_run(small_run()));
  Json foreign = good;
  foreign["format"] = "flyer-genome";
  EXPECT_THROW(checkpoint_from_json(foreign, "x"), InputError);
  Json missing = good;
  missing.erase("population");
  EXPECT_THROW(checkpoint_from_json(missing, "x"), InputError);
  Json short_pop = good;
  short_pop["population"].erase(0);
  EXPECT_THROW(checkpoint_from_json(short_pop, "x"), InputError);
  Json bad_rng = good;
  bad_rng["random_state"] = "1 2";
  EXPECT_THROW(checkpoint_from_json(bad_rng, "x"), InputError);
}

TEST(BestCreatures, FittestFirstAndDistinctDesigns) {
  EvolutionState s = run(small_run(), 2);
  // The fittest of the hall of fame and the population, and a copy of it under another id:
  // the same design, so it must not be picked as a second creature.
  Individual top = s.best();
  for (const Individual& h : s.hall_of_fame) {
    if (h.result.fitness > top.result.fitness) top = h;
  }
  Individual twin = top;
  twin.id = 999999;
  s.hall_of_fame.push_back(twin);
  const std::vector<Individual> best = best_distinct(s, 4);
  ASSERT_EQ(best.size(), 4u);
  for (std::size_t i = 1; i < best.size(); ++i) {
    EXPECT_GE(best[i - 1].result.fitness, best[i].result.fitness);
  }
  EXPECT_EQ(best[0].id, top.id);
  for (const Individual& b : best) EXPECT_NE(b.id, 999999u);
  // By skeleton: the fittest first, then the fittest of other skeletons, not the fitter
  // resized copy of the best (another design by size only).
  Individual resized = top;
  resized.id = 999998;
  resized.genome.cycle_period *= 1.2;
  resized.result.fitness -= 1e-9;
  s.hall_of_fame.push_back(resized);
  EXPECT_EQ(best_distinct(s, 2)[1].id, 999998u);
  CreaturePick by_skeleton;
  by_skeleton.top = 3;
  by_skeleton.designs = DesignKey::kSkeleton;
  const std::vector<Individual> skeletons = pick_creatures(s, by_skeleton);
  ASSERT_EQ(skeletons.size(), 3u);
  EXPECT_EQ(skeletons[0].id, top.id);
  for (std::size_t i = 0; i < skeletons.size(); ++i) {
    EXPECT_NE(skeletons[i].id, 999998u);
    for (std::size_t j = i + 1; j < skeletons.size(); ++j) {
      EXPECT_FALSE(same_design(skeletons[i].genome, skeletons[j].genome, s.config.species,
                               DesignKey::kSkeleton));
    }
  }
  // Never the same genome twice, whatever the tolerance.
  const std::vector<Individual> many = best_distinct(s, 1000, 0.0);
  for (std::size_t i = 0; i < many.size(); ++i) {
    EXPECT_NE(many[i].id, 999999u);
    for (std::size_t j = i + 1; j < many.size(); ++j) {
      Genome a = many[i].genome, b = many[j].genome;
      a.mutation_rate = b.mutation_rate = 0.0;
      EXPECT_FALSE(a == b) << many[i].id << " and " << many[j].id;
    }
  }
}

// Two seeds of a species picked together: each run's own picks, then the fittest of them,
// one of each skeleton first; one run alone gives what pick_creatures gives.
TEST(BestCreatures, PicksFromSeveralRunsAreTheFittestOfEachDesignAcrossThem) {
  EvolutionConfig c = small_run();
  const EvolutionState a = run(c, 2);
  c.seed = 100;
  const EvolutionState b = run(c, 2);
  CreaturePick pick;
  pick.top = 3;
  pick.designs = DesignKey::kSkeleton;
  const std::vector<Individual> own_a = pick_creatures(a, pick), own_b = pick_creatures(b, pick);
  const std::vector<RunPick> alone = pick_creatures_from_runs({a}, pick);
  ASSERT_EQ(alone.size(), own_a.size());
  for (std::size_t k = 0; k < alone.size(); ++k) {
    EXPECT_EQ(alone[k].run, 0u);
    EXPECT_EQ(alone[k].individual.id, own_a[k].id);
  }
  const std::vector<RunPick> both = pick_creatures_from_runs({a, b}, pick);
  ASSERT_EQ(both.size(), 3u);
  // The fittest of the six own picks comes first, and every pick is one of its run's own.
  const double fittest = std::max(own_a[0].result.fitness, own_b[0].result.fitness);
  EXPECT_EQ(both[0].individual.result.fitness, fittest);
  std::set<std::size_t> runs;
  for (std::size_t k = 0; k < both.size(); ++k) {
    runs.insert(both[k].run);
    const std::vector<Individual>& own = both[k].run == 0 ? own_a : own_b;
    EXPECT_TRUE(std::any_of(own.begin(), own.end(),
                            [&](const Individual& i) { return i.id == both[k].individual.id; }))
        << "pick " << k << " is not one of run " << both[k].run << "'s own";
    if (k > 0) {
      EXPECT_GE(both[k - 1].individual.result.fitness, both[k].individual.result.fitness);
    }
    for (std::size_t j = 0; j < k; ++j) {
      EXPECT_FALSE(same_design(both[j].individual.genome, both[k].individual.genome,
                               a.config.species, DesignKey::kSkeleton))
          << "picks " << j << " and " << k << " share a skeleton";
    }
  }
  EXPECT_EQ(runs.size(), 2u) << "these two seeds' picks interleave: both give one";
  // Nothing fitter among the own picks of another skeleton was left out.
  for (const auto* own : {&own_a, &own_b}) {
    for (const Individual& i : *own) {
      bool design_picked = false;
      for (const RunPick& p : both) {
        design_picked = design_picked || same_design(p.individual.genome, i.genome,
                                                     a.config.species, DesignKey::kSkeleton);
      }
      if (!design_picked) {
        EXPECT_LE(i.result.fitness, both.back().individual.result.fitness);
      }
    }
  }
  // A twin of the fittest pick in the other run, a hair less fit: the other run's first pick,
  // but the same skeleton as the fittest, so only one of the two is picked.
  const bool a_first = own_a[0].result.fitness >= own_b[0].result.fitness;
  EvolutionState other = a_first ? b : a;
  Individual twin = a_first ? own_a[0] : own_b[0];
  twin.id = 999999;
  twin.result.fitness -= 1e-9;
  other.hall_of_fame.push_back(twin);
  ASSERT_EQ(pick_creatures(other, pick)[0].id, 999999u);
  const std::vector<RunPick> with_twin = a_first ? pick_creatures_from_runs({a, other}, pick)
                                                 : pick_creatures_from_runs({other, b}, pick);
  ASSERT_EQ(with_twin.size(), 3u);
  for (const RunPick& p : with_twin) EXPECT_NE(p.individual.id, 999999u);
  // Extra candidates go to their own run only: the twin made the fittest of all, given as the
  // second run's, is its pick and the first.
  twin.result.fitness += 1.0;
  const std::vector<RunPick> with_extra = pick_creatures_from_runs({a, b}, pick, {}, {{}, {twin}});
  ASSERT_FALSE(with_extra.empty());
  EXPECT_EQ(with_extra[0].individual.id, 999999u);
  EXPECT_EQ(with_extra[0].run, 1u);
  EXPECT_THROW(pick_creatures_from_runs({a, b}, pick, {}, {{twin}}), std::invalid_argument);
  EvolutionConfig heavy = small_run();
  heavy.species = load_species("heavy");
  const EvolutionState h = scored_run(heavy);
  EXPECT_THROW(pick_creatures_from_runs({a, h}, pick), std::invalid_argument);
}

TEST(BestCreatures, QualifiedPicksTakeOneOfEachDesignBeforeTwins) {
  const Species species = load_species("medium");
  // Fitness order: A, a twin of A (0.5% in frequency: the same design), B (20%: another), a
  // failing C of a third design.
  auto candidate = [&](std::uint64_t id, double period_scale, bool qualifies) {
    QualifiedCandidate c;
    c.individual.id = id;
    c.individual.genome = test::sample_genome();
    c.individual.genome.cycle_period *= period_scale;
    if (!qualifies) c.qualification.failures.push_back("120 s flight ends crashed at 50 s");
    return c;
  };
  std::vector<QualifiedCandidate> flown = {candidate(1, 1.0, true), candidate(2, 1.005, true),
                                           candidate(3, 1.2, true), candidate(4, 1.5, false)};
  auto picks = [&] {
    std::string ids;
    for (const QualifiedCandidate& c : flown) {
      if (c.picked) ids += std::to_string(c.individual.id) + " ";
    }
    return ids;
  };
  EXPECT_EQ(choose_qualified(flown, species, 2), 2);
  EXPECT_EQ(picks(), "1 3 ");
  EXPECT_EQ(flown[1].same_design_as, 1u);
  EXPECT_EQ(flown[3].same_design_as, 0u);
  // Only two designs qualify: the twin fills the third place.
  EXPECT_EQ(choose_qualified(flown, species, 3), 2);
  EXPECT_EQ(picks(), "1 2 3 ");
  EXPECT_EQ(choose_qualified(flown, species, 1), 1);
  EXPECT_EQ(picks(), "1 ");
}

// The distinct designs: another segment count or joint type, whatever the size.
TEST(BestCreatures, SkeletonDesignsDifferInSegmentsOrJointsNotSize) {
  const Species species = load_species("medium");
  const Genome a = test::sample_genome();
  Genome resized = a;  // 20% slower beat and longer segments: another design by size only
  resized.cycle_period *= 1.2;
  for (SegmentGene& s : resized.segments) s.length *= 1.1;
  EXPECT_TRUE(same_design(a, resized, species, DesignKey::kSkeleton));
  EXPECT_FALSE(same_design(a, resized, species, DesignKey::kSize));
  Genome rejointed = a;
  SegmentGene& last = rejointed.segments.back();
  last.joint = last.joint == JointType::kSweep ? JointType::kDihedral : JointType::kSweep;
  if (last.has_dihedral() && last.dihedral.empty()) last.dihedral = {{0.5, 0.0}, {-0.5, 0.5}};
  if (last.has_sweep() && last.sweep.empty()) last.sweep = {{0.5, 0.0}, {-0.5, 0.5}};
  ASSERT_TRUE(develop(rejointed, species).viable);
  EXPECT_FALSE(same_design(a, rejointed, species, DesignKey::kSkeleton));
  Genome shorter = a;
  shorter.segments.pop_back();
  ASSERT_TRUE(develop(shorter, species).viable);
  EXPECT_FALSE(same_design(a, shorter, species, DesignKey::kSkeleton));
  // Qualifiers in fitness order: A, A resized, A rejointed. By skeleton the second design is
  // the rejointed one; by size the resized one.
  std::vector<QualifiedCandidate> flown(3);
  const Genome genomes[] = {a, resized, rejointed};
  for (int k = 0; k < 3; ++k) {
    flown[k].individual.id = k + 1;
    flown[k].individual.genome = genomes[k];
  }
  EXPECT_EQ(choose_qualified(flown, species, 2, DesignKey::kSkeleton), 2);
  EXPECT_TRUE(flown[0].picked && !flown[1].picked && flown[2].picked);
  EXPECT_EQ(flown[1].same_design_as, 1u);
  EXPECT_EQ(choose_qualified(flown, species, 2, DesignKey::kSize), 2);
  EXPECT_TRUE(flown[0].picked && flown[1].picked && !flown[2].picked);
}

// By skeleton the candidates fly in rounds (the fittest three of each skeleton, skeletons by
// their fittest), so a skeleton whose fittest two fail is picked by its third: a fitter
// qualifier of another skeleton that comes later still flies and takes the weaker's place,
// and one below every pick never flies. The picks come fittest first.
TEST(BestCreatures, SkeletonPicksAreTheFittestQualifierOfEachSkeleton) {
  EvolutionState s;
  s.config.species = load_species("medium");
  const Genome a = test::sample_genome();
  Genome b = a;
  SegmentGene& last = b.segments.back();
  last.joint = last.joint == JointType::kSweep ? JointType::kDihedral : JointType::kSweep;
  if (last.has_dihedral() && last.dihedral.empty()) last.dihedral = {{0.5, 0.0}, {-0.5, 0.5}};
  if (last.has_sweep() && last.sweep.empty()) last.sweep = {{0.5, 0.0}, {-0.5, 0.5}};
  Genome c = a;
  c.segments.pop_back();
  Genome d = b;
  d.segments.erase(d.segments.begin());
  for (const Genome* g : {&b, &c, &d}) ASSERT_TRUE(develop(*g, s.config.species).viable);
  // id: skeleton, beat (another size, so best_distinct keeps each), fitness, qualifies.
  struct Row {
    std::uint64_t id;
    const Genome* skeleton;
    double period_scale, fitness;
    bool qualifies;
  };
  const Row rows[] = {{1, &a, 1.0, 1.00, false}, {2, &a, 1.1, 0.90, false},
                      {3, &a, 1.2, 0.80, true},  {4, &b, 1.0, 0.95, true},
                      {5, &c, 1.0, 0.85, true},  {6, &d, 1.0, 0.70, true}};
  for (const Row& r : rows) {
    Individual i;
    i.id = r.id;
    i.genome = *r.skeleton;
    i.genome.cycle_period *= r.period_scale;
    i.result.viable = true;
    i.result.end_reason = EndReason::kCompleted;
    i.result.fitness = r.fitness;
    s.cells.push_back(i);
  }
  std::vector<std::uint64_t> judged;
  const QualifyBatch judge = [&](const std::vector<Genome>& genomes) {
    std::vector<Qualification> out(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) {
      const auto at = std::find_if(s.cells.begin(), s.cells.end(),
                                   [&](const Individual& i) { return i.genome == genomes[k]; });
      if (at == s.cells.end()) {  // not one of the run's genomes: the search made it up
        ADD_FAILURE() << "judged a genome the run does not hold";
        judged.push_back(0);
        continue;
      }
      judged.push_back(at->id);
      if (!rows[at->id - 1].qualifies) out[k].failures.push_back("120 s flight ends crashed");
    }
    return out;
  };
  const std::vector<QualifiedCandidate> flown =
      best_qualified(s, 2, 40, 1, DesignKey::kSkeleton, {}, judge);
  // Rounds: a's three (1, 2 fail; 3 qualifies), then b's (4): two skeletons qualify; 5 is
  // fitter than the weaker pick (3) and flies; 6 is below both picks.
  EXPECT_EQ(judged, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  // It returns what it flew less the displaced qualifier 3 (not needed), its picks marked.
  std::vector<std::uint64_t> returned, picked;
  for (const QualifiedCandidate& q : flown) {
    returned.push_back(q.individual.id);
    if (q.picked) picked.push_back(q.individual.id);
  }
  EXPECT_EQ(returned, (std::vector<std::uint64_t>{1, 2, 4, 5}));
  EXPECT_EQ(picked, (std::vector<std::uint64_t>{4, 5}));
  // The picks go by fitness, not by the order flown: 3 flown first changes nothing.
  std::vector<QualifiedCandidate> by_hand(3);
  for (std::size_t k = 0; k < 3; ++k) by_hand[k].individual = s.cells[2 + k];  // 3, 4, 5
  EXPECT_EQ(choose_qualified(by_hand, s.config.species, 2, DesignKey::kSkeleton), 2);
  for (const QualifiedCandidate& q : by_hand) {
    EXPECT_EQ(q.picked, q.individual.id == 4 || q.individual.id == 5) << q.individual.id;
  }
}

// flyer best --also: an earlier checkpoint's creatures are candidates too, counted once.
TEST(BestCreatures, EarlierCheckpointsAddTheirCreaturesOnce) {
  const EvolutionConfig c = small_run();
  ThreadPoolEvaluator evaluator(2);
  EvolutionState s = start_evolution(c, evaluator);
  run_generation(s, evaluator);
  const auto dir = test::temp_dir("best_also");
  const auto earlier = dir / "gen1.json";
  write_checkpoint(dir, s);
  std::filesystem::rename(dir / "checkpoint.json", earlier);
  const std::vector<Individual> gen1 = s.cells;
  while (s.generation < c.generations) run_generation(s, evaluator);
  const std::vector<Individual> extra = read_earlier_individuals(s, {earlier});
  EXPECT_GE(extra.size(), gen1.size());  // its population and hall of fame
  std::size_t lost = 0;  // generation-1 creatures the final population no longer holds
  for (const Individual& i : gen1) {
    bool kept = false;
    for (const Individual& j : s.cells) kept = kept || j.id == i.id;
    for (const Individual& j : s.hall_of_fame) kept = kept || j.id == i.id;
    lost += kept ? 0 : 1;
  }
  ASSERT_GT(lost, 0u);
  const std::vector<Individual> without = best_distinct(s, 1000, 0.0);
  const std::vector<Individual> with = best_distinct(s, 1000, 0.0, extra);
  EXPECT_GT(with.size(), without.size());
  for (std::size_t i = 0; i < with.size(); ++i) {
    for (std::size_t j = i + 1; j < with.size(); ++j) EXPECT_NE(with[i].id, with[j].id);
  }
  // The same checkpoint twice adds nothing more.
  EXPECT_EQ(best_distinct(s, 1000, 0.0, read_earlier_individuals(s, {earlier, earlier})).size(),
            with.size());
  // Another run's checkpoint, or none, is the user's mistake.
  EvolutionState other = s;
  other.config.seed = 7;
  EXPECT_THROW(read_earlier_individuals(other, {earlier}), InputError);
  EXPECT_THROW(read_earlier_individuals(s, {dir / "missing.json"}), InputError);
  // Over several runs each checkpoint goes to the run of its seed; one of none of them, or of
  // two runs of one seed, is refused.
  const std::vector<std::vector<Individual>> per_run =
      read_earlier_individuals_of_runs({other, s}, {"other", "s"}, {earlier});
  ASSERT_EQ(per_run.size(), 2u);
  EXPECT_TRUE(per_run[0].empty());
  EXPECT_EQ(per_run[1].size(), extra.size());
  EXPECT_THROW(read_earlier_individuals_of_runs({other}, {"other"}, {earlier}), InputError);
  EXPECT_THROW(read_earlier_individuals_of_runs({s, s}, {"s", "twin"}, {earlier}), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Evolution, AShortRealRunImproves) {
  EvolutionConfig c = small_run();
  c.width = 6;
  c.height = 6;
  c.generations = 12;
  c.seed = 5;
  c.eval.fitness.eval_seconds = 6.0;
  const EvolutionState s = run(c, 2);
  const GenerationStats& first = s.stats.front();
  const GenerationStats& last = s.stats.back();
  EXPECT_GT(last.best_fitness, first.best_fitness);
  EXPECT_GT(last.mean_fitness, first.mean_fitness);
}

}  // namespace
}  // namespace flyer

namespace flyer {
namespace {

// How many generations' best fell below the generation before.
int generations_that_lost_the_best(EvolutionConfig c) {
  test::ScoredEvaluator evaluator;
  EvolutionState s = start_evolution(c, evaluator);
  while (s.generation < c.generations) run_generation(s, evaluator);
  int lost = 0;
  for (std::size_t g = 1; g < s.stats.size(); ++g) {
    lost += s.stats[g].best_fitness < s.stats[g - 1].best_fitness;
  }
  return lost;
}

TEST(Evolution, TheBestNeverDecreasesWithDistinctNeighbourPicks) {
  EvolutionConfig c;
  c.species = load_species("medium");
  c.width = c.height = 5;
  c.generations = 300;
  c.seed = 2;
  c.matings = 25;  // many matings per cell: the best is often among a mating's picks
  EXPECT_EQ(generations_that_lost_the_best(c), 0);
  // The first runs' independent picks lose the best when all three land on it and its child
  // is weaker: rare (one generation of 300 with this seed, none in 1,000 with seeds 1, 3-5),
  // but the same run with them shows it, so the count above can fail.
  c.distinct_neighbours = false;
  EXPECT_EQ(generations_that_lost_the_best(c), 1);
}

// The count docs/RUNS.md gives for each run: the population's skeletons, commonest first,
// each with the fittest creature that has it; the hall of fame is not the population.
TEST(SkeletonCensus, CountsEachSkeletonOfThePopulationCommonestFirst) {
  const Genome a = test::sample_genome();
  Genome b = a;  // another joint at the tip
  b.segments.back().joint =
      a.segments.back().joint == JointType::kSweep ? JointType::kDihedral : JointType::kSweep;
  Genome c = a;  // one segment fewer
  c.segments.pop_back();
  Genome resized = a;  // a's skeleton at another size
  for (SegmentGene& s : resized.segments) s.length *= 1.2;
  EvolutionState state;
  auto cell = [&](const Genome& g, std::uint64_t id, double fitness) {
    Individual i;
    i.id = id;
    i.genome = g;
    i.result.fitness = fitness;
    state.cells.push_back(i);
  };
  // b twice, a three times (once resized), c once; a's fittest is 5, and 2 ties 7 at 0.8.
  cell(b, 1, 0.9);
  cell(a, 2, 0.8);
  cell(c, 3, 1.5);
  cell(b, 4, 0.1);
  cell(resized, 5, 1.2);
  cell(a, 6, 0.3);
  Individual famous;
  famous.id = 99;
  famous.genome = c;
  famous.result.fitness = 3.0;
  state.hall_of_fame = {famous, famous};
  const std::vector<SkeletonCount> census = skeleton_census(state);
  ASSERT_EQ(census.size(), 3u);
  EXPECT_EQ(census[0].creatures, 3);
  EXPECT_EQ(census[0].fittest.id, 5u);
  EXPECT_EQ(census[0].joints.size(), a.segments.size());
  EXPECT_EQ(census[0].joints.back(), a.segments.back().joint);
  EXPECT_EQ(census[1].creatures, 2);
  EXPECT_EQ(census[1].fittest.id, 1u);
  EXPECT_EQ(census[1].joints.back(), b.segments.back().joint);
  EXPECT_EQ(census[2].creatures, 1);  // not the hall of fame's two
  EXPECT_EQ(census[2].fittest.id, 3u);
  EXPECT_EQ(census[2].joints.size(), c.segments.size());
  // Equal counts: the skeleton with the fitter fittest first.
  cell(c, 7, 0.2);
  const std::vector<SkeletonCount> tied = skeleton_census(state);
  ASSERT_EQ(tied.size(), 3u);
  EXPECT_EQ(tied[1].fittest.id, 3u);
  EXPECT_EQ(tied[2].fittest.id, 1u);
}

}  // namespace
}  // namespace flyer
