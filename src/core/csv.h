// CSV as RFC 4180 has it: a field holding a comma, a quote or a line break is quoted, with
// its quotes doubled. Written for the tables that hold names and paths, read back by the
// tools that merge them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace flyer {

/// A field, quoted when it must be.
std::string csv_field(std::string_view text);

/// One record of a CSV text and the line it starts on (1 for the first).
struct CsvRecord {
  int line = 0;
  std::vector<std::string> fields;
};

/// The records of `text` (LF or CRLF line ends; quoted fields may span lines). Blank lines are
/// skipped. InputError naming `source` and the line for an unclosed quote or text after a
/// closing quote.
std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& source);

}  // namespace flyer
