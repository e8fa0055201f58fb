#include "experiments/creature_table.h"

#include <cstdio>

#include "core/csv.h"
#include "core/error.h"
#include "model/development.h"
#include "sim/flight.h"

namespace flyer {

CreatureRow measure_creature(const Genome& genome, const Species& species, const std::string& name,
                             double seconds, FlightRecording* recording, int substeps) {
  const CreatureModel m = develop(genome, species);
  if (!m.viable) throw InputError(name + ": not viable: " + m.problems.front());
  CreatureRow row;
  row.name = name;
  row.species = species.name;
  row.morphometrics = m.morphometrics;
  SimOptions o;
  o.seconds = seconds;
  o.substeps = substeps;
  FlightRecording local;
  FlightRecording& r = recording != nullptr ? *recording : local;
  row.flight = simulate_flight(m, o, &r);
  try {
    row.strouhal = strouhal_number(r);
  } catch (const InputError&) {
    row.strouhal.reset();
  }
  return row;
}

std::string creature_table_csv(const std::vector<CreatureRow>& rows) {
  std::string out =
      "name,species,mass_kg,wing_area_m2,half_span_m,wing_loading_g_cm2,aspect_ratio,"
      "frequency_hz,average_speed_m_s,v_mp_m_s,strouhal_frequency_hz,strouhal_amplitude_m,"
      "strouhal_speed_m_s,strouhal_number,flight_time_s,end_reason,fitness\n";
  char buf[512];
  for (const CreatureRow& r : rows) {
    const Morphometrics& m = r.morphometrics;
    out += csv_field(r.name) + "," + csv_field(r.species) + ",";
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", m.mass_kg,
                  m.wing_area_m2, m.half_span_m, m.wing_loading_g_cm2(), m.aspect_ratio,
                  m.frequency_hz, r.flight.mean_speed_m_s, m.v_mp_m_s);
    out += buf;
    if (r.strouhal) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,", r.strouhal->frequency_hz,
                    r.strouhal->amplitude_m, r.strouhal->speed_m_s, r.strouhal->st);
      out += buf;
    } else {
      out += ",,,,";
    }
    std::snprintf(buf, sizeof buf, "%.9g,%s,%.9g\n", r.flight.flight_time_s,
                  end_reason_name(r.flight.end_reason), r.fitness);
    out += buf;
  }
  return out;
}

std::string creature_table_markdown(const std::vector<CreatureRow>& rows) {
  std::string out =
      "| name | mass (kg) | wing area (m²) | half span (m) | wing loading (g/cm²) | AR | "
      "frequency (Hz) | average speed (m/s) | V_mp (m/s) "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  char buf[512];
  for (const CreatureRow& r : rows) {
    const Morphometrics& m = r.morphometrics;
    std::snprintf(buf, sizeof buf,
                  "| %s | %.3f | %.4f | %.3f | %.3f | %.2f | %.3f | %.2f | %.2f |\n",
                  r.name.c_str(), m.mass_kg, m.wing_area_m2, m.half_span_m, m.wing_loading_g_cm2(),
                  m.aspect_ratio, m.frequency_hz, r.flight.mean_speed_m_s, m.v_mp_m_s);
    out += buf;
  }
  out += "\n| name | frequency (Hz) | amplitude (m) | speed (m/s) | St |\n|---|---|---|---|---|\n";
  for (const CreatureRow& r : rows) {
    if (r.strouhal) {
      std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f | %.2f | %.3f |\n", r.name.c_str(),
                    r.strouhal->frequency_hz, r.strouhal->amplitude_m, r.strouhal->speed_m_s,
                    r.strouhal->st);
    } else {
      std::snprintf(buf, sizeof buf, "| %s | - | - | - | - (flight too short) |\n", r.name.c_str());
    }
    out += buf;
  }
  return out;
}

}  // namespace flyer
