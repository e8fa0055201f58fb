#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "model/power_curve.h"

namespace flyer::cli {

int run_power_curve(int argc, char** argv) {
  auto options = make_options(
      "power-curve", "(GENOME | --mass M --half-span B --frontal-area S) [--json] [--csv OUT]",
      "Pennycuick's power curve (SPEC section 8): V_mp, V_mc and P(V).");
  options.add_options()("mass", "Mass (kg)", cxxopts::value<double>())(
      "half-span", "Half span b (m)", cxxopts::value<double>())(
      "frontal-area", "Body frontal area S_b (m^2)", cxxopts::value<double>())(
      "json", "Print one JSON object")("csv", "Write the curve to OUT ('-' for stdout)",
                                       cxxopts::value<std::string>())(
      "points", "Points on the curve", cxxopts::value<int>()->default_value("200"))(
      "max-speed", "Largest speed on the curve (m/s); default 3 V_mp", cxxopts::value<double>());
  const auto result = parse(options, argc, argv);
  const auto args = positionals(result, 0, 1, "GENOME or --mass/--half-span/--frontal-area");
  double m = 0, b = 0, sb = 0;
  const bool given =
      result.count("mass") || result.count("half-span") || result.count("frontal-area");
  if (!args.empty()) {
    if (given)
      throw InputError("give either GENOME or --mass/--half-span/--frontal-area, not both");
    const CreatureModel model = load_creature(args[0]);
    m = model.morphometrics.mass_kg;
    b = model.morphometrics.half_span_m;
    sb = model.morphometrics.body_frontal_area_m2;
  } else {
    for (const char* k : {"mass", "half-span", "frontal-area"}) {
      if (!result.count(k)) {
        throw InputError(std::string("--") + k +
                         ": required without GENOME (with --mass, --half-span, --frontal-area)");
      }
    }
    m = result["mass"].as<double>();
    b = result["half-span"].as<double>();
    sb = result["frontal-area"].as<double>();
    require_range("mass", m, 1e-9, 1e6);
    require_range("half-span", b, 1e-9, 1e4);
    require_range("frontal-area", sb, 1e-12, 1e4);
  }
  const int points = result["points"].as<int>();
  require_range("points", points, 2, 1000000);
  const double vmp = minimum_power_speed(m, b, sb);
  const double vmc = maximum_range_speed(m, b, sb);
  const double vmax = result.count("max-speed") ? result["max-speed"].as<double>() : 3.0 * vmp;
  require_range("max-speed", vmax, 1e-6, 1e6);
  if (result.count("csv")) {
    require_writable_parent(result["csv"].as<std::string>(), "--csv");
    std::string out = "speed_m_s,induced_w,parasite_w,total_w\n";
    char line[128];
    for (const PowerPoint& p : power_curve(m, b, sb, vmax, points)) {
      std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g\n", p.speed, p.induced, p.parasite,
                    p.total);
      out += line;
    }
    write_output(result["csv"].as<std::string>(), out);
  }
  const PowerPoint at_mp = power_at(m, b, sb, vmp);
  if (result.count("json")) {
    Json j;
    j["mass_kg"] = m;
    j["half_span_m"] = b;
    j["body_frontal_area_m2"] = sb;
    j["v_mp_m_s"] = vmp;
    j["v_mc_m_s"] = vmc;
    j["power_at_v_mp_w"] = at_mp.total;
    j["v_obs_m_s"] = observed_speed_ratio(m) * vmp;
    std::cout << j.dump(2) << "\n";
  } else if (!result.count("csv") || result["csv"].as<std::string>() != "-") {
    std::printf("mass %g kg, half span %g m, frontal area %g m^2\n", m, b, sb);
    std::printf("V_mp  %.6g m/s  (minimum power, %.6g W)\n", vmp, at_mp.total);
    std::printf("V_mc  %.6g m/s  (maximum range)\n", vmc);
    std::printf("V_obs %.6g m/s  (bird regression, eq. 11)\n", observed_speed_ratio(m) * vmp);
  }
  return 0;
}

}  // namespace flyer::cli
