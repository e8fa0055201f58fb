// Picking a run's best creatures: the fittest individuals of its hall of fame and final
// population that differ visibly from one another.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/enum_names.h"
#include "evolve/evolution.h"
#include "evolve/qualification.h"

namespace flyer {

/// Two creatures are the same design when their mass, half span, wing area and wingbeat
/// frequency all differ by less than this fraction (and they have as many segments).
inline constexpr double kDistinctDifference = 0.02;

/// What makes two picked creatures different designs.
enum class DesignKey {
  kSize,      ///< Mass, half span, wing area or frequency 2% apart, or another segment count.
  kSkeleton,  ///< Another segment count or joint type somewhere along the wing (what the
              ///< article-runs issue calls a distinct design, less the controllers).
};
inline constexpr EnumName<DesignKey> kDesignKeyNames[] = {{DesignKey::kSize, "size"},
                                                          {DesignKey::kSkeleton, "skeleton"}};

/// Whether `a` and `b` are the same design under `key`; false when either is not viable.
bool same_design(const Genome& a, const Genome& b, const Species& species, DesignKey key);

/// Up to `n` individuals of the hall of fame and the final population (and `extra`: another
/// checkpoint's, say), fittest first (ties by id): first one of each distinct design among
/// those within 5% of the best fitness; if a converged population has fewer designs than
/// that, the fittest remaining distinct genomes. The same id or genome counts once.
std::vector<Individual> best_distinct(const EvolutionState& state, int n,
                                      double min_difference = kDistinctDifference,
                                      const std::vector<Individual>& extra = {});

/// A candidate best_qualified looked at and the shipping rule's verdict on it.
struct QualifiedCandidate {
  Individual individual;
  Qualification qualification;
  bool picked = false;
  /// A qualifier left out for a fitter pick of the same design (its id); 0 otherwise.
  std::uint64_t same_design_as = 0;
};

/// Marks which of `flown` (verdicts filled) to pick: up to `n` that qualify, first the
/// fittest of each design under `key` (ties: the first flown), then, when fewer designs than
/// `n` qualify, the other qualifiers, fittest first. Returns how many designs it picked.
int choose_qualified(std::vector<QualifiedCandidate>& flown, const Species& species, int n,
                     DesignKey key = DesignKey::kSize);

/// With DesignKey::kSkeleton, how many creatures of one skeleton best_qualified tries (the
/// fittest first) before it tries the next skeleton's.
inline constexpr int kTriesPerSkeleton = 3;

/// The fittest `n` creatures of the run that meet `rule`, of distinct designs where the run
/// holds them, flown as the run evaluated them (its sub-steps, servo and launch altitude) but
/// launched level, as flyer qualify flies a genome (the run's --launch-bank is how it was bred,
/// not part of the rule; rule.banked_cruise_deg adds the banked flight), a few at a
/// time on `threads` threads, until `n` designs pass (choose_qualified), flying at most
/// `candidates`. kSize flies best_distinct's creatures in fitness order; kSkeleton first those
/// whose run evaluation completed, in rounds of kTriesPerSkeleton per skeleton (skeletons in
/// the order of their fittest creature), never one whose skeleton is already picked until the
/// skeletons run out, and once `n` skeletons qualify only those fitter than the weakest pick
/// (which they would replace). Returns the candidates it flew, in the order flown, each
/// marked, less qualifiers of other designs flown beyond the n-th pick.
std::vector<QualifiedCandidate> best_qualified(const EvolutionState& state, int n, int candidates,
                                               const QualificationRule& rule, int threads,
                                               DesignKey key = DesignKey::kSize,
                                               const std::vector<Individual>& extra = {});

/// The verdicts of the shipping rule on one batch of genomes, in order.
using QualifyBatch = std::function<std::vector<Qualification>(const std::vector<Genome>&)>;

/// best_qualified with the verdicts from `judge`, `batch` genomes at a time: its search apart
/// from the flying (the tests judge by hand).
std::vector<QualifiedCandidate> best_qualified(const EvolutionState& state, int n, int candidates,
                                               std::size_t batch, DesignKey key,
                                               const std::vector<Individual>& extra,
                                               const QualifyBatch& judge);

/// How a command picks a run's creatures (flyer best, table, figures).
struct CreaturePick {
  int top = 4;             ///< How many.
  bool qualified = false;  ///< Only creatures that meet `rule` (best_qualified).
  int candidates = 40;     ///< With `qualified`: how many of the best distinct to look at.
  QualificationRule rule;  ///< With `qualified`.
  int threads = 1;         ///< With `qualified`: flights at once.
  DesignKey designs = DesignKey::kSize;  ///< What counts as another design.
  /// More candidates: earlier checkpoints of the same run (flyer best --also), whose designs
  /// a converged final population may have lost.
  std::vector<Individual> extra;
};

/// The run's creatures as `pick` asks: best_distinct's first `top`, or with `qualified`
/// best_qualified's picks; fittest first. Each candidate that failed the rule is passed to
/// `skipped` (when given) in the order it was flown.
std::vector<Individual> pick_creatures(
    const EvolutionState& state, const CreaturePick& pick,
    const std::function<void(const QualifiedCandidate&)>& skipped = {});

/// A creature picked from one of several runs: the run's index among them, and the creature.
struct RunPick {
  std::size_t run = 0;
  Individual individual;
};

/// pick_creatures over several runs of one species (two seeds, say): each run's own picks,
/// then up to pick.top of them, fittest first (ties: the earlier run), first one of each
/// design under pick.designs, then, where the runs together hold fewer designs, the fittest
/// others. `skipped` gets each run's failed candidates with that run's index. `extra`, empty or
/// one list per run, adds to each run's pick.extra (its earlier checkpoints' creatures:
/// read_earlier_individuals_of_runs). One run gives exactly pick_creatures' picks. The runs
/// must be of one species, and `extra` of their number (std::invalid_argument).
std::vector<RunPick> pick_creatures_from_runs(
    const std::vector<EvolutionState>& runs, const CreaturePick& pick,
    const std::function<void(std::size_t, const QualifiedCandidate&)>& skipped = {},
    const std::vector<std::vector<Individual>>& extra = {});

}  // namespace flyer
