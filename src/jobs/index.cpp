#include "jobs/index.h"

#include <algorithm>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"

namespace flyer {

namespace {

constexpr int kColumns = 0
#define FLYER_INDEX_COUNT(type, field, format) +1
    FLYER_INDEX_COLUMNS(FLYER_INDEX_COUNT)
#undef FLYER_INDEX_COUNT
    ;

std::string cell(int v, const char* format) {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}
std::string cell(double v, const char* format) {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}
std::string cell(const std::string& v, const char*) {
  return csv_field(v);
}

// Parses `text` into `out`; false if it is not a whole number of the type.
bool parse_cell(const std::string& text, std::string& out) {
  out = text;
  return true;
}
bool parse_cell(const std::string& text, int& out) {
  std::size_t used = 0;
  try {
    out = std::stoi(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}
bool parse_cell(const std::string& text, double& out) {
  std::size_t used = 0;
  try {
    out = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

}  // namespace

std::string index_csv_header() {
  std::string h;
#define FLYER_INDEX_NAME(type, field, format) h += (h.empty() ? "" : ",") + std::string(#field);
  FLYER_INDEX_COLUMNS(FLYER_INDEX_NAME)
#undef FLYER_INDEX_NAME
  return h + "\n";
}

std::string index_csv(std::vector<IndexRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const IndexRow& a, const IndexRow& b) { return a.order < b.order; });
  std::string csv = index_csv_header();
  for (const IndexRow& r : rows) {
    std::string line;
#define FLYER_INDEX_CELL(type, field, format) \
  line += (line.empty() ? "" : ",") + cell(r.field, format);
    FLYER_INDEX_COLUMNS(FLYER_INDEX_CELL)
#undef FLYER_INDEX_CELL
    csv += line + "\n";
  }
  return csv;
}

std::vector<IndexRow> read_index_csv(const std::filesystem::path& path) {
  return parse_index_csv(read_file(path), path.string());
}

std::vector<IndexRow> parse_index_csv(const std::string& text, const std::string& source) {
  const std::vector<CsvRecord> records = parse_csv(text, source);
  std::string header;
  for (std::size_t i = 0; !records.empty() && i < records[0].fields.size(); ++i) {
    header += (i ? "," : "") + records[0].fields[i];
  }
  if (records.empty() || records[0].line != 1 || header + "\n" != index_csv_header())
    throw InputError(source + ": not a batch-render index (its header differs)");
  std::vector<IndexRow> rows;
  for (std::size_t k = 1; k < records.size(); ++k) {
    const std::vector<std::string>& cells = records[k].fields;
    const std::string where = source + ": row " + std::to_string(records[k].line);
    if (static_cast<int>(cells.size()) != kColumns) {
      throw InputError(where + " has " + std::to_string(cells.size()) + " fields, expected " +
                       std::to_string(kColumns));
    }
    IndexRow r;
    int i = 0;
#define FLYER_INDEX_READ(type, field, format)                                             \
  if (!parse_cell(cells[i], r.field))                                                     \
    throw InputError(where + ": field " #field ": \"" + cells[i] + "\" is not a " #type); \
  ++i;
    FLYER_INDEX_COLUMNS(FLYER_INDEX_READ)
#undef FLYER_INDEX_READ
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string index_markdown(const std::vector<IndexRow>& rows) {
  std::string md =
      "| name | species | run | fitness | mass (kg) | wing area (m²) | half span (m) | wing "
      "loading (g/cm²) | AR | frequency (Hz) | average speed (m/s) | V_mp (m/s) | playback | files "
      "|\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const IndexRow& c : rows) {
    md += "| " + c.name + " | " + c.species + " | " + c.run + " | " + cell(c.fitness, "%.4f") +
          " | " + cell(c.mass_kg, "%.3f") + " | " + cell(c.wing_area_m2, "%.4f") + " | " +
          cell(c.half_span_m, "%.3f") + " | " + cell(c.wing_loading_g_cm2, "%.3f") + " | " +
          cell(c.aspect_ratio, "%.2f") + " | " + cell(c.frequency_hz, "%.2f") + " | " +
          cell(c.average_speed_m_s, "%.2f") + " | " + cell(c.v_mp_m_s, "%.2f") + " | " +
          cell(c.playback, "%g") + "x | [movie](" + c.movie + "), [still](" + c.still +
          "), [strip](" + c.strip + ") |\n";
  }
  return md;
}

}  // namespace flyer
