#include "cli.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/species.h"
#include "sim/flight.h"

namespace flyer::cli {

CreatureModel load_creature(const std::filesystem::path& genome_path) {
  if (is_recording_file(genome_path)) {
    throw InputError(genome_path.string() +
                     ": is a flight recording, not a genome: give the genome (.json) it was "
                     "flown from");
  }
  const Genome genome = read_genome_file(genome_path);
  return develop(genome, load_species(genome.species));
}

void require_flight(const SimOptions& sim, const CreatureModel& model) {
  const double dt = model.species.time_step_s;
  if (sim.seconds < dt) {
    throw InputError("--seconds: " + format_number(sim.seconds) +
                     " s is shorter than one step of " + model.species.name + ", " +
                     format_number(dt) + " s");
  }
  const int steps = sim.step_count(dt);
  for (const Impulse& imp : sim.impulses) {
    if (imp.start_step >= steps) {
      throw InputError("--impulse: it starts at step " + std::to_string(imp.start_step) + " (" +
                       format_number(imp.start_step * dt) + " s), after the flight's " +
                       std::to_string(steps) + " steps (" + format_number(sim.seconds) +
                       " s): it cannot act");
    }
  }
}

bool is_recording_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {0};
  in.read(magic, sizeof magic);
  return in.gcount() == 8 && std::string(magic, 8) == "FLYERREC";
}

FlightRecording recording_or_simulation(const std::string& path, const Args& args, double seconds) {
  if (is_recording_file(path)) {
    for (const Opt& o : flight_options()) {
      if (args.given(o.name)) {
        throw InputError("--" + std::string(o.name) + ": " + path +
                         " is a recording, flown already: flight options act only on a genome");
      }
    }
    return read_recording_file(path);
  }
  const CreatureModel model = load_creature(path);
  SimOptions sim = sim_options_from(args);
  sim.seconds = seconds;
  require_flight(sim, model);
  FlightRecording recording;
  simulate_flight(model, sim, &recording);
  if (recording.frame_count() == 0) {
    throw InputError(path + ": the creature cannot fly (" + recording.summary.detail + ")");
  }
  return recording;
}

Opt substeps_option() {
  return text_opt("substeps", "auto",
                  "Physics sub-steps per species step: auto (the converged rule) or 1 to 1000 "
                  "(1 is the bare species step)");
}

std::vector<Opt> flight_options() {
  std::vector<Opt> opts = {
      text_opt("stepper", "world", "ODE stepper: world (dWorldStep) or quick (dWorldQuickStep)"),
      flag_opt("no-gravity", "Switch gravity off"),
      flag_opt("no-aero", "Switch aerodynamic forces off"),
      flag_opt("no-motors", "Leave the joints limp (no controllers)"),
      text_opt("wind", nullptr, "Constant wind X,Y,Z (m/s)"),
      list_opt("impulse",
               "torque|force:STEP:COUNT:X,Y,Z[:body|world] on the central body (repeatable)"),
      real_opt("altitude", nullptr, 1e-9, 1e6, "Launch altitude (m) (default: eq. (14))"),
      real_opt("speed", nullptr, -1000.0, 1000.0, "Launch speed (m/s) (default: V_mp)"),
      launch_bank_option(),
      substeps_option(),
      servo_option(),
      integrator_option()};
  for (Opt& o : opts) o.group = "Flight";
  return opts;
}

int substeps_from(const Args& args) {
  return parse_substeps(args.text("substeps"));
}

Opt servo_option() {
  return text_opt("servo", "exact",
                  "Joint servo integration: exact, or euler (the first runs', for "
                  "comparison)");
}

Servo parse_servo(const std::string& text) {
  return enum_from_name(kServoNames, "--servo", text);
}

Opt integrator_option() {
  return text_opt("integrator", "corrected",
                  "Physics sub-step: corrected (joint errors corrected in full each "
                  "step), midpoint (corrected, with forces extrapolated to mid-step) or explicit "
                  "(issue 10's, every run before it)");
}

Integrator parse_integrator(const std::string& text) {
  return enum_from_name(kIntegratorNames, "--integrator", text);
}

std::vector<Opt> convergence_test_options() {
  return {text_opt("substeps", "auto",
                   "Sub-steps of the flight under test: auto (the automatic rule) or 1 to 1000 "
                   "(1: the bare species step)"),
          int_opt("threads", nullptr, 1, 4096, "Flights at once (default: all cores)"),
          servo_option(),
          integrator_option(),
          text_opt("launch", nullptr,
                   "Launch altitude, as flyer evolve --launch: eq14 or fixed (the species' "
                   "start height) (default: the creature's, its genome file's launch; eq14 "
                   "where the file names none)"),
          launch_bank_option()};
}

namespace {
Opt bank_option(const char* default_deg, const char* help) {
  // One name everywhere a creature is launched; simulate, render, filmstrip and strouhal
  // called it --bank before.
  return renamed_from(real_opt("launch-bank", default_deg, -90, 90, help), "bank");
}
}  // namespace

Opt launch_bank_option() {
  return bank_option("0",
                     "Launch banked by this angle (degrees, right wing down; the velocity stays "
                     "level): a lateral mode then grows from it rather than from round-off. 0: "
                     "level, the article's");
}

Opt evolve_launch_bank_option() {
  return bank_option("5",
                     "Launch every evaluation banked by this angle (degrees, right wing down; the "
                     "velocity stays level), so that the fitness sees the spiral mode a level "
                     "launch never excites (ours; docs/RESULTS.md). 0: level, the article's");
}

EvalOptions convergence_eval_options_from(const Args& args) {
  EvalOptions how;
  how.servo = parse_servo(args.text("servo"));
  how.integrator = parse_integrator(args.text("integrator"));
  how.launch_bank_deg = args.real("launch-bank");
  return how;
}

int convergence_threads_from(const Args& args) {
  return args.given("threads")
             ? static_cast<int>(args.integer("threads"))
             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<Opt> qualification_rule_options() {
  return {
      real_opt("seconds", "45", 0.01, 1e5, "The evaluation's length (s)"),
      real_opt("cruise-seconds", "120", 0.01, 1e5, "The long flight's length (s)"),
      real_opt("min-speed-ratio", "0.8", 0.0, 10.0, "Least mean speed of the long flight, in V_mp"),
      real_opt("max-tilt", "90", 0.0, 180.0,
               "Largest tilt of the body from upright in the long flight (deg; past 90 "
               "it is on its back or nose past the vertical: tumbling, not cruising)"),
      real_opt("banked-cruise", "0", 0.0, 90.0,
               "Also fly the long flight launched banked this much (deg, right wing down; ours), "
               "which must complete too; 0: not flown"),
      flag_opt("converge-evaluation-only",
               "Test convergence over the evaluation only: the long flight is flown at the "
               "sub-steps alone, not at twice them too (42% less flying at 120 and 45 s)")};
}

QualificationRule qualification_rule_from(const Args& args) {
  QualificationRule rule;
  rule.seconds = args.real("seconds");
  rule.cruise_seconds = args.real("cruise-seconds");
  rule.min_speed_ratio = args.real("min-speed-ratio");
  rule.max_tilt_deg = args.real("max-tilt");
  rule.cruise_convergence = !args.flag("converge-evaluation-only");
  rule.banked_cruise_deg = args.real("banked-cruise");
  return rule;
}

std::vector<Opt> creature_pick_options(int max_top, bool rule_seconds) {
  std::vector<Opt> out = {
      int_opt("top", "4", 1, max_top, "Creatures per run"),
      text_opt("designs", "size",
               "What makes another design: size (mass, span, wing area or frequency 2% apart) "
               "or skeleton (segment count or joint types; with --qualified it tries the "
               "fittest three of each skeleton in turn)"),
      flag_opt("qualified", "Only creatures that meet the rule of flyer qualify")};
  std::vector<Opt> rule = {
      int_opt("candidates", "40", 1, 1000, "How many of the best distinct to look at"),
      int_opt("threads", nullptr, 1, 4096, "Flights at once (default: all cores)")};
  for (Opt& o : qualification_rule_options()) {
    if (rule_seconds || std::string(o.name) != "seconds") rule.push_back(o);
  }
  for (Opt& o : rule) {
    o.group = "With --qualified";
    o.acts = "qualified";
  }
  out.insert(out.end(), rule.begin(), rule.end());
  return out;
}

CreaturePick creature_pick_from(const Args& args) {
  CreaturePick pick;
  pick.top = static_cast<int>(args.integer("top"));
  pick.qualified = args.flag("qualified");
  args.act_in(pick.qualified ? std::vector<std::string>{"qualified"} : std::vector<std::string>{},
              {"qualified"});
  pick.candidates = static_cast<int>(args.integer("candidates"));
  pick.rule = qualification_rule_from(args);
  pick.threads = convergence_threads_from(args);
  pick.designs = enum_from_name(kDesignKeyNames, "--designs", args.text("designs"));
  return pick;
}

void report_skipped(const char* command, const QualifiedCandidate& c, const std::string& run) {
  std::string why;
  for (const std::string& f : c.qualification.failures) why += (why.empty() ? "" : "; ") + f;
  if (why.empty() && c.same_design_as != 0) {
    // "in its run": with several runs the one named may lose its place to another run's.
    why = "qualifies, but id " + std::to_string(c.same_design_as) +
          ", of its design, ranks above it in its run";
  }
  std::fprintf(stderr, "flyer %s: skipped id %llu (fitness %.4f)%s: %s\n", command,
               static_cast<unsigned long long>(c.individual.id), c.individual.result.fitness,
               run.empty() ? "" : (" of " + run).c_str(), why.c_str());
}

GenomeFiles genome_files_from(const Args& args) {
  GenomeFiles out;
  out.paths = args.positionals(1, 100000, "GENOME... (genome files)");
  for (const std::string& path : out.paths) {
    out.genomes.push_back(read_genome_file(path));
    out.species.push_back(load_species(out.genomes.back().species));
  }
  if (args.given("launch")) {  // each creature starts where its file says unless told
    const Launch launch = enum_from_name(kLaunchNames, "--launch", args.text("launch"));
    for (Genome& g : out.genomes) g.launch = launch;
  }
  return out;
}

Json convergence_check_json(const ConvergenceCheck& check) {
  Json j = {{"converged", check.converged()},
            {"differences", check.differences},
            {"fine_differences", check.fine_differences},
            {"flights", Json::array()}};
  for (const ConvergenceFlight& f : check.flights) {
    Json flight = flight_summary_to_json(f.flight);
    flight["substeps"] = f.substeps;
    flight["fitness"] = f.eval.fitness;
    flight["evaluation"] = eval_result_to_json(f.eval);  // eq. (13)'s terms, for studies
    flight["max_tilt_deg"] = f.max_tilt_deg;
    j["flights"].push_back(flight);
  }
  return j;
}

Opt quiet_option() {
  return flag_opt("quiet", "No progress lines on stderr");
}

std::vector<Opt> movie_options(bool automatic) {
  std::vector<Opt> opts = {
      acts_in(automatic ? text_opt("playback", "auto",
                                   "Playback speed, 0.01 to 10 (0.1: ten times slower than real "
                                   "time), or auto: for each creature one that shows its wingbeat")
                        : real_opt("playback", "1", 0.01, 10,
                                   "Playback speed (0.1: ten times slower than real time); the "
                                   "movie lasts the flight it shows / playback"),
              "movie"),
      acts_in(flag_opt("no-shadow", "No shadow of the creature on the ground"), "movie,still")};
  for (Opt& o : opts) o.group = "Movie";
  return opts;
}

void movie_options_from(const Args& args, RenderOptions& o) {
  o.shadow = !args.flag("no-shadow");
  const std::string text = args.text("playback");
  if (text == "auto") {
    o.playback = 0.0;
    return;
  }
  char* end = nullptr;
  const double p = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(p >= 0.01 && p <= 10.0)) {
    throw InputError("--playback: \"" + text + "\" is not auto or a number from 0.01 to 10");
  }
  o.playback = p;
}

void warn_about_wingbeat(const char* command, const FlightRecording& r, const RenderOptions& o) {
  const std::string w = wingbeat_warning(r, o);
  if (!w.empty()) std::fprintf(stderr, "flyer %s: warning: %s\n", command, w.c_str());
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

SimOptions sim_options_from(const Args& args) {
  SimOptions o;
  o.stepper = enum_from_name(kStepperNames, "--stepper", args.text("stepper"));
  o.gravity = !args.flag("no-gravity");
  o.aerodynamics = !args.flag("no-aero");
  o.motors = !args.flag("no-motors");
  o.substeps = substeps_from(args);
  o.servo = parse_servo(args.text("servo"));
  o.integrator = parse_integrator(args.text("integrator"));
  if (args.given("wind")) o.wind = parse_vec3(args.text("wind"), "--wind");
  for (const auto& text : args.list("impulse")) o.impulses.push_back(parse_impulse(text));
  if (args.given("altitude")) o.start_altitude = args.real("altitude");
  if (args.given("speed")) o.start_speed = args.real("speed");
  o.start_bank_deg = args.real("launch-bank");
  return o;
}

std::vector<std::filesystem::path> run_directories(const Args& r) {
  std::vector<std::filesystem::path> runs;
  for (const auto& d : r.list("runs")) runs.emplace_back(d);
  for (const auto& d : r.positionals(0, 100, "run directories")) runs.emplace_back(d);
  if (runs.empty()) r.require("runs");
  return runs;
}

void require_writable_parent(const std::filesystem::path& path, const std::string& option,
                             const char* extension) {
  if (path == "-") {
    throw InputError(option + ": - (standard output) is not offered for this output; name a file");
  }
  if (extension != nullptr) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != extension) {
      throw InputError(option + ": " + path.string() + ": the file is written as " +
                       (extension + 1) + "; name it *" + extension);
    }
  }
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
  refuse_input_as_output(path, option + ":");
}

void note_renderer(const char* command, const std::string& renderer) {
  static bool said = false;
  if (said || renderer.empty()) return;
  said = true;
  std::fprintf(stderr, "flyer %s: renderer: %s\n", command, renderer.c_str());
}

void write_output(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    return;
  }
  write_file_atomically(path, text);
}

}  // namespace flyer::cli
