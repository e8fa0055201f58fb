#include "core/csv.h"

#include "core/error.h"

namespace flyer {

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& source) {
  std::vector<CsvRecord> records;
  CsvRecord record{1, {std::string()}};
  int line = 1;
  bool quoted = false, closed_quote = false;
  auto end_record = [&] {
    const bool blank = record.fields.size() == 1 && record.fields[0].empty() && !closed_quote;
    if (!blank) records.push_back(std::move(record));
    record = CsvRecord{line, {std::string()}};
    closed_quote = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        record.fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
        closed_quote = true;
      } else {
        if (c == '\n') ++line;
        record.fields.back() += c;
      }
      continue;
    }
    if (c == ',') {
      record.fields.emplace_back();
      closed_quote = false;
    } else if (c == '\n' || (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      if (c == '\r') ++i;
      ++line;
      end_record();
    } else if (closed_quote) {
      throw InputError(source + ": line " + std::to_string(line) +
                       ": text after the closing quote of a field");
    } else if (c == '"' && record.fields.back().empty()) {
      quoted = true;
    } else {
      record.fields.back() += c;
    }
  }
  if (quoted) {
    throw InputError(source + ": line " + std::to_string(record.line) +
                     ": a quoted field is not closed");
  }
  end_record();
  return records;
}

}  // namespace flyer
