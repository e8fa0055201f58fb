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

// The fields of a species file after its header and name, in file order: X(kind, name) with
// kind range ([lo, hi]), count ([lo, hi] whole numbers >= 1, in min_NAME and max_NAME),
// positive (a number > 0) or patches (1, 4, 16 or 64).
#define FLYER_SPECIES_FIELDS(X)     \
  X(range, mass_kg)                 \
  X(count, segments)                \
  X(range, body_length_m)           \
  X(range, body_radius_ratio)       \
  X(range, segment_length_m)        \
  X(positive, segment_radius_m)     \
  X(range, psi_rad)                 \
  X(range, frequency_hz)            \
  X(count, control_points)          \
  X(positive, time_step_s)          \
  X(range, wing_loading_g_cm2)      \
  X(range, aspect_ratio)            \
  X(positive, start_height_m)       \
  X(range, tail_radius_ratio)       \
  X(range, wing_root_length_ratio)  \
  X(range, wing_root_height_ratio)  \
  X(range, wing_root_forward_ratio) \
  X(positive, joint_range_rad)      \
  X(range, sweep_angle_deg)         \
  X(positive, tail_spread_deg)      \
  X(positive, motor_gain_per_s)     \
  X(positive, motor_max_torque_mgb) \
  X(patches, patches_per_membrane)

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
  auto patches = [&](const char* key, int& out) {
    if (auto v = r.integer(doc, "", key)) {
      if (*v != 1 && *v != 4 && *v != 16 && *v != 64) {
        r.problem(key, std::to_string(*v) + " is not 1, 4, 16 or 64");
      } else {
        out = static_cast<int>(*v);
      }
    }
  };
  if (auto v = r.string(doc, "", "name")) s.name = *v;
#define FLYER_SPECIES_READ_range(name) range(#name, s.name);
#define FLYER_SPECIES_READ_positive(name) positive(#name, s.name);
#define FLYER_SPECIES_READ_count(name) count(#name, s.min_##name, s.max_##name);
#define FLYER_SPECIES_READ_patches(name) patches(#name, s.name);
#define FLYER_SPECIES_READ(kind, name) FLYER_SPECIES_READ_##kind(name)
  FLYER_SPECIES_FIELDS(FLYER_SPECIES_READ)
#undef FLYER_SPECIES_READ
  std::vector<std::string> known = {"format", "version", "name", "description"};
#define FLYER_SPECIES_KEY(kind, name) known.push_back(#name);
  FLYER_SPECIES_FIELDS(FLYER_SPECIES_KEY)
#undef FLYER_SPECIES_KEY
  r.reject_unknown(doc, "", known);
  if (s.frequency_hz.lo <= 0) r.problem("frequency_hz", "expected frequencies above 0");
  if (s.wing_loading_g_cm2.lo <= 0) r.problem("wing_loading_g_cm2", "expected values above 0");
  if (s.min_segments > s.max_segments) r.problem("segments", "expected lo <= hi");
  r.throw_if_problems();
  return s;
}

std::string species_to_text(const Species& s) {
  Json j;
  j["format"] = "flyer-species";
  j["version"] = 1;
  j["name"] = s.name;
#define FLYER_SPECIES_VALUE_range(name) Json::array({s.name.lo, s.name.hi})
#define FLYER_SPECIES_VALUE_positive(name) s.name
#define FLYER_SPECIES_VALUE_count(name) Json::array({s.min_##name, s.max_##name})
#define FLYER_SPECIES_VALUE_patches(name) s.name
#define FLYER_SPECIES_WRITE(kind, name) j[#name] = FLYER_SPECIES_VALUE_##kind(name);
  FLYER_SPECIES_FIELDS(FLYER_SPECIES_WRITE)
#undef FLYER_SPECIES_WRITE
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
  Species s = parse_species(read_file(path), path.string());
  if (looks_like_path) s.file = std::filesystem::absolute(path).lexically_normal().string();
  return s;
}

std::string species_prefix(const std::string& species) {
  if (species == "small") return "S";
  if (species == "medium") return "M";
  if (species == "heavy") return "H";
  return species.empty() ? "C" : std::string(1, static_cast<char>(std::toupper(species[0])));
}

}  // namespace flyer
