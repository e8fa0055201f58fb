#include "recording/flight_summary.h"

#include "core/error.h"

namespace flyer {

const char* end_reason_name(EndReason reason) {
  return enum_name(kEndReasonNames, reason);
}

EndReason end_reason_from_name(const std::string& name) {
  return enum_from_name(kEndReasonNames, "", name);
}

namespace {

double speed_ratio(const FlightSummary& s) {
  return s.v_mp_m_s > 0 ? s.mean_speed_m_s / s.v_mp_m_s : 0.0;
}

}  // namespace

// The numbers of FlightSummary in file order: X(stored, name), or X(derived, name) for one
// written from a function of the others and not read back. (Files are ordered JSON.)
#define FLYER_SUMMARY_NUMBERS(X) \
  X(stored, flight_time_s)       \
  X(stored, mean_speed_m_s)      \
  X(stored, v_mp_m_s)            \
  X(derived, speed_ratio)        \
  X(stored, altitude_start_m)    \
  X(stored, altitude_end_m)      \
  X(stored, altitude_min_m)      \
  X(stored, distance_m)

Json flight_summary_to_json(const FlightSummary& s) {
  Json j;
  j["end_reason"] = end_reason_name(s.end_reason);
  j["detail"] = s.detail;
  j["steps"] = s.steps;
#define FLYER_SUMMARY_VALUE_stored(name) s.name
#define FLYER_SUMMARY_VALUE_derived(name) name(s)
#define FLYER_SUMMARY_PUT(kind, name) j[#name] = FLYER_SUMMARY_VALUE_##kind(name);
  FLYER_SUMMARY_NUMBERS(FLYER_SUMMARY_PUT)
#undef FLYER_SUMMARY_PUT
  j["clapped"] = s.clapped;
  // Omitted for one sub-step, so one-sub-step recordings keep their bytes (see SimOptions).
  if (s.substeps != 1) j["substeps"] = s.substeps;
  return j;
}

FlightSummary flight_summary_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  FlightSummary s;
  if (auto v = r.choice(j, "", "end_reason", kEndReasonNames)) s.end_reason = *v;
  s.detail = r.string(j, "", "detail").value_or("");
  s.steps = static_cast<int>(r.integer(j, "", "steps").value_or(0));
#define FLYER_SUMMARY_GET_stored(name) s.name = r.number(j, "", #name).value_or(0.0);
#define FLYER_SUMMARY_GET_derived(name)
#define FLYER_SUMMARY_GET(kind, name) FLYER_SUMMARY_GET_##kind(name)
  FLYER_SUMMARY_NUMBERS(FLYER_SUMMARY_GET)
#undef FLYER_SUMMARY_GET
  if (const Json* c = r.member(j, "", "clapped"); c && c->is_boolean()) s.clapped = c->get<bool>();
  if (j.is_object() && j.contains("substeps")) {
    s.substeps = static_cast<int>(r.integer(j, "", "substeps").value_or(1));
    if (s.substeps < 1) r.problem("substeps", "expected a whole number of at least 1");
  }
  r.throw_if_problems();
  return s;
}

}  // namespace flyer
