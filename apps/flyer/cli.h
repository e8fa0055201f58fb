// Shared pieces of the flyer subcommands: option parsing, creature loading, output files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "evolve/best_creatures.h"
#include "evolve/convergence.h"
#include "evolve/qualification.h"
#include "model/creature_model.h"
#include "model/sim_options.h"
#include "options.h"
#include "recording/recording.h"
#include "render/render_job.h"

namespace flyer::cli {

/// Thrown by OptionTable::parse after printing --help; main() exits with status 0.
struct HelpShown {};

/// A subcommand: its name, one line of description and its entry point.
struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
  OptionTable (*options)();  ///< The table run() parses with.
};

/// Every subcommand, in the order `flyer --help` lists them.
const std::vector<Command>& commands();

/// docs/COMMANDS.md: every command's reference, written from its option table
/// (`flyer help --markdown`; cli.test_help fails when the committed file differs).
std::string command_reference_markdown();
/// The manual page (roff) of one command, "" for an unknown name (`flyer help --man COMMAND`;
/// docs/man/flyer-COMMAND.1, which cli.test_help compares).
std::string command_manual_page(const std::string& name);

/// Reads a genome file and develops it with its species.
CreatureModel load_creature(const std::filesystem::path& genome_path);

/// Refuses a flight that cannot do what was asked: shorter than one species step ("--seconds:
/// 0.001 s is shorter than one step of medium, 0.01 s"), which records nothing, or with an
/// --impulse that starts after its end.
void require_flight(const SimOptions& sim, const CreatureModel& model);

/// True if `path` starts with the recording magic (else it is taken for a genome).
bool is_recording_file(const std::filesystem::path& path);

/// A recording read from FLIGHT.rec, or simulated from GENOME.json for `seconds` with the
/// flight options of `args` (the same code as `flyer simulate`). A flight option given with a
/// recording, which was flown already, is refused (InputError).
FlightRecording recording_or_simulation(const std::string& path, const Args& args, double seconds);

/// The options that shape a flight (stepper, gravity, wind, impulses, launch state, sub-steps,
/// servo), in the --help section "Flight".
std::vector<Opt> flight_options();
/// Builds SimOptions from them; `seconds` is set by the caller.
SimOptions sim_options_from(const Args& args);

/// --quiet: no progress lines on stderr (the long commands print one per item).
Opt quiet_option();

/// The movie options render, disturb and batch-render share: --playback (0.01 to 10, flight
/// seconds per movie second; with `automatic` also "auto", the default: one per creature that
/// shows its wingbeat) and --no-shadow.
std::vector<Opt> movie_options(bool automatic);
/// Sets playback and shadow of `o` from them; playback 0 for auto.
void movie_options_from(const Args& args, RenderOptions& o);
/// Prints the warning (stderr) when the movie of `r` would alias the wingbeat.
void warn_about_wingbeat(const char* command, const FlightRecording& r, const RenderOptions& o);

/// --substeps (auto or 1-1000) alone: for commands that fly creatures without the other
/// flight options.
Opt substeps_option();
/// --substeps of `args`: 0 for auto; InputError out of range.
int substeps_from(const Args& args);

/// --launch-bank DEG (--bank before), for every command that launches a creature: the flight
/// options' SimOptions::start_bank_deg, level by default.
Opt launch_bank_option();
/// evolve's --launch-bank, EvalOptions::launch_bank_deg: every evaluation banked 5 degrees by
/// default (ours; docs/RESULTS.md, "Breeding for lateral stability: the trial").
Opt evolve_launch_bank_option();
/// The options of the commands that fly creatures at several sub-steps to test them (converge,
/// qualify): --substeps, --threads, --servo, --launch and --launch-bank.
std::vector<Opt> convergence_test_options();
/// Their EvalOptions (servo and bank; --launch acts on the genomes, genome_files_from), and
/// --threads (default: every core).
EvalOptions convergence_eval_options_from(const Args& args);
int convergence_threads_from(const Args& args);

/// The shipping rule's options (qualify, best --qualified): --seconds, --cruise-seconds and
/// --min-speed-ratio, and the rule they give.
std::vector<Opt> qualification_rule_options();
QualificationRule qualification_rule_from(const Args& args);

/// How best, table and figures pick a run's creatures: --top, --qualified, --candidates,
/// --threads and the rule's options, in the --help section "With --qualified". A command
/// whose own --seconds is the evaluation's length (table) passes `rule_seconds` false, and
/// its --seconds is the rule's.
std::vector<Opt> creature_pick_options(int max_top, bool rule_seconds = true);
CreaturePick creature_pick_from(const Args& args);
/// Prints "flyer COMMAND: skipped id N (fitness F): why; why" on stderr, with " of RUN" after
/// the fitness when `run` is given (commands that take several runs).
void report_skipped(const char* command, const QualifiedCandidate& c, const std::string& run = "");

/// The genome files given as positionals (1 or more) with their species; --launch, when given,
/// replaces each one's own launch.
struct GenomeFiles {
  std::vector<std::string> paths;
  std::vector<Genome> genomes;
  std::vector<Species> species;
};
GenomeFiles genome_files_from(const Args& args);
/// A convergence test as JSON: converged, differences, fine_differences and its flights
/// (each a flight summary with its sub-steps and fitness).
Json convergence_check_json(const ConvergenceCheck& check);

/// The value of --substeps: 0 for "auto", else 1 to kMaxSubsteps; InputError otherwise.
int parse_substeps(const std::string& text);
/// --servo and --integrator, written once for every command that takes them, and their values:
/// exact or euler, corrected, midpoint or explicit; InputError otherwise.
Opt servo_option();
Servo parse_servo(const std::string& text);
Opt integrator_option();
Integrator parse_integrator(const std::string& text);

/// Says which OpenGL renderer drew (llvmpipe, say) on stderr, once per process: it is a
/// diagnostic, and standard output holds only what the command made.
void note_renderer(const char* command, const std::string& renderer);

/// Writes `text` to `path` atomically, or to standard output when `path` is "-".
void write_output(const std::string& path, const std::string& text);

/// The directory that will hold `path` exists and is writable, `path` is no input of the
/// command, is not "-" (callers that offer standard output test for it first) and, when
/// `extension` is given (".png"), ends with it; otherwise InputError naming `option`.
void require_writable_parent(const std::filesystem::path& path, const std::string& option,
                             const char* extension = nullptr);

/// The run directories of a command that takes them as --runs DIR... and/or as positionals
/// (figures, report); with none given, InputError "--runs: required (...)".
std::vector<std::filesystem::path> run_directories(const Args& r);

}  // namespace flyer::cli
