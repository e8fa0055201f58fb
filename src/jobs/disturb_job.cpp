#include "jobs/disturb_job.h"

#include <algorithm>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "recording/recording.h"
#include "render/filmstrip.h"
#include "render/render_tags.h"
#include "render/video/png_writer.h"

namespace flyer {

namespace {

// The runs an earlier call listed in DIR/metrics.json whose folders are still there.
Json earlier_runs(const std::filesystem::path& dir) {
  Json all = Json::array();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "metrics.json", ec)) return all;
  try {
    const Json before = parse_json(read_file(dir / "metrics.json"), "metrics.json");
    for (const Json& m : before.is_array() ? before : Json::array()) {
      if (m.is_object() && m.contains("folder") && m["folder"].is_string() &&
          std::filesystem::is_directory(dir / m["folder"].get<std::string>(), ec)) {
        all.push_back(m);
      }
    }
  } catch (const InputError&) {
    // unreadable: it is written anew from the runs of this call
  }
  return all;
}

void render_run(const DisturbanceResult& res, const DisturbanceSpec& spec,
                const DisturbRequest& request, bool first, const std::filesystem::path& sub) {
  RenderOptions ro = request.movie;
  ro.width -= ro.width % 2;
  ro.height -= ro.height % 2;
  ro.camera = spec.axis == DisturbanceAxis::kRoll ? CameraMode::kChase : CameraMode::kSide;
  ro.ghost = &res.undisturbed;
  if (first && request.warning) {
    const std::string w = wingbeat_warning(res.disturbed, ro);
    if (!w.empty()) request.warning(w);
  }
  render_movie(res.disturbed, ro, sub / "disturbed.mp4", {});
  FilmstripOptions fo;
  fo.start = res.metrics["impulse_step"].get<int>();
  fo.count = 8;
  fo.every = std::max(1, (res.disturbed.frame_count() - 1 - fo.start) / fo.count);
  fo.every = std::min(fo.every, std::max(1, spec.after_steps / 16));
  fo.count = std::min(fo.count, (res.disturbed.frame_count() - 1 - fo.start) / fo.every + 1);
  fo.camera = ro.camera;
  fo.ghost = &res.undisturbed;
  fo.panel_width = fo.panel_height = 240;
  write_png(sub / "sequence.png", render_filmstrip(res.disturbed, fo),
            filmstrip_provenance(res.disturbed, fo));
}

}  // namespace

std::vector<DisturbRun> disturb_job(const CreatureModel& model, const DisturbRequest& request,
                                    const std::function<void(const DisturbRun&)>& on_run) {
  const std::filesystem::path& dir = request.out;
  std::error_code ec;
  const bool created = !std::filesystem::exists(dir, ec);
  std::filesystem::create_directory(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError("--out: cannot create " + dir.string());
  }
  // A failed run leaves nothing behind: the folder it made goes with it.
  struct RemoveUnlessKept {
    std::filesystem::path dir;
    bool armed;
    ~RemoveUnlessKept() {
      std::error_code ignored;
      if (armed) std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{dir, created};

  // A rerun into the folder keeps the runs it does not fly again, and metrics.json lists them.
  Json all = earlier_runs(dir);
  std::vector<DisturbRun> runs;
  for (double torque : request.torques) {
    DisturbanceSpec spec = request.base;
    spec.torque = torque;
    const DisturbanceResult res = run_disturbance(model, spec);
    if (request.progress) {
      char line[128];
      std::snprintf(line, sizeof line, "disturb: %zu/%zu: %g N m flown%s", runs.size() + 1,
                    request.torques.size(), torque, request.render ? ", rendering" : "");
      request.progress(line);
    }
    char tag[32];
    std::snprintf(tag, sizeof tag, "_%gNm", torque);
    const std::string name = res.metrics["axis"].get<std::string>() + tag;
    const auto sub = dir / name;
    std::filesystem::create_directories(sub, ec);
    write_recording_file(sub / "disturbed.rec", res.disturbed);
    write_recording_file(sub / "undisturbed.rec", res.undisturbed);
    write_file_atomically(sub / "profile.csv", profile_csv(res));
    Json m = res.metrics;
    m["creature"] = model.genome.name;
    m["folder"] = name;
    write_file_atomically(sub / "metrics.json", m.dump(2) + "\n");
    if (request.render) render_run(res, spec, request, runs.empty(), sub);
    Json kept = Json::array();
    for (const Json& earlier : all) {
      if (earlier["folder"] != name) kept.push_back(earlier);
    }
    all = kept;
    all.push_back(m);
    runs.push_back(m);
    if (on_run) on_run(m);
  }
  write_file_atomically(dir / "metrics.json", all.dump(2) + "\n");
  cleanup.armed = false;
  return runs;
}

}  // namespace flyer
