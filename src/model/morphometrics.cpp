#include "model/morphometrics.h"

namespace flyer {

// The numbers of Morphometrics in file order: X(stored, name), or X(derived, name) for one
// written from its method and not read back. (Files are ordered JSON: the order is the bytes.)
#define FLYER_MORPHOMETRICS_FIELDS(X) \
  X(stored, mass_kg)                  \
  X(stored, wing_area_m2)             \
  X(stored, half_span_m)              \
  X(stored, aspect_ratio)             \
  X(derived, wing_loading_g_cm2)      \
  X(stored, wing_loading_kg_m2)       \
  X(stored, body_frontal_area_m2)     \
  X(stored, v_mp_m_s)                 \
  X(stored, v_mc_m_s)                 \
  X(stored, frequency_hz)             \
  X(stored, start_altitude_m)

Json morphometrics_to_json(const Morphometrics& m) {
  Json j;
#define FLYER_MORPH_VALUE_stored(name) m.name
#define FLYER_MORPH_VALUE_derived(name) m.name()
#define FLYER_MORPH_PUT(kind, name) j[#name] = FLYER_MORPH_VALUE_##kind(name);
  FLYER_MORPHOMETRICS_FIELDS(FLYER_MORPH_PUT)
#undef FLYER_MORPH_PUT
  return j;
}

Morphometrics morphometrics_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  Morphometrics m;
#define FLYER_MORPH_GET_stored(name) m.name = r.number(j, "", #name).value_or(0.0);
#define FLYER_MORPH_GET_derived(name)
#define FLYER_MORPH_GET(kind, name) FLYER_MORPH_GET_##kind(name)
  FLYER_MORPHOMETRICS_FIELDS(FLYER_MORPH_GET)
#undef FLYER_MORPH_GET
  r.throw_if_problems();
  return m;
}

}  // namespace flyer
