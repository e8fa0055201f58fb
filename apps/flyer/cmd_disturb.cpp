#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "experiments/disturbance.h"
#include "model/development.h"
#include "progress.h"
#include "recording/recording.h"
#include "render/filmstrip.h"
#include "render/render_job.h"
#include "render/render_tags.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

namespace {

// Seconds as a person writes them: 19.99, not 19.990000000000002.
std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", s);
  return text;
}

std::vector<double> parse_torques(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    try {
      std::size_t used = 0;
      const double t = std::stod(part, &used);
      if (used != part.size() || !(t > 0.0) || t > 1e9) throw std::invalid_argument(part);
      out.push_back(t);
    } catch (const std::logic_error&) {
      throw InputError("--torque: \"" + text +
                       "\" is not a list of positive torques (N m), e.g. 100,200,300");
    }
  }
  if (out.empty()) throw InputError("--torque: no torque given");
  return out;
}

}  // namespace

OptionTable disturb_options() {
  OptionTable table(
      "disturb",
      "GENOME (--pitch up|down [--torque 10 --steps 10] [--no-gravity] | --roll [--torque "
      "100,200,300 --steps 1]) --out DIR",
      "A torque impulse on the central body during steady flight, against the same flight "
      "undisturbed (SPEC section 11). DIR receives per run a folder with both recordings, "
      "profile.csv (2000 steps after the impulse), metrics.json, an MP4 and consecutive images "
      "with the undisturbed twin drawn as a translucent ghost; DIR/metrics.json lists every run.");
  table
      .add({text_opt("pitch", nullptr, "up or down"),
            flag_opt("roll", "A roll impulse (right wing down)"),
            text_opt("torque", nullptr, "Torque (N m); for --roll a list, one run each"),
            int_opt("steps", nullptr, 1, 1e6, "Steps the torque acts (default: 10 pitch, 1 roll)"),
            flag_opt("no-gravity", "Gravity off (the article's pitch experiment)"),
            real_opt("settle", "2", 0, 1e4, "Seconds of steady flight before the impulse"),
            int_opt("after-steps", "2000", 10, 1e7, "Steps recorded after the impulse"),
            flag_opt("no-render", "Skip the MP4 and the images"),
            acts_in(int_opt("width", "960", 16, 8192, "Movie width"), "movie"),
            acts_in(int_opt("height", "540", 16, 8192, "Movie height"), "movie"),
            required(text_opt("out", nullptr, "Output folder"), "a folder for the results"),
            substeps_option(), quiet_option()})
      .add(movie_options(false))
      .mode("movie", "the movie and images (without --no-render)")
      .mode("still", "the movie and images (without --no-render)");
  return table;
}

int run_disturb(int argc, char** argv) {
  const OptionTable table = disturb_options();
  const Args r = table.parse(argc, argv);
  const auto args = r.positionals(1, 1, "GENOME (a genome file)");
  r.require("out");
  r.act_in(r.flag("no-render") ? std::vector<std::string>{}
                               : std::vector<std::string>{"movie", "still"});
  if (r.given("pitch") == r.given("roll"))
    throw InputError("give exactly one of --pitch up|down and --roll");
  DisturbanceSpec base;
  std::vector<double> torques;
  if (r.given("pitch")) {
    const std::string p = r.text("pitch");
    if (p != "up" && p != "down") throw InputError("--pitch: \"" + p + "\" is not up or down");
    base.axis = p == "up" ? DisturbanceAxis::kPitchUp : DisturbanceAxis::kPitchDown;
    base.steps = r.given("steps") ? static_cast<int>(r.integer("steps")) : 10;
    torques = r.given("torque") ? parse_torques(r.text("torque")) : std::vector<double>{10.0};
  } else {
    base.axis = DisturbanceAxis::kRoll;
    base.steps = r.given("steps") ? static_cast<int>(r.integer("steps")) : 1;
    torques = r.given("torque") ? parse_torques(r.text("torque"))
                                : std::vector<double>{100.0, 200.0, 300.0};
  }
  base.gravity = !r.flag("no-gravity");
  base.substeps = substeps_from(r);
  base.settle_s = r.real("settle");
  base.after_steps = static_cast<int>(r.integer("after-steps"));
  const int width = static_cast<int>(r.integer("width"));
  const int height = static_cast<int>(r.integer("height"));
  const std::filesystem::path dir = r.text("out");
  std::error_code ec;
  // As every command's output: the folder's parent must exist; DIR itself may (a rerun).
  if (!std::filesystem::is_directory(dir, ec)) require_writable_parent(dir, "--out");
  const CreatureModel model = load_creature(args[0]);
  const bool created = !std::filesystem::exists(dir, ec);
  std::filesystem::create_directory(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError("--out: cannot create " + dir.string());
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
  Json all = Json::array();
  if (std::filesystem::is_regular_file(dir / "metrics.json", ec)) {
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
  }
  auto keep_only_new = [&all](const std::string& folder) {
    Json kept = Json::array();
    for (const Json& m : all)
      if (m["folder"] != folder) kept.push_back(m);
    all = kept;
  };
  Progress progress(r.flag("quiet"));
  int done = 0;
  for (double torque : torques) {
    DisturbanceSpec spec = base;
    spec.torque = torque;
    const DisturbanceResult res = run_disturbance(model, spec);
    char line[128];
    std::snprintf(line, sizeof line, "disturb: %d/%zu: %g N m flown%s", ++done, torques.size(),
                  torque, r.flag("no-render") ? "" : ", rendering");
    progress.log(line);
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
    if (!r.flag("no-render")) {
      RenderOptions ro;
      ro.width = width - width % 2;
      ro.height = height - height % 2;
      ro.camera = spec.axis == DisturbanceAxis::kRoll ? CameraMode::kChase : CameraMode::kSide;
      movie_options_from(r, ro);
      ro.ghost = &res.undisturbed;
      if (done == 1) warn_about_wingbeat("disturb", res.disturbed, ro);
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
    keep_only_new(name);
    all.push_back(m);
    std::printf("%s: peak %.2f deg, back within 10%% %s, altitude lost %.3f m, %s%s%s\n",
                name.c_str(), m["peak_deviation_deg"].get<double>(),
                m["return_within_10pct_s"].is_null()
                    ? "never"
                    : (seconds_text(m["return_within_10pct_s"].get<double>()) + " s").c_str(),
                m["altitude_lost_m"].get<double>(), m["crashed"].get<bool>() ? "crashed" : "flying",
                m.contains("path") ? ", path " : "",
                m.contains("path") ? m["path"].get<std::string>().c_str() : "");
  }
  write_file_atomically(dir / "metrics.json", all.dump(2) + "\n");
  cleanup.armed = false;
  std::printf("results in %s\n", dir.c_str());
  return 0;
}

}  // namespace flyer::cli
