// The cellular genetic algorithm of SPEC section 10: a population on a torus, matings drawn
// generation by generation from one random stream, children evaluated as a batch by any
// Evaluator, replacements and mutation-rate updates applied in the order drawn.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evolve/evaluation.h"
#include "evolve/evaluator.h"
#include "evolve/random.h"
#include "model/genome.h"
#include "model/species.h"

namespace flyer {

/// Everything that decides a run's result (the thread count does not).
struct EvolutionConfig {
  Species species;
  int width = 20;         ///< Grid columns.
  int height = 20;        ///< Grid rows.
  int generations = 100;  ///< Breeding generations after the initial population.
  std::uint64_t seed = 1;
  int matings = 0;  ///< Per generation; 0 means population / 2 (ours).
  EvalOptions eval;
  int hall_of_fame_size = 20;
  /// Ours, the default: a mating's three neighbour picks are three different cells, so the
  /// best individual cannot be replaced by its own child (all three picks landing on it).
  bool distinct_neighbours = true;

  int population() const { return width * height; }
  int matings_per_generation() const { return matings > 0 ? matings : population() / 2; }
};

Json evolution_config_to_json(const EvolutionConfig& c);
EvolutionConfig evolution_config_from_json(const Json& j, const std::string& source);

/// One member of the population (or of the hall of fame).
struct Individual {
  std::uint64_t id = 0;  ///< Unique within a run, in order of creation.
  int born = 0;          ///< Generation it was created in (0: the initial population).
  Genome genome;
  EvalResult result;
  bool operator==(const Individual&) const = default;
};

/// Whether `a` comes before `b` in fitness order (fitter first, ties: the lower id): the order
/// of the hall of fame and of every pick.
bool fitter(const Individual& a, const Individual& b);

Json individual_to_json(const Individual& i);
Individual individual_from_json(const Json& j, const Species& species, const std::string& source);

/// One row of stats.csv.
/// The fields of GenerationStats in stats.csv order: X(type, name, CSV format, doc). One list
/// for the struct, stats.csv and the checkpoint's JSON.
#define FLYER_GENERATION_STATS_FIELDS(X)                                             \
  X(int, generation, "%d", "")                                                       \
  X(long long, evaluations, "%lld", "Evaluations so far in the run (cumulative).")   \
  X(double, best_fitness, "%.9g", "Of the population after the generation.")         \
  X(double, mean_fitness, "%.9g", "")                                                \
  X(double, best_flight_time_s, "%.9g", "Flight time of the best individual.")       \
  X(double, mean_flight_time_s, "%.9g", "")                                          \
  X(double, mean_speed_ratio, "%.9g", "Population means of the sub-scores.")         \
  X(double, mean_equilibrium, "%.9g", "")                                            \
  X(double, mean_moment, "%.9g", "")                                                 \
  X(double, mean_torque, "%.9g", "")                                                 \
  X(int, morph_errors, "%d", "Among this generation's evaluations.")                 \
  X(int, clapping, "%d", "")                                                         \
  X(int, early_terminated, "%d", "")                                                 \
  X(double, wall_s, "%.3f", "Wall time of the generation (machine-dependent).")      \
  X(double, best_speed_ratio, "%.9g", "Of the best individual.")                     \
  X(double, mean_mutation_rate, "%.9g", "")                                          \
  X(int, nonviable_replaced, "%d", "Children redrawn at random because not viable.") \
  X(int, generation_evaluations, "%d", "Evaluations in this generation.")

struct GenerationStats {
#define FLYER_STATS_MEMBER(type, name, format, doc) type name{};
  FLYER_GENERATION_STATS_FIELDS(FLYER_STATS_MEMBER)
#undef FLYER_STATS_MEMBER
};

/// The stats.csv header and one row; `with_wall` false leaves wall_s empty (for comparisons).
std::string stats_csv_header();
std::string stats_csv_row(const GenerationStats& s, bool with_wall = true);
Json generation_stats_to_json(const GenerationStats& s);
GenerationStats generation_stats_from_json(const Json& j, const std::string& source);

/// The whole state of a run: what a checkpoint holds.
struct EvolutionState {
  EvolutionConfig config;
  int generation = -1;            ///< Last completed generation; -1 before the first.
  std::vector<Individual> cells;  ///< The grid, row by row.
  Random rng;                     ///< The run's random stream.
  std::uint64_t next_id = 0;
  long long evaluations = 0;
  std::vector<GenerationStats> stats;
  std::vector<Individual> hall_of_fame;  ///< Best distinct genomes, fitness first.

  /// The fittest individual now.
  const Individual& best() const;
};

/// Called with the state after each generation.
using GenerationObserver = std::function<void(const EvolutionState&)>;

/// Creates and evaluates the initial population (generation 0: random viable genomes, no
/// early termination). Every genome of a run, these and their children, carries the run's
/// launch (config.eval.launch), so that its files fly it as the run did.
EvolutionState start_evolution(const EvolutionConfig& config, Evaluator& evaluator,
                               const EvalProgress& progress = nullptr);

/// Runs one breeding generation: draws config.matings_per_generation() matings and their
/// children from the run's random stream, evaluates the children as one batch (early
/// termination against the threshold of the previous generation, `early_threshold`), then
/// applies the mutation-rate updates and replacements in the order drawn.
void run_generation(EvolutionState& state, Evaluator& evaluator,
                    const EvalProgress& progress = nullptr);

/// A fingerprint of everything deterministic in a state (stats without wall_s, hall of fame,
/// population, random state): equal for equal runs.
std::uint64_t state_fingerprint(const EvolutionState& state);

/// The hall of fame as JSON (hall_of_fame.json): nothing in it depends on the machine.
Json hall_of_fame_to_json(const EvolutionState& state);

}  // namespace flyer
