#include "model/species.h"

#include <cctype>
#include <cstdlib>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"

#ifndef FLYER_SOURCE_ASSET_DIR
#define FLYER_SOURCE_ASSET_DIR "assets"
#endif

namespace flyer {

std::filesystem::path asset_dir() {
  if (const char* env = std::getenv("FLYER_ASSETS"); env != nullptr && *env != '\0') {
    return env;
  }
  return FLYER_SOURCE_ASSET_DIR;
}

Species parse_species(const std::string& text, const std::string& source) {
  const Json doc = parse_json(text, source);
  FieldReader r(source);
  Species s;
  r.expect_format(doc, "flyer-species", 1);
  r.throw_if_problems();

  auto range = [&](const char* key, Range& out) {
    if (auto v = r.range(doc, "", key)) out = *v;
  };
  auto positive = [&](const char* key, double& out) {
    if (auto v = r.number_in(doc, "", key, {1e-12, 1e12})) out = *v;
  };
  auto count = [&](const char* key, int& lo, int& hi) {
    if (auto v = r.range(doc, "", key)) {
      lo = static_cast<int>(v->lo);
      hi = static_cast<int>(v->hi);
      if (lo != v->lo || hi != v->hi || lo < 1) r.problem(key, "expected whole numbers >= 1");
    }
  };
  if (auto v = r.string(doc, "", "name")) s.name = *v;
  range("mass_kg", s.mass_kg);
  count("segments", s.min_segments, s.max_segments);
  range("body_length_m", s.body_length_m);
  range("body_radius_ratio", s.body_radius_ratio);
  range("segment_length_m", s.segment_length_m);
  positive("segment_radius_m", s.segment_radius_m);
  range("psi_rad", s.psi_rad);
  range("frequency_hz", s.frequency_hz);
  count("control_points", s.min_control_points, s.max_control_points);
  positive("time_step_s", s.time_step_s);
  range("wing_loading_g_cm2", s.wing_loading_g_cm2);
  range("aspect_ratio", s.aspect_ratio);
  positive("start_height_m", s.start_height_m);
  range("tail_radius_ratio", s.tail_radius_ratio);
  range("wing_root_length_ratio", s.wing_root_length_ratio);
  range("wing_root_height_ratio", s.wing_root_height_ratio);
  range("wing_root_forward_ratio", s.wing_root_forward_ratio);
  positive("joint_range_rad", s.joint_range_rad);
  range("sweep_angle_deg", s.sweep_angle_deg);
  positive("tail_spread_deg", s.tail_spread_deg);
  positive("motor_gain_per_s", s.motor_gain_per_s);
  positive("motor_max_torque_mgb", s.motor_max_torque_mgb);
  if (auto v = r.integer(doc, "", "patches_per_membrane")) {
    if (*v != 1 && *v != 4 && *v != 16 && *v != 64) {
      r.problem("patches_per_membrane", std::to_string(*v) + " is not 1, 4, 16 or 64");
    } else {
      s.patches_per_membrane = static_cast<int>(*v);
    }
  }
  r.reject_unknown(doc, "",
                   {"format",
                    "version",
                    "name",
                    "description",
                    "mass_kg",
                    "segments",
                    "body_length_m",
                    "body_radius_ratio",
                    "segment_length_m",
                    "segment_radius_m",
                    "psi_rad",
                    "frequency_hz",
                    "control_points",
                    "time_step_s",
                    "wing_loading_g_cm2",
                    "aspect_ratio",
                    "start_height_m",
                    "tail_radius_ratio",
                    "wing_root_length_ratio",
                    "wing_root_height_ratio",
                    "wing_root_forward_ratio",
                    "joint_range_rad",
                    "sweep_angle_deg",
                    "tail_spread_deg",
                    "motor_gain_per_s",
                    "motor_max_torque_mgb",
                    "patches_per_membrane"});
  if (s.frequency_hz.lo <= 0) r.problem("frequency_hz", "expected frequencies above 0");
  if (s.wing_loading_g_cm2.lo <= 0) r.problem("wing_loading_g_cm2", "expected values above 0");
  if (s.min_segments > s.max_segments) r.problem("segments", "expected lo <= hi");
  r.throw_if_problems();
  return s;
}

std::string species_to_text(const Species& s) {
  auto range = [](Range r) { return Json::array({r.lo, r.hi}); };
  Json j;
  j["format"] = "flyer-species";
  j["version"] = 1;
  j["name"] = s.name;
  j["mass_kg"] = range(s.mass_kg);
  j["segments"] = Json::array({s.min_segments, s.max_segments});
  j["body_length_m"] = range(s.body_length_m);
  j["body_radius_ratio"] = range(s.body_radius_ratio);
  j["segment_length_m"] = range(s.segment_length_m);
  j["segment_radius_m"] = s.segment_radius_m;
  j["psi_rad"] = range(s.psi_rad);
  j["frequency_hz"] = range(s.frequency_hz);
  j["control_points"] = Json::array({s.min_control_points, s.max_control_points});
  j["time_step_s"] = s.time_step_s;
  j["wing_loading_g_cm2"] = range(s.wing_loading_g_cm2);
  j["aspect_ratio"] = range(s.aspect_ratio);
  j["start_height_m"] = s.start_height_m;
  j["tail_radius_ratio"] = range(s.tail_radius_ratio);
  j["wing_root_length_ratio"] = range(s.wing_root_length_ratio);
  j["wing_root_height_ratio"] = range(s.wing_root_height_ratio);
  j["wing_root_forward_ratio"] = range(s.wing_root_forward_ratio);
  j["joint_range_rad"] = s.joint_range_rad;
  j["sweep_angle_deg"] = range(s.sweep_angle_deg);
  j["tail_spread_deg"] = s.tail_spread_deg;
  j["motor_gain_per_s"] = s.motor_gain_per_s;
  j["motor_max_torque_mgb"] = s.motor_max_torque_mgb;
  j["patches_per_membrane"] = s.patches_per_membrane;
  return j.dump(2) + "\n";
}

Species load_species(const std::string& name_or_path) {
  std::filesystem::path path = name_or_path;
  const bool looks_like_path =
      name_or_path.find('/') != std::string::npos || path.extension() == ".json";
  if (!looks_like_path) {
    path = asset_dir() / "species" / (name_or_path + ".json");
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      std::string known;
      for (const auto& entry : std::filesystem::directory_iterator(asset_dir() / "species", ec)) {
        if (entry.path().extension() == ".json") {
          known += (known.empty() ? "" : ", ") + entry.path().stem().string();
        }
      }
      throw InputError("unknown species \"" + name_or_path + "\" (expected one of: " + known +
                       "; or a path to a species file)");
    }
  }
  return parse_species(read_file(path), path.string());
}

std::string species_prefix(const std::string& species) {
  if (species == "small") return "S";
  if (species == "medium") return "M";
  if (species == "heavy") return "H";
  return species.empty() ? "C" : std::string(1, static_cast<char>(std::toupper(species[0])));
}

}  // namespace flyer
