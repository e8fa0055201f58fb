#include <cstdio>
#include <thread>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "jobs/batch_render.h"
#include "progress.h"

namespace flyer::cli {

namespace {

std::pair<int, int> parse_shard(const std::string& text) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      k < 1 || k > n) {
    throw InputError("--shard: \"" + text + "\" is not K/N with 1 <= K <= N (e.g. 2/4)");
  }
  return {k, n};
}

}  // namespace

OptionTable batch_render_options() {
  OptionTable table(
      "batch-render",
      "--runs RUN_DIR... [--top N] --out DIR [--threads J] [--shard K/N]\n  or: flyer batch-render "
      "--merge-index DIR",
      "For the best N distinct creatures of every run: an MP4, a still and a film strip each, all "
      "with the same camera, lighting and size, rendered in parallel; outputs already up to date "
      "are skipped. DIR/index.csv and DIR/index.md list them with their Table 2 values. With "
      "--shard K/N only every N-th creature (from the K-th) is rendered and the index is written "
      "as index.shard-K-of-N.csv; --merge-index joins those.");
  table
      .add({required(list_opt("runs", "Run directories (or give them as RUN_DIR...)"),
                     "one or more flyer evolve run directories"),
            int_opt("top", "4", 1, 100, "Creatures per run"),
            required(text_opt("out", nullptr, "Output folder"), "the output folder"),
            int_opt("threads", nullptr, 1, 256,
                    "Creatures rendered at once (default: cores / 2, at least 1)"),
            real_opt("seconds", "10", 0.1, 45, "Seconds of flight in each movie"),
            int_opt("width", "1280", 16, 8192, "Width"),
            int_opt("height", "720", 16, 8192, "Height"),
            text_opt("camera", "chase", "Camera of every movie"),
            text_opt("shard", nullptr, "Render only shard K of N"),
            text_opt("merge-index", nullptr, "Merge the shard indexes in this folder"),
            flag_opt("montage", "Also one montage per species: SPECIES_montage.mp4"),
            substeps_option(), quiet_option()})
      .add(movie_options(true))
      .alias("jobs", "threads");
  return table;
}

int run_batch_render(int argc, char** argv) {
  const OptionTable table = batch_render_options();
  const Args r = table.parse(argc, argv);
  std::vector<std::string> runs = r.list("runs");
  for (const auto& extra : r.positionals(0, 100, "run directories")) runs.push_back(extra);
  if (r.given("merge-index")) {
    if (!runs.empty() || r.given("shard")) throw InputError("--merge-index takes only the folder");
    const std::filesystem::path dir = r.text("merge-index");
    const MergeResult m = merge_index(dir);
    std::printf("%s: merged %d shard indexes, %zu creatures\n", dir.c_str(), m.shards, m.creatures);
    return 0;
  }
  if (runs.empty()) r.require("runs");
  r.require("out");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  BatchRequest req;
  req.runs.assign(runs.begin(), runs.end());
  req.top = static_cast<int>(r.integer("top"));
  req.out = r.text("out");
  req.jobs = r.given("threads") ? static_cast<int>(r.integer("threads"))
                                : static_cast<int>(std::max(1u, cores / 2));
  std::tie(req.shard, req.shards) =
      r.given("shard") ? parse_shard(r.text("shard")) : std::pair{1, 1};
  req.render.width = static_cast<int>(r.integer("width"));
  req.render.height = static_cast<int>(r.integer("height"));
  req.render.width -= req.render.width % 2;
  req.render.height -= req.render.height % 2;
  req.render.seconds = r.real("seconds");
  req.render.camera = camera_mode_from_name(r.text("camera"));
  movie_options_from(r, req.render);
  req.montage = r.flag("montage");
  if (req.montage && r.given("shard"))
    throw InputError("--montage: not with --shard (a montage needs every creature)");
  req.substeps = substeps_from(r);
  Progress progress(r.flag("quiet"));
  const BatchResult res =
      batch_render(req, [&](const std::string& line) { progress.log("batch-render: " + line); });
  progress.finish();
  const std::size_t n = res.rows.size();
  std::printf(
      "%s: %zu creatures (%zu rendered, %zu up to date)%s\n", req.out.c_str(), n, res.rendered,
      res.up_to_date,
      req.shards > 1
          ? (", shard " + std::to_string(req.shard) + " of " + std::to_string(req.shards)).c_str()
          : "");
  for (const auto& m : res.montages) std::printf("%s\n", m.c_str());
  if (req.montage) std::printf("%zu montages rendered\n", res.montages_rendered);
  return 0;
}

}  // namespace flyer::cli
