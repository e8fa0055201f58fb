#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "experiments/disturbance.h"
#include "model/development.h"
#include "recording/recording.h"
#include "render/filmstrip.h"
#include "render/render_job.h"
#include "render/video/png_writer.h"

namespace flyer::cli {

namespace {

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

int run_disturb(int argc, char** argv) {
  auto options = make_options(
      "disturb",
      "GENOME (--pitch up|down [--torque 10 --steps 10] [--no-gravity] | --roll [--torque "
      "100,200,300 --steps 1]) --out DIR",
      "A torque impulse on the central body during steady flight, against the same flight "
      "undisturbed (SPEC section 11). DIR receives per run a folder with both recordings, "
      "profile.csv (2000 steps after the impulse), metrics.json, an MP4 and consecutive images; "
      "DIR/metrics.json lists every run.");
  options.add_options()("pitch", "up or down", cxxopts::value<std::string>())(
      "roll", "A roll impulse (right wing down)")(
      "torque", "Torque (N m); for --roll a list, one run each", cxxopts::value<std::string>())(
      "steps", "Steps the torque acts", cxxopts::value<int>())(
      "no-gravity", "Gravity off (the article's pitch experiment)")(
      "settle", "Seconds of steady flight before the impulse",
      cxxopts::value<double>()->default_value("2"))(
      "after-steps", "Steps recorded after the impulse",
      cxxopts::value<int>()->default_value("2000"))("no-render", "Skip the MP4 and the images")(
      "width", "Movie width", cxxopts::value<int>()->default_value("960"))(
      "height", "Movie height", cxxopts::value<int>()->default_value("540"))(
      "out", "Output folder", cxxopts::value<std::string>());
  add_substeps_option(options);
  const auto r = parse(options, argc, argv);
  const auto args = positionals(r, 1, 1, "GENOME (a genome file)");
  if (!r.count("out")) throw InputError("--out: required (a folder for the results)");
  if (r.count("pitch") == r.count("roll"))
    throw InputError("give exactly one of --pitch up|down and --roll");
  DisturbanceSpec base;
  std::vector<double> torques;
  if (r.count("pitch")) {
    const std::string p = r["pitch"].as<std::string>();
    if (p != "up" && p != "down") throw InputError("--pitch: \"" + p + "\" is not up or down");
    base.axis = p == "up" ? DisturbanceAxis::kPitchUp : DisturbanceAxis::kPitchDown;
    base.steps = r.count("steps") ? r["steps"].as<int>() : 10;
    torques = r.count("torque") ? parse_torques(r["torque"].as<std::string>())
                                : std::vector<double>{10.0};
  } else {
    base.axis = DisturbanceAxis::kRoll;
    base.steps = r.count("steps") ? r["steps"].as<int>() : 1;
    torques = r.count("torque") ? parse_torques(r["torque"].as<std::string>())
                                : std::vector<double>{100.0, 200.0, 300.0};
  }
  require_range("steps", base.steps, 1, 1e6);
  base.gravity = r.count("no-gravity") == 0;
  base.substeps = substeps_from(r);
  base.settle_s = r["settle"].as<double>();
  require_range("settle", base.settle_s, 0, 1e4);
  base.after_steps = r["after-steps"].as<int>();
  require_range("after-steps", base.after_steps, 10, 1e7);
  const int width = r["width"].as<int>(), height = r["height"].as<int>();
  require_range("width", width, 32, 8192);
  require_range("height", height, 32, 8192);
  const std::filesystem::path dir = r["out"].as<std::string>();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError("--out: cannot create " + dir.string());

  const CreatureModel model = load_creature(args[0]);
  Json all = Json::array();
  for (double torque : torques) {
    DisturbanceSpec spec = base;
    spec.torque = torque;
    const DisturbanceResult res = run_disturbance(model, spec);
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
    if (!r.count("no-render")) {
      RenderOptions ro;
      ro.width = width - width % 2;
      ro.height = height - height % 2;
      ro.camera = spec.axis == DisturbanceAxis::kRoll ? CameraMode::kChase : CameraMode::kSide;
      render_movie(res.disturbed, ro, sub / "disturbed.mp4", {});
      FilmstripOptions fo;
      fo.start = res.metrics["impulse_step"].get<int>();
      fo.count = 8;
      fo.every = std::max(1, (res.disturbed.frame_count() - 1 - fo.start) / fo.count);
      fo.every = std::min(fo.every, std::max(1, spec.after_steps / 16));
      fo.count = std::min(fo.count, (res.disturbed.frame_count() - 1 - fo.start) / fo.every + 1);
      fo.camera = ro.camera;
      fo.panel_width = fo.panel_height = 240;
      write_png(sub / "sequence.png", render_filmstrip(res.disturbed, fo));
    }
    all.push_back(m);
    std::printf("%s: peak %.2f deg, back within 10%% %s, altitude lost %.3f m, %s%s%s\n",
                name.c_str(), m["peak_deviation_deg"].get<double>(),
                m["return_within_10pct_s"].is_null()
                    ? "never"
                    : (format_number(m["return_within_10pct_s"].get<double>()) + " s").c_str(),
                m["altitude_lost_m"].get<double>(), m["crashed"].get<bool>() ? "crashed" : "flying",
                m.contains("path") ? ", path " : "",
                m.contains("path") ? m["path"].get<std::string>().c_str() : "");
  }
  write_file_atomically(dir / "metrics.json", all.dump(2) + "\n");
  std::printf("results in %s\n", dir.c_str());
  return 0;
}

}  // namespace flyer::cli
