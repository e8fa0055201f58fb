#include "recording/flight_summary.h"

#include "core/error.h"

namespace flyer {

const char* end_reason_name(EndReason reason) {
  return enum_name(kEndReasonNames, reason);
}

EndReason end_reason_from_name(const std::string& name) {
  return enum_from_name(kEndReasonNames, "", name);
}

Json flight_summary_to_json(const FlightSummary& s) {
  Json j;
  j["end_reason"] = end_reason_name(s.end_reason);
  j["detail"] = s.detail;
  j["steps"] = s.steps;
  j["flight_time_s"] = s.flight_time_s;
  j["mean_speed_m_s"] = s.mean_speed_m_s;
  j["v_mp_m_s"] = s.v_mp_m_s;
  j["speed_ratio"] = s.v_mp_m_s > 0 ? s.mean_speed_m_s / s.v_mp_m_s : 0.0;
  j["altitude_start_m"] = s.altitude_start_m;
  j["altitude_end_m"] = s.altitude_end_m;
  j["altitude_min_m"] = s.altitude_min_m;
  j["distance_m"] = s.distance_m;
  j["clapped"] = s.clapped;
  // Omitted for one sub-step, so one-sub-step recordings keep their bytes (see SimOptions).
  if (s.substeps != 1) j["substeps"] = s.substeps;
  return j;
}

FlightSummary flight_summary_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  FlightSummary s;
  if (auto v = r.string(j, "", "end_reason")) {
    try {
      s.end_reason = end_reason_from_name(*v);
    } catch (const InputError& e) {
      r.problem("end_reason", e.what());
    }
  }
  s.detail = r.string(j, "", "detail").value_or("");
  s.steps = static_cast<int>(r.integer(j, "", "steps").value_or(0));
  s.flight_time_s = r.number(j, "", "flight_time_s").value_or(0.0);
  s.mean_speed_m_s = r.number(j, "", "mean_speed_m_s").value_or(0.0);
  s.v_mp_m_s = r.number(j, "", "v_mp_m_s").value_or(0.0);
  s.altitude_start_m = r.number(j, "", "altitude_start_m").value_or(0.0);
  s.altitude_end_m = r.number(j, "", "altitude_end_m").value_or(0.0);
  s.altitude_min_m = r.number(j, "", "altitude_min_m").value_or(0.0);
  s.distance_m = r.number(j, "", "distance_m").value_or(0.0);
  if (const Json* c = r.member(j, "", "clapped"); c && c->is_boolean()) s.clapped = c->get<bool>();
  if (j.is_object() && j.contains("substeps")) {
    s.substeps = static_cast<int>(r.integer(j, "", "substeps").value_or(1));
    if (s.substeps < 1) r.problem("substeps", "expected a whole number of at least 1");
  }
  r.throw_if_problems();
  return s;
}

}  // namespace flyer
