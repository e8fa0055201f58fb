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

int run_batch_render(int argc, char** argv) {
  auto options = make_options(
      "batch-render",
      "--runs RUN_DIR... --top N --out DIR [--jobs J] [--shard K/N]\n  or: flyer batch-render "
      "--merge-index DIR",
      "For the best N distinct creatures of every run: an MP4, a still and a film strip each, all "
      "with the same camera, lighting and size, rendered in parallel; outputs already up to date "
      "are skipped. DIR/index.csv and DIR/index.md list them with their Table 2 values. With "
      "--shard K/N only every N-th creature (from the K-th) is rendered and the index is written "
      "as index.shard-K-of-N.csv; --merge-index joins those.");
  options.add_options()("runs", "Run directories", cxxopts::value<std::vector<std::string>>())(
      "top", "Creatures per run", cxxopts::value<int>()->default_value("4"))(
      "out", "Output folder", cxxopts::value<std::string>())(
      "jobs", "Creatures rendered at once (default: cores / 2, at least 1)", cxxopts::value<int>())(
      "seconds", "Length of each movie (s)", cxxopts::value<double>()->default_value("10"))(
      "width", "Width", cxxopts::value<int>()->default_value("1280"))(
      "height", "Height", cxxopts::value<int>()->default_value("720"))(
      "camera", "Camera of every movie", cxxopts::value<std::string>()->default_value("chase"))(
      "shard", "Render only shard K of N", cxxopts::value<std::string>())(
      "merge-index", "Merge the shard indexes in this folder", cxxopts::value<std::string>());
  add_substeps_option(options);
  const auto r = parse(options, argc, argv);
  std::vector<std::string> runs;
  if (r.count("runs")) runs = r["runs"].as<std::vector<std::string>>();
  for (const auto& extra : positionals(r, 0, 100, "run directories")) runs.push_back(extra);
  if (r.count("merge-index")) {
    if (!runs.empty() || r.count("shard")) throw InputError("--merge-index takes only the folder");
    const std::filesystem::path dir = r["merge-index"].as<std::string>();
    const MergeResult m = merge_index(dir);
    std::printf("%s: merged %d shard indexes, %zu creatures\n", dir.c_str(), m.shards, m.creatures);
    return 0;
  }
  if (runs.empty()) throw InputError("--runs: required (one or more flyer evolve run directories)");
  if (!r.count("out")) throw InputError("--out: required (the output folder)");
  const int top = r["top"].as<int>();
  require_range("top", top, 1, 100);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs =
      r.count("jobs") ? r["jobs"].as<int>() : static_cast<int>(std::max(1u, cores / 2));
  require_range("jobs", jobs, 1, 256);
  auto [shard, shards] =
      r.count("shard") ? parse_shard(r["shard"].as<std::string>()) : std::pair{1, 1};
  RenderOptions ro;
  ro.width = r["width"].as<int>();
  ro.height = r["height"].as<int>();
  require_range("width", ro.width, 16, 8192);
  require_range("height", ro.height, 16, 8192);
  ro.width -= ro.width % 2;
  ro.height -= ro.height % 2;
  ro.seconds = r["seconds"].as<double>();
  require_range("seconds", ro.seconds, 0.1, 45);
  ro.camera = camera_mode_from_name(r["camera"].as<std::string>());
  BatchRequest req;
  req.runs.assign(runs.begin(), runs.end());
  req.top = top;
  req.out = r["out"].as<std::string>();
  req.jobs = jobs;
  req.shard = shard;
  req.shards = shards;
  req.render = ro;
  req.substeps = substeps_from(r);
  Progress progress;
  const BatchResult res =
      batch_render(req, [&](const std::string& line) { progress.show(line, true); });
  progress.finish();
  const std::size_t n = res.rows.size();
  std::printf("%s: %zu creatures (%zu rendered, %zu up to date)%s\n", req.out.c_str(), n,
              res.rendered, res.up_to_date,
              shards > 1
                  ? (", shard " + std::to_string(shard) + " of " + std::to_string(shards)).c_str()
                  : "");
  return 0;
}

}  // namespace flyer::cli
