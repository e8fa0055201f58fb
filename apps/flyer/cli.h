// Shared pieces of the flyer subcommands: option parsing, creature loading, output files.
#pragma once

// Repeated options hold commas of their own (--impulse torque:1:1:0,10,0): never split values.
// Every file of the program includes cxxopts through this header, so the setting is the same.
#define CXXOPTS_VECTOR_DELIMITER '\0'
#include <cxxopts.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "model/creature_model.h"
#include "model/sim_options.h"
#include "recording/recording.h"

namespace flyer::cli {

/// Thrown by parse() after printing --help; main() exits with status 0.
struct HelpShown {};

/// A subcommand: its name, one line of description and its entry point.
struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
};

/// Every subcommand, in the order `flyer --help` lists them.
const std::vector<Command>& commands();

/// Options for subcommand `name` with the usage line `usage` (after "flyer NAME").
cxxopts::Options make_options(const std::string& name, const std::string& usage,
                              const std::string& description);

/// Parses argv; prints help and throws HelpShown for --help. Unknown options are errors.
cxxopts::ParseResult parse(cxxopts::Options& options, int argc, char** argv);

/// The positional arguments; throws InputError unless there are between `min` and `max`.
std::vector<std::string> positionals(const cxxopts::ParseResult& result, std::size_t min,
                                     std::size_t max, const std::string& what);

/// Reads a genome file and develops it with its species.
CreatureModel load_creature(const std::filesystem::path& genome_path);

/// True if `path` starts with the recording magic (else it is taken for a genome).
bool is_recording_file(const std::filesystem::path& path);

/// A recording read from FLIGHT.rec, or simulated from GENOME.json for `seconds` with the
/// flight options of `result` (the same code as `flyer simulate`).
FlightRecording recording_or_simulation(const std::string& path, const cxxopts::ParseResult& result,
                                        double seconds);

/// Adds the options that shape a flight (stepper, gravity, wind, impulses, launch state).
void add_sim_options(cxxopts::Options& options);
/// Builds SimOptions from them; `seconds` is set by the caller.
SimOptions sim_options_from(const cxxopts::ParseResult& result);

/// Adds --substeps (auto or 1-1000) to `options` in `group`: the one definition of the option,
/// for commands that fly creatures without the other flight options.
void add_substeps_option(cxxopts::Options& options, const std::string& group = "");
/// --substeps of `result`: 0 for auto; InputError out of range.
int substeps_from(const cxxopts::ParseResult& result);

/// The value of --substeps: 0 for "auto", else 1 to kMaxSubsteps; InputError otherwise.
int parse_substeps(const std::string& text);
/// The value of --servo: exact or euler; InputError otherwise.
Servo parse_servo(const std::string& text);

/// Writes `text` to `path` atomically, or to standard output when `path` is "-".
void write_output(const std::string& path, const std::string& text);

/// Throws InputError "--NAME: VALUE is out of range ..." unless lo <= value <= hi.
void require_range(const std::string& name, double value, double lo, double hi);

/// The directory that will hold `path` exists and is writable; otherwise InputError.
void require_writable_parent(const std::filesystem::path& path, const std::string& option);

}  // namespace flyer::cli
