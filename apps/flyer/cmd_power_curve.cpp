#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "model/power_curve.h"

namespace flyer::cli {

OptionTable power_curve_options() {
  OptionTable table("power-curve",
                    "(GENOME | --mass M --half-span B --frontal-area S) [--json] [--csv OUT]",
                    "Pennycuick's power curve (SPEC section 8): V_mp, V_mc and P(V).");
  const char* without = "without GENOME (with --mass, --half-span, --frontal-area)";
  table
      .add({required(real_opt("mass", nullptr, 1e-9, 1e6, "Mass (kg)"), without),
            required(real_opt("half-span", nullptr, 1e-9, 1e4, "Half span b (m)"), without),
            required(real_opt("frontal-area", nullptr, 1e-12, 1e4, "Body frontal area S_b (m^2)"),
                     without),
            flag_opt("json", "Print one JSON object"),
            text_opt("csv", nullptr, "Write the curve to OUT ('-' for stdout)"),
            acts_in(int_opt("points", "200", 2, 1000000, "Points on the curve"), "csv"),
            acts_in(real_opt("max-speed", nullptr, 1e-6, 1e6,
                             "Largest speed on the curve (m/s) (default: 3 V_mp)"),
                    "csv")})
      .mode("csv", "--csv");
  return table;
}

int run_power_curve(int argc, char** argv) {
  const OptionTable table = power_curve_options();
  const Args result = table.parse(argc, argv);
  const auto args = result.positionals(0, 1, "GENOME or --mass/--half-span/--frontal-area");
  result.act_in(result.given("csv") ? std::vector<std::string>{"csv"} : std::vector<std::string>{});
  double m = 0, b = 0, sb = 0;
  const bool given =
      result.given("mass") || result.given("half-span") || result.given("frontal-area");
  if (!args.empty()) {
    if (given)
      throw InputError("give either GENOME or --mass/--half-span/--frontal-area, not both");
    const CreatureModel model = load_creature(args[0]);
    m = model.morphometrics.mass_kg;
    b = model.morphometrics.half_span_m;
    sb = model.morphometrics.body_frontal_area_m2;
  } else {
    m = result.real("mass");
    b = result.real("half-span");
    sb = result.real("frontal-area");
  }
  const int points = static_cast<int>(result.integer("points"));
  const double vmp = minimum_power_speed(m, b, sb);
  const double vmc = maximum_range_speed(m, b, sb);
  const double vmax = result.given("max-speed") ? result.real("max-speed") : 3.0 * vmp;
  if (result.given("csv")) {
    const std::string csv = result.text("csv");
    if (csv != "-") require_writable_parent(csv, "--csv");
    write_output(csv, power_curve_csv(power_curve(m, b, sb, vmax, points)));
  }
  const PowerPoint at_mp = power_at(m, b, sb, vmp);
  if (result.flag("json")) {
    Json j;
    j["mass_kg"] = m;
    j["half_span_m"] = b;
    j["body_frontal_area_m2"] = sb;
    j["v_mp_m_s"] = vmp;
    j["v_mc_m_s"] = vmc;
    j["power_at_v_mp_w"] = at_mp.total;
    j["v_obs_m_s"] = observed_speed_ratio(m) * vmp;
    std::cout << j.dump(2) << "\n";
  } else if (!result.given("csv") || result.text("csv") != "-") {
    std::printf("mass %g kg, half span %g m, frontal area %g m^2\n", m, b, sb);
    std::printf("V_mp  %.6g m/s  (minimum power, %.6g W)\n", vmp, at_mp.total);
    std::printf("V_mc  %.6g m/s  (maximum range)\n", vmc);
    std::printf("V_obs %.6g m/s  (bird regression, eq. 11)\n", observed_speed_ratio(m) * vmp);
  }
  return 0;
}

}  // namespace flyer::cli
