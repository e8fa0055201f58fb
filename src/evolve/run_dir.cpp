#include "evolve/run_dir.h"

#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "evolve/checkpoint.h"
#include "model/genome_io.h"

namespace flyer {

void create_run_dir(const std::filesystem::path& dir, const Json& config) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec)) {
      throw InputError(dir.string() + ": exists and is not a directory");
    }
    if (!std::filesystem::is_empty(dir, ec)) {
      throw InputError(dir.string() +
                       ": is not empty (use --resume to continue a run, or another --out)");
    }
  }
  // config.json first: a run killed at any moment after it can be resumed.
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the run directory: " + ec.message());
  write_file_atomically(dir / "config.json", config.dump(2) + "\n");
}

std::string individual_genome_text(const Individual& i, const std::string& name,
                                   const std::string& run) {
  Genome g = i.genome;
  g.name = name;
  Json meta = {{"id", i.id},
               {"born", i.born},
               {"fitness", i.result.fitness},
               {"scores", eval_result_to_json(i.result)}};
  if (!run.empty()) meta["run"] = run;
  return genome_to_text(g, meta);
}

void save_generation(const std::filesystem::path& dir, const EvolutionState& s) {
  write_checkpoint(dir, s);
  std::string csv = stats_csv_header();
  for (const GenerationStats& g : s.stats) csv += stats_csv_row(g);
  write_file_atomically(dir / "stats.csv", csv);
  // best/ is made here, not with the directory: a resumed run may have lost it.
  std::error_code ec;
  std::filesystem::create_directories(dir / "best", ec);
  if (ec) throw InputError((dir / "best").string() + ": cannot create: " + ec.message());
  char name[32];
  std::snprintf(name, sizeof name, "gen_%04d", s.generation);
  write_file_atomically(dir / "best" / (std::string(name) + ".json"),
                        individual_genome_text(s.best(), name));
  write_file_atomically(dir / "hall_of_fame.json", hall_of_fame_to_json(s).dump(2) + "\n");
}

}  // namespace flyer
