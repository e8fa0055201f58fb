// Entry points of the subcommands, one file each.
#pragma once

namespace flyer::cli {

int run_validate(int argc, char** argv);
int run_info(int argc, char** argv);
int run_coefficients(int argc, char** argv);
int run_simulate(int argc, char** argv);
int run_converge(int argc, char** argv);
int run_export(int argc, char** argv);
int run_power_curve(int argc, char** argv);
int run_evolve(int argc, char** argv);
int run_best(int argc, char** argv);
int run_render(int argc, char** argv);
int run_filmstrip(int argc, char** argv);
int run_lineup(int argc, char** argv);
int run_strouhal(int argc, char** argv);
int run_table(int argc, char** argv);
int run_disturb(int argc, char** argv);
int run_figures(int argc, char** argv);
int run_batch_render(int argc, char** argv);

}  // namespace flyer::cli
