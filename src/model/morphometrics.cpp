#include "model/morphometrics.h"

namespace flyer {

Json morphometrics_to_json(const Morphometrics& m) {
  Json j;
  j["mass_kg"] = m.mass_kg;
  j["wing_area_m2"] = m.wing_area_m2;
  j["half_span_m"] = m.half_span_m;
  j["aspect_ratio"] = m.aspect_ratio;
  j["wing_loading_g_cm2"] = m.wing_loading_g_cm2();
  j["wing_loading_kg_m2"] = m.wing_loading_kg_m2;
  j["body_frontal_area_m2"] = m.body_frontal_area_m2;
  j["v_mp_m_s"] = m.v_mp_m_s;
  j["v_mc_m_s"] = m.v_mc_m_s;
  j["frequency_hz"] = m.frequency_hz;
  j["start_altitude_m"] = m.start_altitude_m;
  return j;
}

Morphometrics morphometrics_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  Morphometrics m;
  auto get = [&](const char* key) { return r.number(j, "", key).value_or(0.0); };
  m.mass_kg = get("mass_kg");
  m.wing_area_m2 = get("wing_area_m2");
  m.half_span_m = get("half_span_m");
  m.aspect_ratio = get("aspect_ratio");
  m.wing_loading_kg_m2 = get("wing_loading_kg_m2");
  m.body_frontal_area_m2 = get("body_frontal_area_m2");
  m.v_mp_m_s = get("v_mp_m_s");
  m.v_mc_m_s = get("v_mc_m_s");
  m.frequency_hz = get("frequency_hz");
  m.start_altitude_m = get("start_altitude_m");
  r.throw_if_problems();
  return m;
}

}  // namespace flyer
