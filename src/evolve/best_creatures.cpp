#include "evolve/best_creatures.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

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

// The first `top` of `all`, in its order: one of each design first (`same` says whether two
// are one design), then, where `all` holds fewer designs, the others.
template <typename T, typename Same>
std::vector<T> one_of_each_design_first(const std::vector<T>& all, int top, const Same& same) {
  std::vector<T> out;
  std::vector<bool> taken(all.size(), false);
  for (std::size_t k = 0; k < all.size() && static_cast<int>(out.size()) < top; ++k) {
    const bool seen =
        std::any_of(out.begin(), out.end(), [&](const T& t) { return same(t, all[k]); });
    if (!seen) {
      out.push_back(all[k]);
      taken[k] = true;
    }
  }
  for (std::size_t k = 0; k < all.size() && static_cast<int>(out.size()) < top; ++k) {
    if (!taken[k]) out.push_back(all[k]);
  }
  return out;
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
  // Fitness order, ties in the order flown: by skeleton the creatures fly in rounds, so a
  // skeleton's third may fly before a fitter creature of another skeleton.
  std::vector<std::size_t> order(flown.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return flown[a].individual.result.fitness > flown[b].individual.result.fitness;
  });
  // First one creature of each design, fittest first.
  for (std::size_t i = 0; i < order.size() && picked < n; ++i) {
    const std::size_t k = order[i];
    if (!flown[k].qualification.qualifies() || !designs[k]) continue;
    for (std::size_t h = 0; h < i && flown[k].same_design_as == 0; ++h) {
      const std::size_t j = order[h];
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
  for (std::size_t k : order) {
    if (picked >= n) break;
    QualifiedCandidate& c = flown[k];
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
  EvalOptions how = state.config.eval;
  // Level, so that a pick qualifies on its own (flyer qualify GENOME) as it did here.
  how.launch_bank_deg = 0.0;
  // Screened: most candidates crash in the long flight, at either step.
  const QualifyBatch judge = [&](const std::vector<Genome>& genomes) {
    return qualify(genomes, std::vector<Species>(genomes.size(), species), rule, how.substeps,
                   threads, how, true);
  };
  return best_qualified(state, n, candidates, static_cast<std::size_t>(std::max(1, threads)), key,
                        extra, judge);
}

std::vector<QualifiedCandidate> best_qualified(const EvolutionState& state, int n, int candidates,
                                               std::size_t batch, DesignKey key,
                                               const std::vector<Individual>& extra,
                                               const QualifyBatch& judge) {
  const Species& species = state.config.species;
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
  batch = std::max<std::size_t>(1, batch);
  const auto cap = static_cast<std::size_t>(candidates);
  for (bool fill : {false, true}) {
    std::size_t next = 0;
    while (next < pool.size() && out.size() < cap) {
      const int designs = choose_qualified(out, species, n, key);
      const auto picked = static_cast<int>(std::count_if(
          out.begin(), out.end(), [](const QualifiedCandidate& c) { return c.picked; }));
      // By size the pool is in fitness order, so n designs end the search. By skeleton it is
      // in rounds: a later candidate of another skeleton, fitter than the weakest pick, would
      // take its place, so it flies too (the picks are the fittest qualifier of each skeleton).
      if ((fill ? picked : designs) >= n && (fill || key == DesignKey::kSize)) break;
      double weakest = -std::numeric_limits<double>::infinity();
      if (designs >= n) {
        weakest = std::numeric_limits<double>::infinity();
        for (const QualifiedCandidate& c : out) {
          if (c.picked) weakest = std::min(weakest, c.individual.result.fitness);
        }
      }
      std::vector<std::size_t> chosen;
      for (; next < pool.size() && chosen.size() < batch && out.size() + chosen.size() < cap;
           ++next) {
        if (!flown[next] && (fill || !design_picked(pool[next])) &&
            pool[next].result.fitness > weakest) {
          chosen.push_back(next);
        }
      }
      if (chosen.empty()) break;
      std::vector<Genome> genomes;
      for (std::size_t k : chosen) genomes.push_back(pool[k].genome);
      const std::vector<Qualification> verdicts = judge(genomes);
      if (verdicts.size() != genomes.size()) {
        throw std::logic_error("best_qualified: a verdict per creature expected");
      }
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
    std::vector<Individual> out =
        one_of_each_design_first(best_distinct(state, INT_MAX, kDistinctDifference, pick.extra),
                                 pick.top, [](const Individual& a, const Individual& b) {
                                   return skeleton_of(a.genome) == skeleton_of(b.genome);
                                 });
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
  std::stable_sort(out.begin(), out.end(), fitter);  // flown in rounds by skeleton
  return out;
}

std::vector<RunPick> pick_creatures_from_runs(
    const std::vector<EvolutionState>& runs, const CreaturePick& pick,
    const std::function<void(std::size_t, const QualifiedCandidate&)>& skipped,
    const std::vector<std::vector<Individual>>& extra) {
  for (std::size_t r = 1; r < runs.size(); ++r) {  // before any flight
    if (runs[r].config.species.name != runs[0].config.species.name) {
      throw std::invalid_argument("pick_creatures_from_runs: runs of species " +
                                  runs[0].config.species.name + " and " +
                                  runs[r].config.species.name);
    }
  }
  if (!extra.empty() && extra.size() != runs.size()) {
    throw std::invalid_argument("pick_creatures_from_runs: " + std::to_string(extra.size()) +
                                " lists of extra candidates for " + std::to_string(runs.size()) +
                                " runs");
  }
  std::vector<RunPick> all;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto report = [&](const QualifiedCandidate& c) {
      if (skipped) skipped(r, c);
    };
    CreaturePick own = pick;
    if (!extra.empty()) own.extra.insert(own.extra.end(), extra[r].begin(), extra[r].end());
    for (Individual& i : pick_creatures(runs[r], own, report)) all.push_back({r, std::move(i)});
  }
  // Fittest first; ties: the earlier run, then by id, as within one run.
  const auto first = [](const RunPick& a, const RunPick& b) {
    if (a.individual.result.fitness != b.individual.result.fitness) {
      return a.individual.result.fitness > b.individual.result.fitness;
    }
    return a.run != b.run ? a.run < b.run : a.individual.id < b.individual.id;
  };
  std::sort(all.begin(), all.end(), first);
  if (all.empty()) return all;
  const Species& species = runs[0].config.species;
  std::vector<RunPick> out =
      one_of_each_design_first(all, pick.top, [&](const RunPick& a, const RunPick& b) {
        return same_design(a.individual.genome, b.individual.genome, species, pick.designs);
      });
  std::sort(out.begin(), out.end(), first);
  return out;
}

}  // namespace flyer
