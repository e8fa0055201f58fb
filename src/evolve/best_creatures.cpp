#include "evolve/best_creatures.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <optional>

#include "model/development.h"

namespace flyer {

namespace {

// What tells two creatures apart: at a glance, mass, half span, wing area, frequency and
// segment count; in build, the skeleton (segment count, then each segment's joint type).
struct Design {
  std::array<double, 4> numbers;
  std::size_t segments;
  std::vector<int> skeleton;
};

// Segment count, then each segment's joint type: read off the genome, nothing developed.
std::vector<int> skeleton_of(const Genome& g) {
  std::vector<int> out = {static_cast<int>(g.segments.size())};
  for (const SegmentGene& s : g.segments) out.push_back(static_cast<int>(s.joint));
  return out;
}

// Fittest first, ties by id: the order of every pick.
bool fitter(const Individual& a, const Individual& b) {
  if (a.result.fitness != b.result.fitness) return a.result.fitness > b.result.fitness;
  return a.id < b.id;
}

std::optional<Design> design_of_genome(const Genome& g, const Species& species) {
  const CreatureModel m = develop(g, species);
  if (!m.viable) return std::nullopt;
  const Morphometrics& mm = m.morphometrics;
  Design d{{mm.mass_kg, mm.half_span_m, mm.wing_area_m2, mm.frequency_hz}, g.segments.size(), {}};
  d.skeleton = skeleton_of(g);
  return d;
}

bool same_design_within(const Design& d, const Design& e, double min_difference) {
  double largest = 0.0;
  for (int k = 0; k < 4; ++k) {
    largest = std::max(largest, std::abs(d.numbers[k] - e.numbers[k]) / std::abs(e.numbers[k]));
  }
  return largest < min_difference && d.segments == e.segments;
}

bool same_design_as(const Design& d, const Design& e, DesignKey key) {
  return key == DesignKey::kSkeleton ? d.skeleton == e.skeleton
                                     : same_design_within(d, e, kDistinctDifference);
}

}  // namespace

bool same_design(const Genome& a, const Genome& b, const Species& species, DesignKey key) {
  const auto d = design_of_genome(a, species), e = design_of_genome(b, species);
  return d && e && same_design_as(*d, *e, key);
}

std::vector<Individual> best_distinct(const EvolutionState& state, int n, double min_difference,
                                      const std::vector<Individual>& extra) {
  std::vector<Individual> candidates = state.hall_of_fame;
  candidates.insert(candidates.end(), state.cells.begin(), state.cells.end());
  candidates.insert(candidates.end(), extra.begin(), extra.end());
  std::stable_sort(candidates.begin(), candidates.end(), fitter);
  auto design_of = [&](const Individual& c) -> std::optional<Design> {
    if (!c.result.viable) return std::nullopt;
    return design_of_genome(c.genome, state.config.species);
  };
  auto same_design = [&](const Design& d, const Design& e) {
    return same_design_within(d, e, min_difference);
  };
  auto same_genome = [](const Genome& a, const Genome& b) {
    Genome x = a, y = b;
    x.name = y.name = "";
    x.mutation_rate = y.mutation_rate = 0.0;
    return x == y;
  };
  std::vector<Individual> chosen;
  std::vector<Design> designs;
  auto taken = [&](const Individual& c) {
    for (const Individual& i : chosen) {
      if (i.id == c.id || same_genome(i.genome, c.genome)) return true;
    }
    return false;
  };
  // First the fittest of each design among creatures nearly as fit as the best; a converged
  // population may hold fewer than n such designs, so then the fittest remaining genomes.
  const double good = candidates.empty() ? 0.0 : 0.95 * candidates.front().result.fitness;
  for (const Individual& c : candidates) {
    if (static_cast<int>(chosen.size()) >= n || c.result.fitness < good) break;
    if (taken(c)) continue;
    const auto d = design_of(c);
    if (!d) continue;
    bool seen = false;
    for (const Design& e : designs) seen = seen || same_design(*d, e);
    if (seen) continue;
    designs.push_back(*d);
    chosen.push_back(c);
  }
  for (const Individual& c : candidates) {
    if (static_cast<int>(chosen.size()) >= n) break;
    if (taken(c) || !design_of(c)) continue;
    chosen.push_back(c);
  }
  std::stable_sort(chosen.begin(), chosen.end(), fitter);
  return chosen;
}

int choose_qualified(std::vector<QualifiedCandidate>& flown, const Species& species, int n,
                     DesignKey key) {
  std::vector<std::optional<Design>> designs;
  for (const QualifiedCandidate& c : flown)
    designs.push_back(design_of_genome(c.individual.genome, species));
  int picked = 0;
  for (QualifiedCandidate& c : flown) {
    c.picked = false;
    c.same_design_as = 0;
  }
  // First one creature of each design, fittest first.
  for (std::size_t k = 0; k < flown.size() && picked < n; ++k) {
    if (!flown[k].qualification.qualifies() || !designs[k]) continue;
    for (std::size_t j = 0; j < k && flown[k].same_design_as == 0; ++j) {
      if (flown[j].picked && designs[j] && same_design_as(*designs[k], *designs[j], key)) {
        flown[k].same_design_as = flown[j].individual.id;
      }
    }
    if (flown[k].same_design_as == 0) {
      flown[k].picked = true;
      ++picked;
    }
  }
  const int distinct = picked;
  // Then, when the run holds fewer designs that qualify, the fittest of the others.
  for (QualifiedCandidate& c : flown) {
    if (picked >= n) break;
    if (c.qualification.qualifies() && !c.picked) {
      c.picked = true;
      ++picked;
    }
  }
  return distinct;
}

std::vector<QualifiedCandidate> best_qualified(const EvolutionState& state, int n, int candidates,
                                               const QualificationRule& rule, int threads,
                                               DesignKey key,
                                               const std::vector<Individual>& extra) {
  const Species& species = state.config.species;
  const EvalOptions& how = state.config.eval;
  std::vector<Individual> pool;
  if (key == DesignKey::kSize) {
    pool = best_distinct(state, candidates, kDistinctDifference, extra);
  } else {
    // Creatures whose run evaluation flew the whole T_eval first (flown as the run flew it,
    // one that crashed there crashes again with the run's build), in rounds: the fittest
    // kTriesPerSkeleton of each skeleton, skeletons in the order of their fittest, then the
    // next of each, ...
    const std::vector<Individual> all = best_distinct(state, INT_MAX, kDistinctDifference, extra);
    std::vector<std::vector<int>> skeletons;
    std::vector<std::vector<Individual>> members;
    std::vector<Individual> rest;
    for (const Individual& i : all) {
      if (i.result.end_reason != EndReason::kCompleted || i.result.early_terminated) {
        rest.push_back(i);
        continue;
      }
      const std::vector<int> skeleton = skeleton_of(i.genome);
      const auto at = std::find(skeletons.begin(), skeletons.end(), skeleton) - skeletons.begin();
      if (at == static_cast<std::ptrdiff_t>(skeletons.size())) {
        skeletons.push_back(skeleton);
        members.emplace_back();
      }
      members[at].push_back(i);
    }
    for (std::size_t round = 0; pool.size() + rest.size() < all.size(); ++round) {
      for (const std::vector<Individual>& m : members) {
        for (std::size_t k = round * kTriesPerSkeleton;
             k < std::min(m.size(), (round + 1) * kTriesPerSkeleton); ++k) {
          pool.push_back(m[k]);
        }
      }
    }
    pool.insert(pool.end(), rest.begin(), rest.end());
  }
  std::vector<QualifiedCandidate> out;
  std::vector<bool> flown(pool.size(), false);
  // Whether a creature of `i`'s design is already picked (then it need not fly, until the
  // pool holds fewer designs that qualify than n).
  auto design_picked = [&](const Individual& i) {
    if (key == DesignKey::kSize) return false;
    for (const QualifiedCandidate& c : out) {
      if (c.picked && skeleton_of(c.individual.genome) == skeleton_of(i.genome)) return true;
    }
    return false;
  };
  // A batch of one creature per thread keeps the threads busy (two flights each) without
  // flying many beyond the n-th design that qualifies.
  const std::size_t batch = static_cast<std::size_t>(std::max(1, threads));
  for (bool fill : {false, true}) {
    std::size_t next = 0;
    auto picks = [&] {
      choose_qualified(out, species, n, key);
      return static_cast<int>(std::count_if(out.begin(), out.end(),
                                            [](const QualifiedCandidate& c) { return c.picked; }));
    };
    while (next < pool.size() && out.size() < static_cast<std::size_t>(candidates) &&
           (fill ? picks() : choose_qualified(out, species, n, key)) < n) {
      std::vector<std::size_t> chosen;
      for (; next < pool.size() && chosen.size() < batch &&
             out.size() + chosen.size() < static_cast<std::size_t>(candidates);
           ++next) {
        if (!flown[next] && (fill || !design_picked(pool[next]))) chosen.push_back(next);
      }
      if (chosen.empty()) break;
      std::vector<Genome> genomes;
      for (std::size_t k : chosen) genomes.push_back(pool[k].genome);
      // Screened: most candidates crash in the long flight, at either step.
      const std::vector<Qualification> verdicts =
          qualify(genomes, std::vector<Species>(genomes.size(), species), rule, how.substeps,
                  threads, how, true);
      for (std::size_t k = 0; k < verdicts.size(); ++k) {
        out.push_back({pool[chosen[k]], verdicts[k]});
        flown[chosen[k]] = true;
      }
    }
  }
  choose_qualified(out, species, n, key);
  // Qualifiers flown in the last batch beyond the n-th pick were not needed.
  std::erase_if(out, [](const QualifiedCandidate& c) {
    return c.qualification.qualifies() && !c.picked && c.same_design_as == 0;
  });
  return out;
}

std::vector<Individual> pick_creatures(
    const EvolutionState& state, const CreaturePick& pick,
    const std::function<void(const QualifiedCandidate&)>& skipped) {
  if (!pick.qualified && pick.designs == DesignKey::kSkeleton) {
    // The fittest of each skeleton, skeletons in the order of their fittest; then, when the
    // run holds fewer skeletons, the fittest others.
    const std::vector<Individual> all =
        best_distinct(state, INT_MAX, kDistinctDifference, pick.extra);
    std::vector<Individual> out;
    std::vector<bool> taken(all.size(), false);
    for (std::size_t k = 0; k < all.size() && static_cast<int>(out.size()) < pick.top; ++k) {
      bool seen = false;
      for (const Individual& i : out) {
        seen = seen || skeleton_of(i.genome) == skeleton_of(all[k].genome);
      }
      if (!seen) {
        out.push_back(all[k]);
        taken[k] = true;
      }
    }
    for (std::size_t k = 0; k < all.size() && static_cast<int>(out.size()) < pick.top; ++k) {
      if (!taken[k]) out.push_back(all[k]);
    }
    std::stable_sort(out.begin(), out.end(), fitter);
    return out;
  }
  if (!pick.qualified) return best_distinct(state, pick.top, kDistinctDifference, pick.extra);
  std::vector<Individual> out;
  for (const QualifiedCandidate& c :
       best_qualified(state, pick.top, std::max(pick.top, pick.candidates), pick.rule, pick.threads,
                      pick.designs, pick.extra)) {
    if (c.picked) {
      out.push_back(c.individual);
    } else if (skipped) {
      skipped(c);
    }
  }
  return out;
}

}  // namespace flyer
