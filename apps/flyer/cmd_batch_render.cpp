#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "experiments/creature_table.h"
#include "model/genome_io.h"
#include "progress.h"
#include "render/filmstrip.h"
#include "render/render_job.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

namespace {

// One creature to render.
struct Item {
  int order = 0;  // in the whole batch, across shards
  std::string id, name, run;
  Genome genome;
  Species species;
  double fitness = 0.0;
};

const char* kIndexHeader =
    "order,id,name,species,run,fitness,mass_kg,wing_area_m2,half_span_m,wing_loading_g_cm2,"
    "aspect_ratio,frequency_hz,average_speed_m_s,v_mp_m_s,movie,still,strip\n";

std::pair<int, int> parse_shard(const std::string& text) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      k < 1 || k > n) {
    throw InputError("--shard: \"" + text + "\" is not K/N with 1 <= K <= N (e.g. 2/4)");
  }
  return {k, n};
}

std::string index_markdown(const std::vector<std::vector<std::string>>& rows) {
  std::string md =
      "| name | species | run | fitness | mass (kg) | wing area (m²) | half span (m) | wing "
      "loading "
      "(g/cm²) | AR | frequency (Hz) | average speed (m/s) | V_mp (m/s) | files |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : rows) {
    auto num = [&](int i, const char* fmt) {
      char b[32];
      std::snprintf(b, sizeof b, fmt, std::stod(c[i]));
      return std::string(b);
    };
    md += "| " + c[2] + " | " + c[3] + " | " + c[4] + " | " + num(5, "%.4f") + " | " +
          num(6, "%.3f") + " | " + num(7, "%.4f") + " | " + num(8, "%.3f") + " | " +
          num(9, "%.3f") + " | " + num(10, "%.2f") + " | " + num(11, "%.2f") + " | " +
          num(12, "%.2f") + " | " + num(13, "%.2f") + " | [movie](" + c[14] + "), [still](" +
          c[15] + "), [strip](" + c[16] + ") |\n";
  }
  return md;
}

std::vector<std::vector<std::string>> read_index_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (line + "\n" != kIndexHeader) throw InputError(path.string() + ": not a batch-render index");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 17)
      throw InputError(path.string() + ": a row has " + std::to_string(cells.size()) +
                       " fields, expected 17");
    rows.push_back(cells);
  }
  return rows;
}

void write_index(const std::filesystem::path& dir, std::vector<std::vector<std::string>> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return std::stoi(a[0]) < std::stoi(b[0]); });
  std::string csv = kIndexHeader;
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) csv += (i ? "," : "") + r[i];
    csv += "\n";
  }
  write_file_atomically(dir / "index.csv", csv);
  write_file_atomically(dir / "index.md", "# Rendered creatures\n\n" + index_markdown(rows));
}

int merge_index(const std::filesystem::path& dir) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::filesystem::path> parts;
  int shards = 0;
  std::vector<int> seen;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    int k = 0, n = 0;
    if (std::sscanf(f.c_str(), "index.shard-%d-of-%d.csv", &k, &n) != 2) continue;
    if (shards != 0 && n != shards)
      throw InputError(dir.string() + ": shard indexes of different splits (" +
                       std::to_string(shards) + " and " + std::to_string(n) + ")");
    shards = n;
    seen.push_back(k);
    parts.push_back(e.path());
    for (auto& r : read_index_rows(e.path())) rows.push_back(r);
  }
  if (ec) throw InputError(dir.string() + ": cannot read the folder");
  if (shards == 0)
    throw InputError(dir.string() + ": no shard indexes (index.shard-K-of-N.csv) to merge");
  std::sort(seen.begin(), seen.end());
  for (int k = 1; k <= shards; ++k) {
    if (!std::binary_search(seen.begin(), seen.end(), k)) {
      throw InputError(dir.string() + ": shard " + std::to_string(k) + " of " +
                       std::to_string(shards) + " has not finished (no index.shard-" +
                       std::to_string(k) + "-of-" + std::to_string(shards) + ".csv)");
    }
  }
  write_index(dir, rows);
  // The folder now holds what one unsharded run writes.
  for (const auto& p : parts) std::filesystem::remove(p, ec);
  std::printf("%s: merged %d shard indexes, %zu creatures\n", dir.c_str(), shards, rows.size());
  return 0;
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
  const int substeps = substeps_from(r);
  std::vector<std::string> runs;
  if (r.count("runs")) runs = r["runs"].as<std::vector<std::string>>();
  for (const auto& extra : positionals(r, 0, 100, "run directories")) runs.push_back(extra);
  if (r.count("merge-index")) {
    if (!runs.empty() || r.count("shard")) throw InputError("--merge-index takes only the folder");
    return merge_index(r["merge-index"].as<std::string>());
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
  // Rasterizer threads shared out among the jobs.
  if (std::getenv("LP_NUM_THREADS") == nullptr) {
    setenv("LP_NUM_THREADS", std::to_string(std::max(1u, cores / jobs)).c_str(), 1);
  }
  const std::filesystem::path out = r["out"].as<std::string>();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw InputError("--out: cannot create " + out.string());

  // Every creature of the batch, in one order all shards agree on.
  std::vector<Item> items;
  std::vector<std::string> bases;
  for (const auto& dir : runs) {
    const EvolutionState state = read_checkpoint(dir);
    std::string base = std::filesystem::path(dir).lexically_normal().filename().string();
    if (base.empty() || base == ".") base = "run";
    for (const auto& b : bases) {
      if (b == base) base += "-" + std::to_string(bases.size() + 1);
    }
    bases.push_back(base);
    const std::string prefix = species_prefix(state.config.species.name);
    int k = 0;
    for (const Individual& i : best_distinct(state, top)) {
      Item it;
      it.order = static_cast<int>(items.size());
      it.name = prefix + std::to_string(++k);
      it.id = base + "-" + it.name;
      it.run = dir;
      it.genome = i.genome;
      it.genome.name = it.name;
      it.species = state.config.species;
      it.fitness = i.result.fitness;
      items.push_back(it);
    }
  }
  std::vector<Item> mine;
  for (const Item& it : items) {
    if (it.order % shards == shard - 1) mine.push_back(it);
  }

  char settings[256];
  // The flight's physics is part of the stamp: other sub-steps re-render.
  std::snprintf(settings, sizeof settings, "%dx%d %s %.6g s, substeps %s, flyer %s", ro.width,
                ro.height, camera_mode_name(ro.camera), ro.seconds,
                substeps == 0 ? "auto" : std::to_string(substeps).c_str(), FLYER_VERSION);
  std::vector<std::vector<std::string>> rows(mine.size());
  std::atomic<std::size_t> next{0}, done{0}, skipped{0};
  std::mutex mutex;
  std::exception_ptr error;
  Progress progress;
  const auto t0 = std::chrono::steady_clock::now();
  auto work = [&] {
    for (;;) {
      const std::size_t k = next++;
      if (k >= mine.size()) return;
      const Item& it = mine[k];
      try {
        const std::string genome_text = genome_to_text(it.genome);
        const std::uint64_t stamp_hash = fnv1a(genome_text + settings);
        const auto movie = out / (it.id + ".mp4"), still = out / (it.id + ".png"),
                   strip = out / (it.id + "_strip.png"), stamp = out / (it.id + ".stamp.json");
        Json row;
        bool fresh = false;
        if (std::filesystem::exists(stamp) && std::filesystem::exists(movie) &&
            std::filesystem::exists(still) && std::filesystem::exists(strip)) {
          try {
            const Json s = parse_json(read_file(stamp), stamp.string());
            fresh = s.value("hash", std::string()) == std::to_string(stamp_hash);
            if (fresh) row = s["row"];
          } catch (const InputError&) {
            fresh = false;
          }
        }
        if (!fresh) {
          FlightRecording rec;
          const CreatureRow m =
              measure_creature(it.genome, it.species, it.name, 45.0, &rec, substeps);
          RenderOptions o = ro;
          o.seconds = std::min(ro.seconds, rec.time.back());
          render_movie(rec, o, movie, {});
          RenderOptions so = o;
          so.aa = AntiAliasing::kMsaa;
          write_png(still, render_still(rec, so, 0.5 * o.seconds));
          FilmstripOptions fo;
          fo.camera = CameraMode::kSide;
          fo.count = 8;
          fo.every = std::max(
              1, static_cast<int>(std::lround(0.5 * rec.cycle_period_s / rec.time_step_s)));
          fo.start = std::min(rec.frame_count() - 1 - 7 * fo.every,
                              static_cast<int>(std::lround(2.0 / rec.time_step_s)));
          if (fo.start < 0) {
            fo.start = 0;
            fo.every = std::max(1, (rec.frame_count() - 1) / 7);
          }
          write_png(strip, render_filmstrip(rec, fo));
          write_file_atomically(out / (it.id + ".genome.json"), genome_text);
          const Morphometrics& mm = m.morphometrics;
          row = {{"mass_kg", mm.mass_kg},
                 {"wing_area_m2", mm.wing_area_m2},
                 {"half_span_m", mm.half_span_m},
                 {"wing_loading_g_cm2", mm.wing_loading_g_cm2()},
                 {"aspect_ratio", mm.aspect_ratio},
                 {"frequency_hz", mm.frequency_hz},
                 {"average_speed_m_s", m.flight.mean_speed_m_s},
                 {"v_mp_m_s", mm.v_mp_m_s}};
          write_file_atomically(
              stamp,
              Json{{"hash", std::to_string(stamp_hash)}, {"settings", settings}, {"row", row}}.dump(
                  2) +
                  "\n");
        } else {
          ++skipped;
        }
        char buf[64];
        std::vector<std::string> cells = {std::to_string(it.order), it.id, it.name, it.species.name,
                                          it.run};
        std::snprintf(buf, sizeof buf, "%.9g", it.fitness);
        cells.push_back(buf);
        for (const char* key : {"mass_kg", "wing_area_m2", "half_span_m", "wing_loading_g_cm2",
                                "aspect_ratio", "frequency_hz", "average_speed_m_s", "v_mp_m_s"}) {
          std::snprintf(buf, sizeof buf, "%.9g", row[key].get<double>());
          cells.push_back(buf);
        }
        cells.push_back(movie.filename().string());
        cells.push_back(still.filename().string());
        cells.push_back(strip.filename().string());
        rows[k] = cells;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        next = mine.size();  // stop handing out work
        return;
      }
      const std::size_t d = ++done;
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char line[160];
      std::snprintf(line, sizeof line, "creature %zu/%zu  (%zu up to date)  ETA %s", d, mine.size(),
                    skipped.load(), format_duration(el / d * (mine.size() - d)).c_str());
      progress.show(line, true);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(mine.size())); ++j)
    threads.emplace_back(work);
  for (auto& t : threads) t.join();
  progress.finish();
  if (error) std::rethrow_exception(error);
  if (shards == 1) {
    write_index(out, rows);
  } else {
    std::string csv = kIndexHeader;
    for (const auto& row : rows) {
      for (std::size_t i = 0; i < row.size(); ++i) csv += (i ? "," : "") + row[i];
      csv += "\n";
    }
    char name[64];
    std::snprintf(name, sizeof name, "index.shard-%d-of-%d.csv", shard, shards);
    write_file_atomically(out / name, csv);
  }
  std::printf("%s: %zu creatures (%zu rendered, %zu up to date)%s\n", out.c_str(), mine.size(),
              mine.size() - skipped.load(), skipped.load(),
              shards > 1
                  ? (", shard " + std::to_string(shard) + " of " + std::to_string(shards)).c_str()
                  : "");
  return 0;
}

}  // namespace flyer::cli
