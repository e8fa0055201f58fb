// Reading fields of a parsed JSON document with messages that name the file and the field.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/range.h"

namespace flyer {

/// JSON value that keeps members in insertion (file) order, so written files read naturally.
using Json = nlohmann::ordered_json;

/// Parses JSON text; throws InputError "SOURCE: not valid JSON: ..." on a syntax error.
Json parse_json(const std::string& text, const std::string& source);

/// Collects problems found while reading fields of one document. Every problem is one line
/// "SOURCE: field PATH: what is wrong (expected ...)".
class FieldReader {
 public:
  explicit FieldReader(std::string source) : source_(std::move(source)) {}

  /// Records a problem about the field at `path`.
  void problem(const std::string& path, const std::string& what);
  /// Records a problem line that is already formatted (prefixed with its source and field).
  void add_line(const std::string& line) { problems_.push_back(line); }
  const std::vector<std::string>& problems() const { return problems_; }
  bool ok() const { return problems_.empty(); }
  /// Throws InputError with all problems, one per line, if there are any.
  void throw_if_problems() const;

  /// The member `key` of `obj` (an object), or nullptr after recording a problem.
  const Json* member(const Json& obj, const std::string& path, const std::string& key);
  /// An object member; nullptr (with a problem) if missing or not an object.
  const Json* object(const Json& obj, const std::string& path, const std::string& key);
  /// A finite number; nullopt (with a problem) if missing, not a number, NaN or infinite.
  std::optional<double> number(const Json& obj, const std::string& path, const std::string& key);
  /// A finite number inside `range`; out-of-range values are recorded with the allowed range.
  std::optional<double> number_in(const Json& obj, const std::string& path, const std::string& key,
                                  Range range);
  /// An integer (a JSON number with no fraction).
  std::optional<long long> integer(const Json& obj, const std::string& path,
                                   const std::string& key);
  /// A string.
  std::optional<std::string> string(const Json& obj, const std::string& path,
                                    const std::string& key);
  /// A [lo, hi] pair with lo <= hi.
  std::optional<Range> range(const Json& obj, const std::string& path, const std::string& key);
  /// One of the names of an enum's table (core/enum_names.h); nullopt (with a problem naming
  /// the choices) otherwise.
  template <typename E, std::size_t N>
  std::optional<E> choice(const Json& obj, const std::string& path, const std::string& key,
                          const EnumName<E> (&table)[N]) {
    const auto text = string(obj, path, key);
    if (!text) return std::nullopt;
    for (const auto& e : table) {
      if (*text == e.name) return e.value;
    }
    problem(path.empty() ? key : path + "." + key,
            "\"" + *text + "\" is not " + enum_choices(table));
    return std::nullopt;
  }
  /// The header of a document of ours: "format" must be `format` and "version" `version`.
  /// Records problems otherwise (check ok() before reading a foreign file's other fields).
  void expect_format(const Json& doc, const std::string& format, int version);
  /// Records a problem for every member of `obj` whose name is not in `known`.
  void reject_unknown(const Json& obj, const std::string& path,
                      const std::vector<std::string>& known);

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<std::string> problems_;
};

/// "a.b" or "b" when `path` is empty.
std::string join_path(const std::string& path, const std::string& key);

/// Formats a double for messages (shortest form that reads back as the same value).
std::string format_number(double x);

}  // namespace flyer
