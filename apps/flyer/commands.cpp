#include "commands.h"

#include "cli.h"

namespace flyer::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"validate", "check genome files", run_validate},
      {"info", "morphometrics of a genome", run_info},
      {"simulate", "simulate and record a flight", run_simulate},
      {"converge", "check that flights do not depend on the time step", run_converge},
      {"export", "write a recording's trajectories as CSV", run_export},
      {"power-curve", "minimum-power and maximum-range speeds", run_power_curve},
      {"coefficients", "lift and drag coefficient curves", run_coefficients},
      {"evolve", "evolve a population (resumable)", run_evolve},
      {"best", "the best distinct creatures of a run", run_best},
      {"render", "render a flight to MP4, PNG frames or a still", run_render},
      {"filmstrip", "consecutive images of a flight with the wingtip path", run_filmstrip},
      {"lineup", "creatures side by side, to scale", run_lineup},
      {"disturb", "pitch and roll disturbance experiments", run_disturb},
      {"strouhal", "Strouhal number of a flight", run_strouhal},
      {"table", "the article's Tables 2 and 3 for a run's best", run_table},
      {"figures", "every figure of the paper, PNG and PDF", run_figures},
      {"batch-render", "movies, stills and strips of every run's best", run_batch_render},
  };
  return all;
}

}  // namespace flyer::cli
