#include "jobs/figures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "evolve/best_creatures.h"
#include "evolve/checkpoint.h"
#include "experiments/creature_table.h"
#include "experiments/disturbance.h"
#include "model/aero_coefficients.h"
#include "model/controller.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/power_curve.h"
#include "model/species.h"
#include "recording/recording_start.h"
#include "render/filmstrip.h"
#include "render/render_tags.h"
#include "render/video/png_writer.h"
#include "sim/flight.h"

namespace flyer {

namespace {

struct Creature {
  std::string name;
  Genome genome;
  Species species;
};

std::string python() {
  if (const char* p = std::getenv("FLYER_PYTHON"); p != nullptr && *p) return p;
  std::error_code ec;
  return std::filesystem::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
}

std::string figures_script() {
  if (const char* p = std::getenv("FLYER_TOOLS"); p != nullptr && *p)
    return std::string(p) + "/figures.py";
  return std::string(FLYER_SOURCE_TOOLS_DIR) + "/figures.py";
}

// Runs argv; returns its exit status (127 when it cannot start).
int run_program(const std::vector<std::string>& args, bool quiet) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (quiet) {
      std::FILE* null = std::fopen("/dev/null", "w");
      if (null != nullptr) ::dup2(::fileno(null), STDERR_FILENO);
    }
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  const InterruptChild child(pid);  // Ctrl-C ends it too, and waits for it
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

void write_csv(const std::filesystem::path& p, const std::string& text) {
  write_file_atomically(p, text);
}

// A film strip of whatever the flight offers: eight images over the first seconds of steady
// flight, or over what there is of a short one, at eight phases of the wingbeat (an even
// split of 1.5 s is three whole beats of a 14.3 Hz creature: eight times one pose).
void write_sequence_strip(const std::filesystem::path& path, const FlightRecording& r,
                          CameraMode camera) {
  FilmstripOptions o;
  o.count = 8;
  o.camera = camera;
  o.panel_width = o.panel_height = 260;
  const int frames = r.frame_count();
  const int start = std::min(frames - 1, static_cast<int>(std::lround(2.0 / r.time_step_s)));
  const int span = std::min(frames - 1 - start, static_cast<int>(std::lround(1.5 / r.time_step_s)));
  o.start = span >= 7 ? start : 0;
  const int usable = span >= 7 ? span : frames - 1;
  const int even = std::max(1, usable / (o.count - 1));
  o.every = wingbeat_every(r.cycle_period_s, r.time_step_s, even * r.time_step_s, o.count);
  if (o.start + (o.count - 1) * o.every > frames - 1) o.every = even;  // a short flight
  o.count = std::min(o.count, (frames - 1 - o.start) / o.every + 1);
  write_png(path, render_filmstrip(r, o), filmstrip_provenance(r, o));
}

}  // namespace

namespace {

std::string python_with_matplotlib() {
  const std::string py = python();
  if (run_program({py, "-c", "import matplotlib, numpy"}, true) != 0) {
    throw InputError("matplotlib is missing for " + py +
                     " (install Debian's python3-matplotlib, or set FLYER_PYTHON)");
  }
  return py;
}

}  // namespace

void require_figure_python() {
  python_with_matplotlib();
}

void draw_figure_charts(const std::filesystem::path& out, const std::string& only) {
  const std::string py = python_with_matplotlib();
  const int status = run_program({py, figures_script(), out.string(), "--only", only}, false);
  // Ours failing is not the user's input: exit 1, with where its data is kept.
  if (status != 0) {
    throw std::runtime_error("tools/figures.py failed (exit " + std::to_string(status) + ") on " +
                             (out / "data").string());
  }
}

FiguresResult make_figures(const FiguresRequest& req) {
  auto say = [&](const std::string& line) {
    if (req.progress) req.progress(line);
  };
  // matplotlib first: no figure is started without it.
  const std::string py = python_with_matplotlib();
  std::vector<EvolutionState> states;
  for (const auto& dir : req.runs) states.push_back(read_checkpoint(dir));
  const std::filesystem::path& out = req.out;
  const int substeps = req.substeps;
  const auto data = out / "data";
  std::error_code ec;
  std::filesystem::create_directories(data, ec);
  if (ec) throw InputError("--out: cannot create " + out.string() + ": " + ec.message());

  // The creatures: each run's pick, named like the article; given genomes replace those of
  // their species.
  std::vector<Creature> subjects;
  for (const auto& path : req.creatures) {
    const Genome g = read_genome_file(path);
    subjects.push_back(
        {g.name.empty() ? path.stem().string() : g.name, g, load_species(g.species)});
  }
  auto given = [&](const std::string& species) {
    for (const auto& c : subjects) {
      if (c.species.name == species) return true;
    }
    return false;
  };
  std::vector<Creature> best;
  for (std::size_t r = 0; r < states.size(); ++r) {
    const EvolutionState& s = states[r];
    if (given(s.config.species.name)) continue;
    int k = 0;
    for (const Individual& i : pick_creatures(s, req.pick, [&](const QualifiedCandidate& c) {
           if (req.skipped) req.skipped(req.runs[r], c);
         })) {
      Genome g = i.genome;
      g.name = species_prefix(s.config.species.name) + std::to_string(++k);
      best.push_back({g.name, g, s.config.species});
    }
  }
  best.insert(best.end(), subjects.begin(), subjects.end());
  // A species with neither a run nor a given genome: its shipped first creature stands in.
  auto subject = [&](const std::string& species) -> Creature {
    for (const auto& c : best) {
      if (c.species.name == species) return c;
    }
    const std::string prefix = species_prefix(species);
    const Genome g = read_genome_file(asset_dir() / "creatures" / species / (prefix + "1.json"));
    return {g.name, g, load_species(g.species)};
  };
  const Creature medium = subjects.empty() ? subject("medium") : subjects.front();

  // Fig. 8: lift and drag coefficients.
  {
    std::string csv = "alpha_deg";
    const double ars[] = {2.0, 5.0, 7.25, 12.0};
    for (double ar : ars) {
      char h[64];
      std::snprintf(h, sizeof h, ",cl_ar%g,cd_ar%g", ar, ar);
      csv += h;
    }
    csv += "\n";
    for (int i = -360; i <= 360; ++i) {
      char line[64];
      std::snprintf(line, sizeof line, "%.1f", 0.5 * i);
      csv += line;
      for (double ar : ars) {
        const LiftDrag c = LiftDragCurves(ar).at(deg_to_rad(0.5 * i));
        std::snprintf(line, sizeof line, ",%.9g,%.9g", c.cl, c.cd);
        csv += line;
      }
      csv += "\n";
    }
    write_csv(data / "coefficients.csv", csv);
  }
  // Fig. 10: the power curve, nondimensional and for the medium creature.
  {
    const Morphometrics m = develop(medium.genome, medium.species).morphometrics;
    write_csv(data / "power_curve.csv",
              power_curve_csv(power_curve(m.mass_kg, m.half_span_m, m.body_frontal_area_m2,
                                          3.0 * m.v_mp_m_s, 300)));
    write_csv(
        data / "power_curve.json",
        Json{{"name", medium.name}, {"v_mp_m_s", m.v_mp_m_s}, {"v_mc_m_s", m.v_mc_m_s}}.dump(2) +
            "\n");
  }
  // Figs. 11 and 23: measured speeds and Strouhal numbers of the best creatures.
  std::vector<CreatureRow> rows;
  for (const auto& c : best) {
    rows.push_back(measure_creature(c.genome, c.species, c.name, 45.0, nullptr, substeps));
    say(c.name + " flown for Figs. 11 and 23 (" + std::to_string(rows.size()) + "/" +
        std::to_string(best.size()) + ")");
  }
  write_csv(data / "creatures.csv", creature_table_csv(rows));
  std::filesystem::copy_file(asset_dir() / "data" / "birds_pennycuick.csv", data / "birds.csv",
                             std::filesystem::copy_options::overwrite_existing, ec);
  std::filesystem::copy_file(asset_dir() / "data" / "article_creatures.csv",
                             data / "article_creatures.csv",
                             std::filesystem::copy_options::overwrite_existing, ec);
  // Figs. 14 and 15: each run's statistics.
  for (std::size_t i = 0; i < states.size(); ++i) {
    std::string csv = stats_csv_header();
    for (const GenerationStats& g : states[i].stats) csv += stats_csv_row(g);
    write_csv(
        data / ("stats_" + std::to_string(i + 1) + "_" + states[i].config.species.name + ".csv"),
        csv);
  }
  // Fig. 17: the controllers of the medium creature over four cycles (right wing).
  {
    const CreatureModel m = develop(medium.genome, medium.species);
    std::string csv = "time_s";
    for (const DofModel& d : m.dofs) {
      if (m.bodies[m.joints[d.joint].child].side == Side::kRight) csv += "," + d.name + "_deg";
    }
    csv += "\n";
    char line[64];
    for (int k = 0; k <= 400; ++k) {
      const double t = 4.0 * m.genome.cycle_period * k / 400.0;
      std::snprintf(line, sizeof line, "%.9g", t);
      csv += line;
      for (const DofModel& d : m.dofs) {
        if (m.bodies[m.joints[d.joint].child].side != Side::kRight) continue;
        const double u = d.limits.clamp(m.species.joint_range_rad *
                                        d.controller.value(t / m.genome.cycle_period));
        std::snprintf(line, sizeof line, ",%.9g", rad_to_deg(u));
        csv += line;
      }
      csv += "\n";
    }
    write_csv(data / "controllers.csv", csv);
  }
  // Figs. 18-20: pitch up and down with gravity off; figs. 21-22: three roll magnitudes.
  const CreatureModel subject_model = develop(medium.genome, medium.species);
  // One settling flight each way, gravity off (pitch) and on (roll), for all the disturbances.
  const double settle_pitch_s = settle_before_impulse_s(subject_model, substeps, false);
  const double settle_roll_s = settle_before_impulse_s(subject_model, substeps, true);
  Json experiments = Json::array();
  for (DisturbanceAxis axis : {DisturbanceAxis::kPitchUp, DisturbanceAxis::kPitchDown}) {
    DisturbanceSpec spec;
    spec.substeps = substeps;
    spec.axis = axis;
    spec.gravity = false;
    spec.settle_s = settle_pitch_s;
    const DisturbanceResult res = run_disturbance(subject_model, spec);
    const std::string name = axis == DisturbanceAxis::kPitchUp ? "pitch_up" : "pitch_down";
    write_csv(data / (name + ".csv"), profile_csv(res));
    experiments.push_back(res.metrics);
    say(name + " disturbance flown for Figs. 18-20");
  }
  FlightRecording roll_flight;
  int roll_start = 0;
  for (double torque : {100.0, 200.0, 300.0}) {
    DisturbanceSpec spec;
    spec.substeps = substeps;
    spec.axis = DisturbanceAxis::kRoll;
    spec.torque = torque;
    spec.steps = 1;
    spec.settle_s = settle_roll_s;
    const DisturbanceResult res = run_disturbance(subject_model, spec);
    char name[32];
    std::snprintf(name, sizeof name, "roll_%g.csv", torque);
    write_csv(data / name, profile_csv(res));
    experiments.push_back(res.metrics);
    say(std::string(name) + " disturbance flown for Figs. 21-22");
    if (torque == 100.0) {
      roll_flight = res.disturbed;
      roll_flight.name = medium.name;
      roll_start = res.metrics["impulse_step"].get<int>();
    }
  }
  write_csv(data / "experiments.json", experiments.dump(2) + "\n");
  std::vector<std::string> run_names;
  for (const auto& d : req.runs) run_names.push_back(d.string());
  Json meta = {{"subject", medium.name}, {"species", medium.species.name}, {"runs", run_names}};
  write_csv(data / "figures.json", meta.dump(2) + "\n");

  // Images: the line-up, the roll sequence and a flight sequence of each species.
  // One row per species, each to scale (a 0.5 m and a 4 m span share no useful scale).
  std::vector<Image> rows_of_species;
  for (const char* species : {"heavy", "medium", "small"}) {
    std::vector<FlightRecording> lineup;
    for (const auto& c : best) {
      if (c.species.name != species) continue;
      lineup.push_back(neutral_recording(develop(c.genome, c.species)));
      lineup.back().name = c.name;  // a genome file without a name goes by its file's
    }
    if (lineup.empty()) continue;
    LineupOptions lo;
    lo.width = 1600;
    lo.height = 400;
    rows_of_species.push_back(render_lineup(lineup, lo));
  }
  write_png(out / "fig16_lineup.png", stack_vertically(rows_of_species));
  say("fig16_lineup.png drawn");
  {
    FilmstripOptions fo;
    fo.start = std::min(roll_flight.frame_count() - 1, roll_start);
    fo.count = 8;
    const int left = roll_flight.frame_count() - 1 - fo.start;
    fo.every = std::max(1, std::min(40, left / 7));
    fo.count = std::max(1, std::min(8, left / fo.every + 1));
    fo.camera = CameraMode::kChase;
    fo.panel_width = fo.panel_height = 260;
    write_png(out / "fig21_roll_sequence.png", render_filmstrip(roll_flight, fo),
              filmstrip_provenance(roll_flight, fo));
    say("fig21_roll_sequence.png drawn");
  }
  const std::pair<const char*, const char*> sequences[] = {{"fig24_heavy_sequence.png", "heavy"},
                                                           {"fig25_medium_sequence.png", "medium"},
                                                           {"fig26_small_sequence.png", "small"}};
  for (const auto& [file, species] : sequences) {
    const Creature c = subject(species);
    SimOptions o;
    o.substeps = substeps;
    o.seconds = 6.0;
    FlightRecording rec;
    simulate_flight(develop(c.genome, c.species), o, &rec);
    rec.name = c.name;
    if (rec.frame_count() < 2) throw InputError(c.name + ": the creature cannot fly at all");
    write_sequence_strip(out / file, rec, CameraMode::kSide);
    say(std::string(file) + " drawn");
  }
  say("drawing the charts and PDFs (tools/figures.py)");

  // The charts, and PDFs of everything.
  const int status = run_program({py, figures_script(), out.string()}, false);
  if (status != 0) {
    throw std::runtime_error("tools/figures.py failed (exit " + std::to_string(status) +
                             "); the data is in " + data.string());
  }
  return {out, data};
}

}  // namespace flyer
