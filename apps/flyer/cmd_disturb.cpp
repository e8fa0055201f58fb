#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "experiments/disturbance.h"
#include "jobs/disturb_job.h"
#include "progress.h"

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
  DisturbRequest request;
  request.base = base;
  request.torques = torques;
  request.out = r.text("out");
  request.render = !r.flag("no-render");
  request.movie.width = static_cast<int>(r.integer("width"));
  request.movie.height = static_cast<int>(r.integer("height"));
  movie_options_from(r, request.movie);
  Progress progress(r.flag("quiet"));
  request.progress = [&progress](const std::string& line) { progress.log(line); };
  request.warning = [](const std::string& w) {
    std::fprintf(stderr, "flyer disturb: warning: %s\n", w.c_str());
  };
  std::error_code ec;
  // As every command's output: the folder's parent must exist; DIR itself may (a rerun).
  if (!std::filesystem::is_directory(request.out, ec))
    require_writable_parent(request.out, "--out");
  const CreatureModel model = load_creature(args[0]);
  disturb_job(model, request, [](const DisturbRun& m) {
    std::printf("%s: peak %.2f deg, back within 10%% %s, altitude lost %.3f m, %s%s%s\n",
                m["folder"].get<std::string>().c_str(), m["peak_deviation_deg"].get<double>(),
                m["return_within_10pct_s"].is_null()
                    ? "never"
                    : (seconds_text(m["return_within_10pct_s"].get<double>()) + " s").c_str(),
                m["altitude_lost_m"].get<double>(), m["crashed"].get<bool>() ? "crashed" : "flying",
                m.contains("path") ? ", path " : "",
                m.contains("path") ? m["path"].get<std::string>().c_str() : "");
  });
  std::printf("results in %s\n", request.out.c_str());
  return 0;
}

}  // namespace flyer::cli
