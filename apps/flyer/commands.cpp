#include "commands.h"

#include <cstring>

#include "cli.h"

namespace flyer::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"validate", "check genome files", run_validate, validate_options},
      {"info", "morphometrics of a genome", run_info, info_options},
      {"simulate", "simulate and record a flight", run_simulate, simulate_options},
      {"converge", "check that flights do not depend on the time step", run_converge,
       converge_options},
      {"qualify", "whether creatures meet the rule for shipping them", run_qualify,
       qualify_options},
      {"export", "write a recording's trajectories as CSV", run_export, export_options},
      {"power-curve", "minimum-power and maximum-range speeds", run_power_curve,
       power_curve_options},
      {"coefficients", "lift and drag coefficient curves", run_coefficients, coefficients_options},
      {"evolve", "evolve a population (resumable)", run_evolve, evolve_options},
      {"best", "the best distinct creatures of a run", run_best, best_options},
      {"skeletons", "the skeletons of a run's population, commonest first", run_skeletons,
       skeletons_options},
      {"render", "render a flight to MP4, PNG frames or a still", run_render, render_options},
      {"filmstrip", "consecutive images of a flight with the wingtip path", run_filmstrip,
       filmstrip_options},
      {"lineup", "creatures side by side, to scale", run_lineup, lineup_options},
      {"montage", "several flights tiled in one movie", run_montage, montage_options},
      {"disturb", "pitch and roll disturbance experiments", run_disturb, disturb_options},
      {"strouhal", "Strouhal number of a flight", run_strouhal, strouhal_options},
      {"table", "the article's Tables 2 and 3 for a run's best", run_table, table_options},
      {"figures", "every figure of the paper, PNG and PDF", run_figures, figures_options},
      {"report", "an offline HTML report of runs, with a 3D flight viewer", run_report,
       report_options},
      {"batch-render", "movies, stills and strips of every run's best", run_batch_render,
       batch_render_options},
  };
  return all;
}

namespace {

// Every command's exit status, in the reference and in each manual page.
const char* const kExitStatus =
    "Every command exits with 0 when done, 1 on an internal error, 2 on bad input (one line "
    "on stderr names the file, the option or the field and what was expected), and converge "
    "and qualify with 3 when a creature does not converge or qualify. SIGINT and SIGTERM "
    "end a command with 130 and 143, its temporary files removed. An option given where it "
    "cannot act is refused; - is standard output only where an option says so.";

}  // namespace

std::string command_manual_page(const std::string& name) {
  for (const Command& c : commands()) {
    if (name == c.name) return c.options().man(c.summary, kExitStatus);
  }
  return "";
}

std::string command_reference_markdown() {
  std::string exit_status = kExitStatus;  // the names as code
  for (const char* word : {"converge", "qualify"}) {
    const std::size_t at = exit_status.find(std::string("and ") + word);
    if (at != std::string::npos)
      exit_status.replace(at + 4, std::strlen(word), std::string("`") + word + "`");
  }
  const std::size_t dash = exit_status.find("; - is");
  if (dash != std::string::npos) exit_status.replace(dash + 2, 1, "`-`");
  std::string md =
      "# flyer command reference\n\n"
      "Written by `flyer help --markdown` from the option tables the program parses with, so "
      "it cannot drift: `cli.test_help` fails when this file differs from what the program "
      "writes. `flyer COMMAND --help` prints the same for one command, and `flyer help --man "
      "COMMAND` its manual page (docs/man/).\n\n" +
      exit_status + "\n\n";
  for (const Command& c : commands())
    md += "- [`" + std::string(c.name) + "`](#flyer-" + c.name + "): " + c.summary + "\n";
  md += "\n";
  for (const Command& c : commands()) md += c.options().markdown(c.summary);
  return md;
}

}  // namespace flyer::cli
