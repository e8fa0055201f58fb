#include "jobs/batch_render.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/format.h"
#include "core/hash.h"
#include "core/json_fields.h"
#include "core/version.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "evolve/convergence.h"
#include "experiments/creature_table.h"
#include "experiments/disturbance.h"
#include "export/viewer_data.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/species.h"
#include "render/filmstrip.h"
#include "render/montage.h"
#include "render/render_tags.h"
#include "render/video/png_writer.h"

namespace flyer {

namespace {

// One creature to render.
struct Item {
  int order = 0;  // in the whole batch, across shards
  std::string id, name, run;
  Genome genome;
  Species species;
  double fitness = 0.0;
};

// Every creature of the batch, in one order all shards agree on.
std::vector<Item> batch_items(const BatchRequest& req) {
  std::vector<Item> items;
  std::vector<std::string> bases;
  for (const auto& dir : req.runs) {
    const EvolutionState state = read_checkpoint(dir);
    std::string base = dir.lexically_normal().filename().string();
    if (base.empty() || base == ".") base = "run";
    for (const auto& b : bases) {
      if (b == base) base += "-" + std::to_string(bases.size() + 1);
    }
    bases.push_back(base);
    const std::string prefix = species_prefix(state.config.species.name);
    int k = 0;
    for (const Individual& i : best_distinct(state, req.top)) {
      Item it;
      it.order = static_cast<int>(items.size());
      it.name = prefix + std::to_string(++k);
      it.id = base + "-" + it.name;
      it.run = dir.string();
      it.genome = i.genome;
      it.genome.name = it.name;
      it.species = state.config.species;
      it.fitness = i.result.fitness;
      items.push_back(it);
    }
  }
  return items;
}

// The article's three disturbances (SPEC section 11) with `flyer disturb`'s defaults: pitch up
// and down, 10 N m for 10 steps, and roll, 100 N m for one step; each its metrics, or why there
// are none (a flight that ends before the impulse, or before the 2000 steps after it).
Json disturbance_json(const Item& it, int substeps) {
  const CreatureModel model = develop(it.genome, it.species);
  Json out = Json::object();
  for (const auto& [name, axis, torque, steps] :
       {std::tuple{"pitch_up", DisturbanceAxis::kPitchUp, 10.0, 10},
        std::tuple{"pitch_down", DisturbanceAxis::kPitchDown, 10.0, 10},
        std::tuple{"roll", DisturbanceAxis::kRoll, 100.0, 1}}) {
    DisturbanceSpec spec;
    spec.axis = axis;
    spec.torque = torque;
    spec.steps = steps;
    spec.substeps = substeps;
    try {
      Json m = run_disturbance(model, spec).metrics;
      m["torque_n_m"] = torque;
      m["steps"] = steps;
      out[name] = m;
    } catch (const InputError& e) {
      out[name] = {{"none", e.what()}};
    }
  }
  return out;
}

// The movie, still, strip and genome of one creature; the Table 2 values of its row.
void render_item(const Item& it, const BatchRequest& req, const std::string& genome_text,
                 IndexRow& row) {
  const auto& out = req.out;
  FlightRecording rec;
  const CreatureRow m = measure_creature(it.genome, it.species, it.name, 45.0, &rec, req.substeps);
  RenderOptions o = req.render;
  o.seconds = std::min(req.render.seconds, rec.time.back());
  // Playback 0 asks for one per creature: slow enough to show its wingbeat.
  if (o.playback == 0.0) {
    o.playback =
        playback_for_wingbeat(rec.cycle_period_s > 0 ? 1.0 / rec.cycle_period_s : 0.0, o.fps);
  }
  row.playback = o.playback;
  render_movie(rec, o, out / row.movie, {});
  RenderOptions so = o;
  so.aa = AntiAliasing::kMsaa;
  write_png(out / row.still, render_still(rec, so, 0.5 * o.seconds),
            still_provenance(rec, so, 0.5 * o.seconds));
  FilmstripOptions fo;
  fo.camera = CameraMode::kSide;
  fo.count = 8;
  // Near half a beat apart, at eight phases of it (exactly half shows only two).
  fo.every = wingbeat_every(rec.cycle_period_s, rec.time_step_s, 0.5 * rec.cycle_period_s, 8);
  fo.start = std::min(rec.frame_count() - 1 - 7 * fo.every,
                      static_cast<int>(std::lround(2.0 / rec.time_step_s)));
  if (fo.start < 0) {
    fo.start = 0;
    fo.every = std::max(1, (rec.frame_count() - 1) / 7);
  }
  write_png(out / row.strip, render_filmstrip(rec, fo), filmstrip_provenance(rec, fo));
  write_file_atomically(out / (it.id + ".genome.json"), genome_text);
  if (req.report_data) {
    write_file_atomically(out / (it.id + ".flight.js"), viewer_flight_script(rec, it.id));
    CreatureRow named = m;
    named.source = it.run;
    named.fitness = it.fitness;
    write_file_atomically(out / (it.id + ".row.csv"), creature_table_csv({named}));
    // The convergence verdict (SPEC section 7): the 45 s flight again at twice its sub-steps.
    const ConvergenceFlight coarse = fly_for_convergence(it.genome, it.species, 45.0, req.substeps);
    const ConvergenceFlight fine =
        fly_for_convergence(it.genome, it.species, 45.0, 2 * coarse.substeps);
    const std::vector<std::string> differences = convergence_differences(coarse, fine);
    write_file_atomically(out / (it.id + ".disturb.json"),
                          disturbance_json(it, req.substeps).dump(2) + "\n");
    write_file_atomically(out / (it.id + ".converge.json"), Json{{"converged", differences.empty()},
                                                                 {"substeps", coarse.substeps},
                                                                 {"seconds", 45.0},
                                                                 {"differences", differences}}
                                                                    .dump(2) +
                                                                "\n");
  }
  const Morphometrics& mm = m.morphometrics;
  row.mass_kg = mm.mass_kg;
  row.wing_area_m2 = mm.wing_area_m2;
  row.half_span_m = mm.half_span_m;
  row.wing_loading_g_cm2 = mm.wing_loading_g_cm2();
  row.aspect_ratio = mm.aspect_ratio;
  row.frequency_hz = mm.frequency_hz;
  row.average_speed_m_s = m.flight.mean_speed_m_s;
  row.v_mp_m_s = mm.v_mp_m_s;
}

// The measured values of a row as its stamp keeps them.
Json measured_json(const IndexRow& r) {
  return {{"mass_kg", r.mass_kg},
          {"wing_area_m2", r.wing_area_m2},
          {"half_span_m", r.half_span_m},
          {"wing_loading_g_cm2", r.wing_loading_g_cm2},
          {"aspect_ratio", r.aspect_ratio},
          {"frequency_hz", r.frequency_hz},
          {"average_speed_m_s", r.average_speed_m_s},
          {"v_mp_m_s", r.v_mp_m_s},
          {"playback", r.playback}};
}

void measured_from_json(const Json& j, IndexRow& r) {
  r.mass_kg = j.at("mass_kg").get<double>();
  r.wing_area_m2 = j.at("wing_area_m2").get<double>();
  r.half_span_m = j.at("half_span_m").get<double>();
  r.wing_loading_g_cm2 = j.at("wing_loading_g_cm2").get<double>();
  r.aspect_ratio = j.at("aspect_ratio").get<double>();
  r.frequency_hz = j.at("frequency_hz").get<double>();
  r.average_speed_m_s = j.at("average_speed_m_s").get<double>();
  r.v_mp_m_s = j.at("v_mp_m_s").get<double>();
  r.playback = j.at("playback").get<double>();
}

// A montage per species of its creatures in batch order, their flights flown again for the
// movie's seconds (the same first seconds as their own movies: the physics is deterministic);
// skipped when its stamp (genomes and settings) is up to date.
void render_montages(const BatchRequest& req, const std::vector<Item>& items,
                     const std::vector<IndexRow>& rows, const std::string& settings,
                     BatchResult& result) {
  std::map<std::string, std::vector<std::size_t>> by_species;
  for (std::size_t k = 0; k < items.size(); ++k) by_species[items[k].species.name].push_back(k);
  for (const auto& [species, members] : by_species) {
    const auto path = req.out / (species + "_montage.mp4");
    const auto stamp = req.out / (species + "_montage.stamp.json");
    std::string key = settings;
    for (std::size_t k : members) key += genome_to_text(items[k].genome);
    const std::string hash = std::to_string(fnv1a(key));
    result.montages.push_back(path);
    if (std::filesystem::exists(path) && std::filesystem::exists(stamp)) {
      try {
        if (parse_json(read_file(stamp), stamp.string()).value("hash", "") == hash) continue;
      } catch (const std::exception&) {
      }
    }
    std::vector<FlightRecording> flights(members.size());
    std::vector<std::string> labels;
    MontageOptions mo;
    mo.render = req.render;
    double playback = 1.0;
    for (std::size_t j = 0; j < members.size(); ++j) {
      const Item& it = items[members[j]];
      measure_creature(it.genome, it.species, it.name, req.render.seconds, &flights[j],
                       req.substeps);
      labels.push_back(it.name);
      playback = std::min(playback, rows[members[j]].playback);  // the slowest member's
    }
    if (mo.render.playback == 0.0) mo.render.playback = playback;
    render_montage(flights, labels, mo, path);
    write_file_atomically(stamp, Json{{"hash", hash}, {"settings", settings}}.dump(2) + "\n");
    ++result.montages_rendered;
  }
}

void write_index(const std::filesystem::path& dir, const std::vector<IndexRow>& rows) {
  write_file_if_changed(dir / "index.csv", index_csv(rows));
  std::vector<IndexRow> sorted = rows;
  std::sort(sorted.begin(), sorted.end(),
            [](const IndexRow& a, const IndexRow& b) { return a.order < b.order; });
  write_file_if_changed(dir / "index.md", "# Rendered creatures\n\n" + index_markdown(sorted));
}

}  // namespace

BatchResult batch_render(const BatchRequest& req, const BatchProgress& progress) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  // Rasterizer threads shared out among the jobs.
  if (std::getenv("LP_NUM_THREADS") == nullptr) {
    setenv("LP_NUM_THREADS", std::to_string(std::max(1u, cores / req.jobs)).c_str(), 1);
  }
  std::error_code ec;
  std::filesystem::create_directories(req.out, ec);
  if (ec || !std::filesystem::is_directory(req.out))
    throw InputError("--out: cannot create " + req.out.string());
  // A batch killed before left its unfinished files under temporary names.
  remove_stale_temporaries(req.out);

  std::vector<Item> mine;
  for (Item& it : batch_items(req)) {
    if (it.order % req.shards == req.shard - 1) mine.push_back(std::move(it));
  }
  const RenderOptions& ro = req.render;
  char settings[256];
  // The flight's physics is part of the stamp: other sub-steps re-render.
  std::snprintf(
      settings, sizeof settings, "%dx%d %s %.6g s, playback %s, shadow %s, substeps %s, flyer %s",
      ro.width, ro.height, camera_mode_name(ro.camera), ro.seconds,
      ro.playback == 0.0 ? "auto" : format_number(ro.playback).c_str(), ro.shadow ? "on" : "off",
      req.substeps == 0 ? "auto" : std::to_string(req.substeps).c_str(), flyer_build_version());
  BatchResult result;
  result.rows.resize(mine.size());
  std::atomic<std::size_t> next{0}, done{0}, skipped{0};
  std::mutex mutex;
  std::exception_ptr error;
  const auto t0 = std::chrono::steady_clock::now();
  auto work = [&] {
    for (;;) {
      const std::size_t k = next++;
      if (k >= mine.size()) return;
      const Item& it = mine[k];
      try {
        IndexRow& row = result.rows[k];
        row.order = it.order;
        row.id = it.id;
        row.name = it.name;
        row.species = it.species.name;
        row.run = it.run;
        row.fitness = it.fitness;
        row.movie = it.id + ".mp4";
        row.still = it.id + ".png";
        row.strip = it.id + "_strip.png";
        const std::string genome_text = genome_to_text(it.genome);
        const std::uint64_t stamp_hash = fnv1a(genome_text + settings);
        const auto stamp = req.out / (it.id + ".stamp.json");
        bool fresh = false;
        if (std::filesystem::exists(stamp) && std::filesystem::exists(req.out / row.movie) &&
            std::filesystem::exists(req.out / row.still) &&
            std::filesystem::exists(req.out / row.strip) &&
            (!req.report_data || (std::filesystem::exists(req.out / (it.id + ".flight.js")) &&
                                  std::filesystem::exists(req.out / (it.id + ".row.csv"))))) {
          try {
            const Json s = parse_json(read_file(stamp), stamp.string());
            fresh = s.value("hash", std::string()) == std::to_string(stamp_hash);
            if (fresh) measured_from_json(s.at("row"), row);
          } catch (const std::exception&) {
            fresh = false;  // a damaged stamp: render again
          }
        }
        if (!fresh) {
          render_item(it, req, genome_text, row);
          write_file_atomically(stamp, Json{{"hash", std::to_string(stamp_hash)},
                                            {"settings", settings},
                                            {"row", measured_json(row)}}
                                               .dump(2) +
                                           "\n");
        } else {
          ++skipped;
        }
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
      if (progress) progress(line);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(req.jobs, static_cast<int>(mine.size())); ++j)
    threads.emplace_back(work);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  result.up_to_date = skipped.load();
  result.rendered = mine.size() - result.up_to_date;
  if (req.montage) {
    if (req.shards > 1)
      throw InputError("--montage: not with --shard (a montage needs every creature)");
    render_montages(req, mine, result.rows, settings, result);
  }
  if (req.shards == 1) {
    write_index(req.out, result.rows);
    result.index = req.out / "index.csv";
  } else {
    char name[64];
    std::snprintf(name, sizeof name, "index.shard-%d-of-%d.csv", req.shard, req.shards);
    result.index = req.out / name;
    write_file_atomically(result.index, index_csv(result.rows));
  }
  return result;
}

MergeResult merge_index(const std::filesystem::path& dir) {
  std::vector<IndexRow> rows;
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
    for (auto& r : read_index_csv(e.path())) rows.push_back(std::move(r));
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
  return {shards, rows.size()};
}

}  // namespace flyer
