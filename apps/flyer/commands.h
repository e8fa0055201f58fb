// Entry points of the subcommands, one file each.
#pragma once

#include "options.h"

namespace flyer::cli {

/// Each command's option table: what it parses, its --help, and the fuzz target's input.
OptionTable batch_render_options();
OptionTable best_options();
OptionTable coefficients_options();
OptionTable converge_options();
OptionTable qualify_options();
OptionTable disturb_options();
OptionTable evolve_options();
OptionTable export_options();
OptionTable figures_options();
OptionTable report_options();
OptionTable filmstrip_options();
OptionTable info_options();
OptionTable lineup_options();
OptionTable montage_options();
OptionTable power_curve_options();
OptionTable render_options();
OptionTable simulate_options();
OptionTable skeletons_options();
OptionTable strouhal_options();
OptionTable table_options();
OptionTable validate_options();

int run_validate(int argc, char** argv);
int run_info(int argc, char** argv);
int run_coefficients(int argc, char** argv);
int run_simulate(int argc, char** argv);
int run_converge(int argc, char** argv);
int run_qualify(int argc, char** argv);
int run_export(int argc, char** argv);
int run_power_curve(int argc, char** argv);
int run_evolve(int argc, char** argv);
int run_best(int argc, char** argv);
int run_skeletons(int argc, char** argv);
int run_render(int argc, char** argv);
int run_filmstrip(int argc, char** argv);
int run_lineup(int argc, char** argv);
int run_montage(int argc, char** argv);
int run_strouhal(int argc, char** argv);
int run_table(int argc, char** argv);
int run_disturb(int argc, char** argv);
int run_figures(int argc, char** argv);
int run_report(int argc, char** argv);
int run_batch_render(int argc, char** argv);

}  // namespace flyer::cli
