#include "jobs/index.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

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

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"' && cells.back().empty()) {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) throw InputError(where + ": a quoted field is not closed");
  return cells;
}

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
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line + "\n" != index_csv_header())
    throw InputError(path.string() + ": not a batch-render index (its header differs)");
  std::vector<IndexRow> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = path.string() + ": row " + std::to_string(number);
    const std::vector<std::string> cells = split_csv_line(line, where);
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
      "loading (g/cm²) | AR | frequency (Hz) | average speed (m/s) | V_mp (m/s) | files |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const IndexRow& c : rows) {
    md += "| " + c.name + " | " + c.species + " | " + c.run + " | " + cell(c.fitness, "%.4f") +
          " | " + cell(c.mass_kg, "%.3f") + " | " + cell(c.wing_area_m2, "%.4f") + " | " +
          cell(c.half_span_m, "%.3f") + " | " + cell(c.wing_loading_g_cm2, "%.3f") + " | " +
          cell(c.aspect_ratio, "%.2f") + " | " + cell(c.frequency_hz, "%.2f") + " | " +
          cell(c.average_speed_m_s, "%.2f") + " | " + cell(c.v_mp_m_s, "%.2f") + " | [movie](" +
          c.movie + "), [still](" + c.still + "), [strip](" + c.strip + ") |\n";
  }
  return md;
}

}  // namespace flyer
