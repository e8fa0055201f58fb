#include <cstdio>
#include <string>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "model/aero_coefficients.h"

namespace flyer::cli {

int run_coefficients(int argc, char** argv) {
  auto options = make_options("coefficients", "--ar A [--csv]",
                              "Lift and drag coefficients of a membrane patch (SPEC section 6, "
                              "the article's Figure 8).");
  options.add_options()("ar", "Aspect ratio", cxxopts::value<double>())(
      "csv", "Write alpha_deg,cl,cd from -180 to 180 degrees in 0.5 degree steps to stdout");
  const auto result = parse(options, argc, argv);
  positionals(result, 0, 0, "no arguments");
  if (!result.count("ar")) throw InputError("--ar: required (the aspect ratio, e.g. --ar 7.25)");
  const double ar = result["ar"].as<double>();
  require_range("ar", ar, 0.01, 1000.0);
  const LiftDragCurves curves(ar);
  if (result.count("csv")) {
    std::string out = "alpha_deg,cl,cd\n";
    char line[96];
    for (int i = -360; i <= 360; ++i) {
      const double deg = 0.5 * i;
      const LiftDrag c = curves.at(deg_to_rad(deg));
      std::snprintf(line, sizeof line, "%.1f,%.9g,%.9g\n", deg, c.cl, c.cd);
      out += line;
    }
    write_output("-", out);
    return 0;
  }
  std::printf("aspect ratio           %g\n", ar);
  std::printf("lift slope             %.6g per rad\n", curves.lift_slope());
  std::printf("zero-lift angle        %.6g deg\n", rad_to_deg(kZeroLiftAngle));
  std::printf("C_L,max                %.6g\n", curves.cl_max());
  std::printf("stall angles           %.6g deg, %.6g deg\n",
              rad_to_deg(curves.stall_angle_negative()), rad_to_deg(curves.stall_angle_positive()));
  std::printf("(--csv writes the whole curve)\n");
  return 0;
}

}  // namespace flyer::cli
