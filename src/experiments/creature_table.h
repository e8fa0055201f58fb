// Tables like the article's Table 2 (morphology and speed) and Table 3 (Strouhal numbers).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/strouhal.h"
#include "model/creature_model.h"
#include "model/genome.h"
#include "model/species.h"
#include "recording/flight_summary.h"
#include "recording/recording.h"

namespace flyer {

/// One creature measured: its morphometrics, a 45 s flight and the flight's Strouhal number.
struct CreatureRow {
  std::string name;
  std::string species;
  std::string source;    ///< Run directory or genome file it came from.
  double fitness = 0.0;  ///< From the run (0 for a plain genome).
  Morphometrics morphometrics;
  FlightSummary flight;
  std::optional<StrouhalResult> strouhal;  ///< Missing when the flight was too short.
  bool article = false;  ///< The article's creature: morphometrics, speed and St, no flight.
};

/// The article's Tables 2 and 3 (assets/data/article_creatures.csv: name, species, mass_kg,
/// wing_area_m2, half_span_m, wing_loading_g_cm2, aspect_ratio, frequency_hz,
/// average_speed_m_s, v_mp_m_s, strouhal_amplitude_m, strouhal_number) as rows with `article`
/// set and source "article". InputError naming the file, the row and the field.
std::vector<CreatureRow> read_article_creatures(const std::filesystem::path& path);

/// `ours` with the article's rows of each species right after that species' last row (species
/// in the order ours first names them; the article's rows of other species are left out).
std::vector<CreatureRow> beside_article(const std::vector<CreatureRow>& ours,
                                        const std::vector<CreatureRow>& article);

/// Develops the genome, flies it for `seconds` at `substeps` (0: the automatic rule) and
/// measures it. With `recording`, the flight is kept there.
CreatureRow measure_creature(const Genome& genome, const Species& species, const std::string& name,
                             double seconds = 45.0, FlightRecording* recording = nullptr,
                             int substeps = 0);

/// CSV with the columns of both tables: name, species, mass_kg, wing_area_m2, half_span_m,
/// wing_loading_g_cm2, aspect_ratio, frequency_hz, average_speed_m_s, v_mp_m_s, then
/// strouhal_frequency_hz, amplitude_m, speed_m_s, st, and flight_time_s, end_reason, fitness,
/// source (the article's rows leave the flight's three empty).
std::string creature_table_csv(const std::vector<CreatureRow>& rows);
/// The same as two Markdown tables (Table 2, Table 3); the article's rows are named
/// "article NAME".
std::string creature_table_markdown(const std::vector<CreatureRow>& rows);

}  // namespace flyer
