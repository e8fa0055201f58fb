#include "experiments/creature_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/atomic_file.h"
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

namespace {

// The article's columns after name and species, and where each goes (X-macro).
#define FLYER_ARTICLE_COLUMNS(X)                   \
  X(mass_kg, r.morphometrics.mass_kg)              \
  X(wing_area_m2, r.morphometrics.wing_area_m2)    \
  X(half_span_m, r.morphometrics.half_span_m)      \
  X(wing_loading_g_cm2, loading_g_cm2)             \
  X(aspect_ratio, r.morphometrics.aspect_ratio)    \
  X(frequency_hz, r.morphometrics.frequency_hz)    \
  X(average_speed_m_s, r.flight.mean_speed_m_s)    \
  X(v_mp_m_s, r.morphometrics.v_mp_m_s)            \
  X(strouhal_amplitude_m, r.strouhal->amplitude_m) \
  X(strouhal_number, r.strouhal->st)

}  // namespace

std::vector<CreatureRow> read_article_creatures(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::vector<CsvRecord> records = parse_csv(read_file(path), source);
  const std::vector<std::string> header = {"name", "species"
#define FLYER_ARTICLE_NAME(column, field) , #column
                                           FLYER_ARTICLE_COLUMNS(FLYER_ARTICLE_NAME)
#undef FLYER_ARTICLE_NAME
  };
  if (records.empty() || records[0].fields != header) {
    std::string want;
    for (const std::string& h : header) want += (want.empty() ? "" : ",") + h;
    throw InputError(source + ": line 1: expected the header " + want);
  }
  std::vector<CreatureRow> rows;
  for (std::size_t k = 1; k < records.size(); ++k) {
    const std::vector<std::string>& cells = records[k].fields;
    const std::string where = source + ": line " + std::to_string(records[k].line);
    if (cells.size() != header.size()) {
      throw InputError(where + ": " + std::to_string(cells.size()) + " fields, expected " +
                       std::to_string(header.size()));
    }
    CreatureRow r;
    r.name = cells[0];
    r.species = cells[1];
    r.source = "article";
    r.article = true;
    r.strouhal = StrouhalResult{};
    double loading_g_cm2 = 0.0;
    std::size_t i = 2;
    auto number = [&](const char* column) {
      const std::string& text = cells[i++];
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v <= 0.0) {
        throw InputError(where + ": field " + column + ": \"" + text +
                         "\" is not a positive number");
      }
      return v;
    };
#define FLYER_ARTICLE_READ(column, field) field = number(#column);
    FLYER_ARTICLE_COLUMNS(FLYER_ARTICLE_READ)
#undef FLYER_ARTICLE_READ
    // Table 3 takes St at the wingbeat frequency and the cruise speed of Table 2.
    r.strouhal->frequency_hz = r.morphometrics.frequency_hz;
    r.strouhal->speed_m_s = r.flight.mean_speed_m_s;
    r.morphometrics.wing_loading_kg_m2 = 10.0 * loading_g_cm2;
    rows.push_back(r);
  }
  return rows;
}

std::vector<CreatureRow> beside_article(const std::vector<CreatureRow>& ours,
                                        const std::vector<CreatureRow>& article) {
  std::vector<CreatureRow> out;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    out.push_back(ours[k]);
    bool last_of_species = true;
    for (std::size_t j = k + 1; j < ours.size(); ++j)
      last_of_species = last_of_species && ours[j].species != ours[k].species;
    if (!last_of_species) continue;
    for (const CreatureRow& a : article) {
      if (a.species == ours[k].species) out.push_back(a);
    }
  }
  return out;
}

std::string creature_table_csv(const std::vector<CreatureRow>& rows) {
  std::string out =
      "name,species,mass_kg,wing_area_m2,half_span_m,wing_loading_g_cm2,aspect_ratio,"
      "frequency_hz,average_speed_m_s,v_mp_m_s,strouhal_frequency_hz,strouhal_amplitude_m,"
      "strouhal_speed_m_s,strouhal_number,flight_time_s,end_reason,fitness,source\n";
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
    if (r.article) {
      out += ",,";
    } else {
      std::snprintf(buf, sizeof buf, "%.9g,%s,%.9g", r.flight.flight_time_s,
                    end_reason_name(r.flight.end_reason), r.fitness);
      out += buf;
    }
    out += "," + csv_field(r.source) + "\n";
  }
  return out;
}

namespace {

std::string shown_name(const CreatureRow& r) {
  return r.article ? "article " + r.name : r.name;
}

}  // namespace

std::string creature_table_markdown(const std::vector<CreatureRow>& rows) {
  std::string out =
      "| name | mass (kg) | wing area (m²) | half span (m) | wing loading (g/cm²) | AR | "
      "frequency (Hz) | average speed (m/s) | V_mp (m/s) "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  char buf[512];
  for (const CreatureRow& r : rows) {
    const Morphometrics& m = r.morphometrics;
    std::snprintf(
        buf, sizeof buf, "| %s | %.3f | %.4f | %.3f | %.3f | %.2f | %.3f | %.2f | %.2f |\n",
        shown_name(r).c_str(), m.mass_kg, m.wing_area_m2, m.half_span_m, m.wing_loading_g_cm2(),
        m.aspect_ratio, m.frequency_hz, r.flight.mean_speed_m_s, m.v_mp_m_s);
    out += buf;
  }
  out += "\n| name | frequency (Hz) | amplitude (m) | speed (m/s) | St |\n|---|---|---|---|---|\n";
  for (const CreatureRow& r : rows) {
    if (r.strouhal) {
      std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f | %.2f | %.3f |\n", shown_name(r).c_str(),
                    r.strouhal->frequency_hz, r.strouhal->amplitude_m, r.strouhal->speed_m_s,
                    r.strouhal->st);
    } else {
      std::snprintf(buf, sizeof buf, "| %s | - | - | - | - (flight too short) |\n",
                    shown_name(r).c_str());
    }
    out += buf;
  }
  return out;
}

}  // namespace flyer
