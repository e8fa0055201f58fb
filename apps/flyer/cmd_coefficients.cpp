#include <cstdio>
#include <cstring>
#include <string>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "model/aero_coefficients.h"

namespace flyer::cli {

OptionTable coefficients_options() {
  OptionTable table("coefficients", "--ar A [--csv OUT]",
                    "Lift and drag coefficients of a membrane patch (SPEC section 6, the "
                    "article's Figure 8).");
  table.add({required(real_opt("ar", nullptr, 0.01, 1000.0, "Aspect ratio"),
                      "the aspect ratio, e.g. --ar 7.25"),
             text_opt("csv", nullptr,
                      "Write alpha_deg,cl,cd from -180 to 180 degrees in 0.5 degree steps to OUT "
                      "('-' for stdout)")});
  return table;
}

int run_coefficients(int argc, char** argv) {
  // Before --csv took a path it was a flag that wrote to stdout: a bare --csv (last, or
  // followed by another option) is still read so for one release, with a note.
  std::vector<char*> args(argv, argv + argc);
  static char stdout_name[] = "-";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (std::strcmp(args[i], "--csv") == 0 &&
        (i + 1 == args.size() || (args[i + 1][0] == '-' && args[i + 1][1] != '\0'))) {
      std::fprintf(stderr,
                   "flyer coefficients: note: --csv without a file is deprecated and goes in the "
                   "next release: use --csv - (standard output) or --csv FILE\n");
      args.insert(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, stdout_name);
    }
  }
  const OptionTable table = coefficients_options();
  const Args result = table.parse(static_cast<int>(args.size()), args.data());
  result.positionals(0, 0, "no arguments");
  const double ar = result.real("ar");
  const LiftDragCurves curves(ar);
  if (result.given("csv")) {
    const std::string csv = result.text("csv");
    if (csv != "-") require_writable_parent(csv, "--csv");
    write_output(csv, lift_drag_csv(ar));
    if (csv != "-") std::printf("%s: alpha_deg,cl,cd for AR %g\n", csv.c_str(), ar);
    return 0;
  }
  std::printf("aspect ratio           %g\n", ar);
  std::printf("lift slope             %.6g per rad\n", curves.lift_slope());
  std::printf("zero-lift angle        %.6g deg\n", rad_to_deg(kZeroLiftAngle));
  std::printf("C_L,max                %.6g\n", curves.cl_max());
  std::printf("stall angles           %.6g deg, %.6g deg\n",
              rad_to_deg(curves.stall_angle_negative()), rad_to_deg(curves.stall_angle_positive()));
  std::printf("(--csv OUT writes the whole curve)\n");
  return 0;
}

}  // namespace flyer::cli
