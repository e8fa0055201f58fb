// Batch renders (SPEC section 12): for the best distinct creatures of every run, a movie, a
// still and a film strip each, with the same camera and size, in parallel, skipping what is up
// to date, listed in index.csv and index.md. Shards split one batch over machines.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "jobs/index.h"
#include "render/render_job.h"

namespace flyer {

struct BatchRequest {
  std::vector<std::filesystem::path> runs;  ///< flyer evolve run directories
  int top = 4;                              ///< Creatures per run.
  std::filesystem::path out;
  int jobs = 1;               ///< Creatures rendered at once.
  int shard = 1, shards = 1;  ///< Render every shards-th creature from the shard-th.
  /// Size, camera and length of every movie; playback 0 picks one per creature
  /// (playback_for_wingbeat).
  RenderOptions render;
  int substeps = 0;  ///< Physics sub-steps of the flights (0: automatic).
  /// Also one montage per species (SPECIES_montage.mp4: its creatures tiled, in batch order);
  /// unsharded batches only.
  bool montage = false;
  /// Also, per creature, what `flyer report` shows beside the pictures: ID.flight.js (the
  /// viewer's flight, export/viewer_data.h), ID.row.csv (its Tables 2 and 3 row) and
  /// ID.converge.json (its convergence verdict: the 45 s flight at twice the sub-steps) and
  /// ID.disturb.json (pitch up, pitch down and roll disturbances, as flyer disturb's defaults).
  bool report_data = false;
};

struct BatchResult {
  std::vector<IndexRow> rows;  ///< This shard's creatures.
  std::size_t rendered = 0, up_to_date = 0;
  std::filesystem::path index;                  ///< index.csv, or index.shard-K-of-N.csv
  std::vector<std::filesystem::path> montages;  ///< One per species with --montage.
  std::size_t montages_rendered = 0;
};

/// Called with a status line after each creature.
using BatchProgress = std::function<void(const std::string&)>;

/// Renders the batch. InputError for a run that cannot be read or a folder that cannot be made.
BatchResult batch_render(const BatchRequest& request, const BatchProgress& progress = nullptr);

struct MergeResult {
  int shards = 0;
  std::size_t creatures = 0;
};

/// Joins the shard indexes in `dir` into index.csv and index.md and removes them; InputError
/// unless every shard of one split has finished.
MergeResult merge_index(const std::filesystem::path& dir);

}  // namespace flyer
