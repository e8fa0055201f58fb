#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "model/substeps.h"
#include "render/video/provenance.h"

namespace flyer::cli {

OptionTable info_options() {
  OptionTable table("info", "(GENOME | MOVIE.mp4|webm|gif | IMAGE.png) [--json]",
                    "Morphometrics of a genome's creature at the neutral pose (SPEC section 4) "
                    "and its characteristic speeds; for a movie or image flyer rendered, its "
                    "provenance: the creature, the genome's hash, the flyer version and the "
                    "render options.");
  table.add({flag_opt("json", "Print one JSON object")});
  return table;
}

int run_info(int argc, char** argv) {
  const OptionTable table = info_options();
  const Args result = table.parse(argc, argv);
  const auto args = result.positionals(1, 1, "GENOME (a genome file), a movie or a PNG");
  if (is_tagged_media(args[0])) {
    Provenance tags = read_provenance(args[0]);
    std::erase_if(tags, [](const auto& kv) { return !kv.first.starts_with("flyer_"); });
    if (!tags.contains("flyer_version")) {
      throw InputError(args[0] + ": no flyer provenance tags (not rendered by this flyer)");
    }
    if (result.flag("json")) {
      Json j = Json::object();
      for (const auto& [k, v] : tags) j[k] = v;
      std::cout << j.dump(2) << "\n";
    } else {
      for (const auto& [k, v] : tags) std::printf("%-20s %s\n", (k + ":").c_str(), v.c_str());
    }
    return 0;
  }
  const CreatureModel m = load_creature(args[0]);
  const Morphometrics& mm = m.morphometrics;
  const SubstepNeeds needs = substep_needs(m);
  if (result.flag("json")) {
    Json j;
    j["name"] = m.genome.name;
    j["species"] = m.species.name;
    const Json morph = morphometrics_to_json(mm);
    for (const auto& [k, v] : morph.items()) j[k] = v;
    j["segments"] = m.segment_count();
    j["degrees_of_freedom"] = m.dofs.size();
    j["motor_max_torque_n_m"] = m.motor_max_torque;
    j["substeps"] = m.viable ? needs.substeps : 1;  // what --substeps auto takes
    j["aero_time_constant_s"] = needs.aero_time_constant_s;
    j["max_joint_rate_rad_s"] = needs.max_joint_rate_rad_s;
    j["launch"] = enum_name(kLaunchNames, m.genome.launch);
    j["viable"] = m.viable;
    if (!m.viable) j["problems"] = m.problems;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  auto row = [](const char* label, double value, const char* unit) {
    std::printf("  %-22s %12.6g %s\n", label, value, unit);
  };
  std::printf("%s (%s), %d segments per wing, %zu degrees of freedom\n",
              m.genome.name.empty() ? args[0].c_str() : m.genome.name.c_str(),
              m.species.name.c_str(), m.segment_count(), m.dofs.size());
  row("mass", mm.mass_kg, "kg");
  row("wing area", mm.wing_area_m2, "m^2");
  row("half span", mm.half_span_m, "m");
  row("aspect ratio", mm.aspect_ratio, "");
  row("wing loading", mm.wing_loading_g_cm2(), "g/cm^2");
  row("body frontal area", mm.body_frontal_area_m2, "m^2");
  row("V_mp", mm.v_mp_m_s, "m/s");
  row("V_mc", mm.v_mc_m_s, "m/s");
  row("wingbeat frequency", mm.frequency_hz, "Hz");
  row("start altitude", mm.start_altitude_m,
      m.genome.launch == Launch::kFixed ? "m (fixed launch: the species' height)" : "m (eq. (14))");
  row("motor torque limit", m.motor_max_torque, "N m");
  if (m.viable) {
    std::printf("  %-22s %12d (automatic: tau %.3g ms, fastest joint target %.4g rad/s)\n",
                "physics sub-steps", needs.substeps, 1e3 * needs.aero_time_constant_s,
                needs.max_joint_rate_rad_s);
    std::printf("  viable\n");
  } else {
    std::printf("  NOT viable:\n");
    for (const auto& p : m.problems) std::printf("    %s\n", p.c_str());
  }
  return 0;
}

}  // namespace flyer::cli
