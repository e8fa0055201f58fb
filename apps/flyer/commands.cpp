#include "commands.h"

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

}  // namespace flyer::cli
