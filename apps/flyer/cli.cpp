#include "cli.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/species.h"
#include "sim/flight.h"

namespace flyer::cli {

cxxopts::Options make_options(const std::string& name, const std::string& usage,
                              const std::string& description) {
  cxxopts::Options options("flyer " + name, description);
  options.custom_help(usage);
  options.positional_help("");
  options.add_options()("h,help", "Show this help");
  return options;
}

cxxopts::ParseResult parse(cxxopts::Options& options, int argc, char** argv) {
  auto result = options.parse(argc, argv);
  if (result.count("help")) {
    std::cout << options.help() << std::flush;
    throw HelpShown{};
  }
  return result;
}

std::vector<std::string> positionals(const cxxopts::ParseResult& result, std::size_t min,
                                     std::size_t max, const std::string& what) {
  std::vector<std::string> args = result.unmatched();
  for (const auto& a : args) {
    if (a.size() > 1 && a[0] == '-') throw InputError("unknown option " + a);
  }
  if (args.size() < min) throw InputError("missing " + what);
  if (args.size() > max) {
    throw InputError("too many arguments: expected " + what + ", got \"" + args[max] + "\" too");
  }
  return args;
}

CreatureModel load_creature(const std::filesystem::path& genome_path) {
  const Genome genome = read_genome_file(genome_path);
  return develop(genome, load_species(genome.species));
}

bool is_recording_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {0};
  in.read(magic, sizeof magic);
  return in.gcount() == 8 && std::string(magic, 8) == "FLYERREC";
}

FlightRecording recording_or_simulation(const std::string& path, const cxxopts::ParseResult& r,
                                        double seconds) {
  if (is_recording_file(path)) return read_recording_file(path);
  const CreatureModel model = load_creature(path);
  SimOptions sim = sim_options_from(r);
  sim.seconds = seconds;
  FlightRecording recording;
  simulate_flight(model, sim, &recording);
  if (recording.frame_count() == 0) {
    throw InputError(path + ": the creature cannot fly (" + recording.summary.detail + ")");
  }
  return recording;
}

void add_sim_options(cxxopts::Options& options) {
  options.add_options("Flight")("stepper",
                                "ODE stepper: world (dWorldStep) or quick (dWorldQuickStep)",
                                cxxopts::value<std::string>()->default_value("world"))(
      "no-gravity", "Switch gravity off")("no-aero", "Switch aerodynamic forces off")(
      "no-motors", "Leave the joints limp (no controllers)")("wind", "Constant wind X,Y,Z (m/s)",
                                                             cxxopts::value<std::string>())(
      "impulse", "torque|force:STEP:COUNT:X,Y,Z[:body|world] on the central body (repeatable)",
      cxxopts::value<std::vector<std::string>>())(
      "altitude", "Launch altitude (m); default eq. (14)", cxxopts::value<double>())(
      "speed", "Launch speed (m/s); default V_mp", cxxopts::value<double>());
  add_substeps_option(options, "Flight");
  options.add_options("Flight")(
      "servo",
      "Joint servo integration: exact (the default) or euler (the first runs', for comparison)",
      cxxopts::value<std::string>()->default_value("exact"));
}

void add_substeps_option(cxxopts::Options& options, const std::string& group) {
  options.add_options(group)(
      "substeps",
      "Physics sub-steps per species step: auto (the converged default) or 1 to 1000 "
      "(1 is the bare species step)",
      cxxopts::value<std::string>()->default_value("auto"));
}

int substeps_from(const cxxopts::ParseResult& r) {
  return parse_substeps(r["substeps"].as<std::string>());
}

Servo parse_servo(const std::string& text) {
  return enum_from_name(kServoNames, "--servo", text);
}

int parse_substeps(const std::string& text) {
  if (text == "auto") return 0;
  const InputError error("--substeps: \"" + text + "\" is out of range: expected auto or 1 to " +
                         std::to_string(kMaxSubsteps));
  if (text.empty() || text.size() > 4 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    throw error;
  }
  const int n = std::stoi(text);
  if (n < 1 || n > kMaxSubsteps) throw error;
  return n;
}

SimOptions sim_options_from(const cxxopts::ParseResult& r) {
  SimOptions o;
  o.stepper = enum_from_name(kStepperNames, "--stepper", r["stepper"].as<std::string>());
  o.gravity = r.count("no-gravity") == 0;
  o.aerodynamics = r.count("no-aero") == 0;
  o.motors = r.count("no-motors") == 0;
  o.substeps = substeps_from(r);
  o.servo = parse_servo(r["servo"].as<std::string>());
  if (r.count("wind")) o.wind = parse_vec3(r["wind"].as<std::string>(), "--wind");
  if (r.count("impulse")) {
    for (const auto& text : r["impulse"].as<std::vector<std::string>>()) {
      o.impulses.push_back(parse_impulse(text));
    }
  }
  if (r.count("altitude")) {
    o.start_altitude = r["altitude"].as<double>();
    require_range("altitude", *o.start_altitude, 1e-9, 1e6);
  }
  if (r.count("speed")) {
    o.start_speed = r["speed"].as<double>();
    require_range("speed", *o.start_speed, -1000.0, 1000.0);
  }
  return o;
}

void require_range(const std::string& name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throw InputError("--" + name + ": " + format_number(value) + " is out of range [" +
                     format_number(lo) + ", " + format_number(hi) + "]");
  }
}

void require_writable_parent(const std::filesystem::path& path, const std::string& option) {
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(option + ": " + path.string() + ": the directory " + dir.string() +
                     " does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(option + ": " + path.string() + ": the directory " + dir.string() +
                     " is not writable");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(option + ": " + path.string() + " is a directory, expected a file name");
  }
}

void write_output(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    return;
  }
  write_file_atomically(path, text);
}

}  // namespace flyer::cli
