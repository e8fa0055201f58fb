#include "jobs/table.h"

#include <cstdio>

#include "evolve/checkpoint.h"
#include "model/genome_io.h"
#include "model/species.h"
#include "recording/flight_summary.h"

namespace flyer {

std::vector<CreatureRow> creature_table_rows(const TableRequest& req) {
  std::vector<CreatureRow> rows;
  auto measured = [&](const Genome& g, const Species& species, const std::string& source) {
    CreatureRow row = measure_creature(g, species, g.name, req.seconds, nullptr, req.substeps);
    row.source = source;
    if (req.progress) {
      char line[512];
      std::snprintf(line, sizeof line, "%s %s flown (%.1f s, %s)", source.c_str(), g.name.c_str(),
                    row.flight.flight_time_s, end_reason_name(row.flight.end_reason));
      req.progress(line);
    }
    return row;
  };
  for (const auto& dir : req.runs) {
    const EvolutionState state = read_checkpoint(dir);
    const std::string prefix = species_prefix(state.config.species.name);
    int k = 0;
    for (const Individual& i : pick_creatures(state, req.pick, [&](const QualifiedCandidate& c) {
           if (req.skipped) req.skipped(dir, c);
         })) {
      Genome g = i.genome;
      g.name = prefix + std::to_string(++k);
      rows.push_back(measured(g, state.config.species, dir.string()));
      rows.back().fitness = i.result.fitness;
    }
  }
  for (const auto& path : req.creatures) {
    Genome g = read_genome_file(path);
    if (g.name.empty()) g.name = path.stem().string();
    rows.push_back(measured(g, load_species(g.species), path.string()));
  }
  if (!req.article) return rows;
  return beside_article(rows,
                        read_article_creatures(asset_dir() / "data" / "article_creatures.csv"));
}

}  // namespace flyer
