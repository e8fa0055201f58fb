#include "evolve/best_creatures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "model/development.h"

namespace flyer {

namespace {

// What tells two creatures apart at a glance: mass, half span, wing area, frequency and
// segment count.
struct Design {
  std::array<double, 4> numbers;
  std::size_t segments;
};

std::optional<Design> design_of_genome(const Genome& g, const Species& species) {
  const CreatureModel m = develop(g, species);
  if (!m.viable) return std::nullopt;
  const Morphometrics& mm = m.morphometrics;
  return Design{{mm.mass_kg, mm.half_span_m, mm.wing_area_m2, mm.frequency_hz}, g.segments.size()};
}

bool same_design_within(const Design& d, const Design& e, double min_difference) {
  double largest = 0.0;
  for (int k = 0; k < 4; ++k) {
    largest = std::max(largest, std::abs(d.numbers[k] - e.numbers[k]) / std::abs(e.numbers[k]));
  }
  return largest < min_difference && d.segments == e.segments;
}

}  // namespace

std::vector<Individual> best_distinct(const EvolutionState& state, int n, double min_difference) {
  std::vector<Individual> candidates = state.hall_of_fame;
  candidates.insert(candidates.end(), state.cells.begin(), state.cells.end());
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Individual& a, const Individual& b) {
                     if (a.result.fitness != b.result.fitness)
                       return a.result.fitness > b.result.fitness;
                     return a.id < b.id;
                   });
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
  std::stable_sort(chosen.begin(), chosen.end(), [](const Individual& a, const Individual& b) {
    if (a.result.fitness != b.result.fitness) return a.result.fitness > b.result.fitness;
    return a.id < b.id;
  });
  return chosen;
}

int choose_qualified(std::vector<QualifiedCandidate>& flown, const Species& species, int n) {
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
      if (flown[j].picked && designs[j] &&
          same_design_within(*designs[k], *designs[j], kDistinctDifference)) {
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
                                               const QualificationRule& rule, int threads) {
  const std::vector<Individual> pool = best_distinct(state, candidates);
  const Species& species = state.config.species;
  const EvalOptions& how = state.config.eval;
  std::vector<QualifiedCandidate> out;
  // A batch of one creature per thread keeps the threads busy (four flights each) without
  // flying many beyond the n-th design that qualifies.
  const std::size_t batch = static_cast<std::size_t>(std::max(1, threads));
  for (std::size_t start = 0; start < pool.size() && choose_qualified(out, species, n) < n;
       start += batch) {
    std::vector<Genome> genomes;
    for (std::size_t k = start; k < std::min(pool.size(), start + batch); ++k) {
      genomes.push_back(pool[k].genome);
    }
    const std::vector<Qualification> verdicts = qualify(
        genomes, std::vector<Species>(genomes.size(), species), rule, how.substeps, threads, how);
    for (std::size_t k = 0; k < verdicts.size(); ++k) out.push_back({pool[start + k], verdicts[k]});
  }
  choose_qualified(out, species, n);
  // Qualifiers flown in the last batch beyond the n-th pick were not needed.
  std::erase_if(out, [](const QualifiedCandidate& c) {
    return c.qualification.qualifies() && !c.picked && c.same_design_as == 0;
  });
  return out;
}

std::vector<Individual> pick_creatures(
    const EvolutionState& state, const CreaturePick& pick,
    const std::function<void(const QualifiedCandidate&)>& skipped) {
  if (!pick.qualified) return best_distinct(state, pick.top);
  std::vector<Individual> out;
  for (const QualifiedCandidate& c : best_qualified(
           state, pick.top, std::max(pick.top, pick.candidates), pick.rule, pick.threads)) {
    if (c.picked) {
      out.push_back(c.individual);
    } else if (skipped) {
      skipped(c);
    }
  }
  return out;
}

}  // namespace flyer
