// The index of a batch render: one typed row per creature, written as index.csv (RFC 4180:
// a field holding a comma, a quote or a line break is quoted) and index.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace flyer {

/// The columns of index.csv, in order: X(type, name, CSV format). One list for the header,
/// the writer and the reader.
#define FLYER_INDEX_COLUMNS(X)          \
  X(int, order, "%d")                   \
  X(std::string, id, "")                \
  X(std::string, name, "")              \
  X(std::string, species, "")           \
  X(std::string, run, "")               \
  X(double, fitness, "%.9g")            \
  X(double, mass_kg, "%.9g")            \
  X(double, wing_area_m2, "%.9g")       \
  X(double, half_span_m, "%.9g")        \
  X(double, wing_loading_g_cm2, "%.9g") \
  X(double, aspect_ratio, "%.9g")       \
  X(double, frequency_hz, "%.9g")       \
  X(double, average_speed_m_s, "%.9g")  \
  X(double, v_mp_m_s, "%.9g")           \
  X(std::string, movie, "")             \
  X(std::string, still, "")             \
  X(std::string, strip, "")             \
  X(double, playback, "%.9g")

/// One rendered creature: `order` in the whole batch (across shards), its files relative to
/// the index, its Table 2 values and the playback speed of its movie.
struct IndexRow {
#define FLYER_INDEX_FIELD(type, field, format) type field{};
  FLYER_INDEX_COLUMNS(FLYER_INDEX_FIELD)
#undef FLYER_INDEX_FIELD
};

/// The header line of index.csv (with its line break).
std::string index_csv_header();
/// index.csv: the header, then the rows in `order`.
std::string index_csv(std::vector<IndexRow> rows);
/// Reads an index.csv (or a shard's); InputError naming the file, row and column.
std::vector<IndexRow> read_index_csv(const std::filesystem::path& path);
/// The same from the text of one; `source` names it in messages.
std::vector<IndexRow> parse_index_csv(const std::string& text, const std::string& source);
/// index.md: a Markdown table with links to the files.
std::string index_markdown(const std::vector<IndexRow>& rows);

}  // namespace flyer
