#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "evolve/checkpoint.h"
#include "evolve/skeleton_census.h"

namespace flyer::cli {

OptionTable skeletons_options() {
  OptionTable table(
      "skeletons", "RUN_DIR... [--top N] [--json]",
      "The skeletons of an evolution run's population (its latest checkpoint), commonest "
      "first: each wing's joint types root to tip, as flyer best --designs skeleton tells "
      "designs apart, how many of the population's creatures have it and the fittest of them. "
      "Every cell of the grid counts, viable or not; the hall of fame does not. With several "
      "runs, one block each.");
  table.add({int_opt("top", "10", 1, 1e6, "Skeletons to list per run (the count is of all)"),
             flag_opt("json", "Print a JSON array, one object per run")});
  return table;
}

namespace {

std::string joints_text(const std::vector<JointType>& joints) {
  std::string text;
  for (JointType j : joints) text += (text.empty() ? "" : ",") + std::string(joint_type_name(j));
  return text;
}

}  // namespace

int run_skeletons(int argc, char** argv) {
  const OptionTable table = skeletons_options();
  const Args r = table.parse(argc, argv);
  const std::vector<std::string> dirs =
      r.positionals(1, 1000, "RUN_DIR... (flyer evolve run directories)");
  const std::size_t top = static_cast<std::size_t>(r.integer("top"));
  Json runs = Json::array();
  for (const std::string& dir : dirs) {
    const EvolutionState state = read_checkpoint(dir);
    const std::vector<SkeletonCount> census = skeleton_census(state);
    if (r.flag("json")) {
      Json list = Json::array();
      for (std::size_t k = 0; k < census.size() && k < top; ++k) {
        Json joints = Json::array();
        for (JointType j : census[k].joints) joints.push_back(joint_type_name(j));
        list.push_back({{"joints", joints},
                        {"creatures", census[k].creatures},
                        {"fittest_id", census[k].fittest.id},
                        {"fittest_fitness", census[k].fittest.result.fitness}});
      }
      runs.push_back({{"run", dir},
                      {"generation", state.generation},
                      {"creatures", state.cells.size()},
                      {"skeletons", census.size()},
                      {"commonest", list}});
      continue;
    }
    std::printf("%s: generation %d, %zu creatures, %zu skeletons\n", dir.c_str(), state.generation,
                state.cells.size(), census.size());
    std::printf("%9s %8s %10s %8s  %s\n", "creatures", "segments", "fittest_id", "fitness",
                "joints (root first)");
    for (std::size_t k = 0; k < census.size() && k < top; ++k) {
      const SkeletonCount& c = census[k];
      std::printf("%9d %8zu %10llu %8.4f  %s\n", c.creatures, c.joints.size(),
                  static_cast<unsigned long long>(c.fittest.id), c.fittest.result.fitness,
                  joints_text(c.joints).c_str());
    }
  }
  if (r.flag("json")) std::cout << runs.dump(2) << "\n";
  return 0;
}

}  // namespace flyer::cli
