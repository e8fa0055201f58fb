// The morphometric numbers of a developed creature (SPEC section 4).
#pragma once

#include "core/json_fields.h"

namespace flyer {

/// The numbers `flyer info` prints (SPEC section 4), at the neutral pose.
struct Morphometrics {
  double mass_kg = 0.0;
  double wing_area_m2 = 0.0;          ///< Sum of both wings' membrane triangles.
  double half_span_m = 0.0;           ///< Largest |l| of any segment end point.
  double aspect_ratio = 0.0;          ///< 4 b^2 / S.
  double wing_loading_kg_m2 = 0.0;    ///< m / S.
  double body_frontal_area_m2 = 0.0;  ///< pi R^2.
  double v_mp_m_s = 0.0;              ///< Eq. (10).
  double v_mc_m_s = 0.0;              ///< Maximum-range speed.
  double frequency_hz = 0.0;          ///< 1 / T.
  double start_altitude_m = 0.0;      ///< Eq. (14), or start_height_m for a fixed launch (m).

  double wing_loading_g_cm2() const { return wing_loading_kg_m2 / 10.0; }
};

/// Morphometrics as JSON, with the field names `flyer info --json` prints.
Json morphometrics_to_json(const Morphometrics& m);
/// Reads morphometrics written by morphometrics_to_json; throws InputError naming `source`.
Morphometrics morphometrics_from_json(const Json& json, const std::string& source);

}  // namespace flyer
