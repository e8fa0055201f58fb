#include "core/json_fields.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace flyer {

Json parse_json(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] "; keep what follows.
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw InputError(source + ": not valid JSON: " + what);
  }
}

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string format_number(double x) {
  // nlohmann writes doubles in shortest round-trip form, with C's exponent ("1e-09"): the
  // exponent is written as a person writes it ("1e-9", "1e5").
  std::string text = Json(x).dump();
  const std::size_t e = text.find_first_of("eE");
  if (e == std::string::npos) {
    if (text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0)
      text.resize(text.size() - 2);
    return text;
  }
  std::string exponent = text.substr(e + 1);
  const bool negative = !exponent.empty() && exponent[0] == '-';
  if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return text.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

void FieldReader::problem(const std::string& path, const std::string& what) {
  problems_.push_back(source_ + ": field " + path + ": " + what);
}

void FieldReader::expect_format(const Json& doc, const std::string& format, int version) {
  const auto f = string(doc, "", "format");
  if (f && *f != format) problem("format", "\"" + *f + "\" is not \"" + format + "\"");
  const auto v = integer(doc, "", "version");
  if (v && *v != version) {
    problem("version",
            std::to_string(*v) + " is not supported (expected " + std::to_string(version) + ")");
  }
}

void FieldReader::throw_if_problems() const {
  if (problems_.empty()) return;
  std::string all;
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    if (i) all += "\n";
    all += problems_[i];
  }
  throw InputError(all);
}

const Json* FieldReader::member(const Json& obj, const std::string& path, const std::string& key) {
  const std::string full = join_path(path, key);
  if (!obj.is_object()) {
    problem(path.empty() ? "(top level)" : path, "expected an object");
    return nullptr;
  }
  const auto it = obj.find(key);
  if (it == obj.end()) {
    problem(full, "missing (required)");
    return nullptr;
  }
  return &*it;
}

const Json* FieldReader::object(const Json& obj, const std::string& path, const std::string& key) {
  const Json* v = member(obj, path, key);
  if (v == nullptr) return nullptr;
  if (!v->is_object()) {
    problem(join_path(path, key), "expected an object, got " + v->dump());
    return nullptr;
  }
  return v;
}

std::optional<double> FieldReader::number(const Json& obj, const std::string& path,
                                          const std::string& key) {
  const Json* v = member(obj, path, key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_number()) {
    problem(join_path(path, key), "expected a number, got " + v->dump());
    return std::nullopt;
  }
  const double x = v->get<double>();
  if (!std::isfinite(x)) {
    problem(join_path(path, key), "expected a finite number, got " + format_number(x));
    return std::nullopt;
  }
  return x;
}

std::optional<double> FieldReader::number_in(const Json& obj, const std::string& path,
                                             const std::string& key, Range range) {
  const auto x = number(obj, path, key);
  if (!x) return std::nullopt;
  if (!range.contains(*x)) {
    problem(join_path(path, key), format_number(*x) + " is out of range [" +
                                      format_number(range.lo) + ", " + format_number(range.hi) +
                                      "]");
    return std::nullopt;
  }
  return x;
}

std::optional<long long> FieldReader::integer(const Json& obj, const std::string& path,
                                              const std::string& key) {
  const Json* v = member(obj, path, key);
  if (v == nullptr) return std::nullopt;
  if (v->is_number_integer()) return v->get<long long>();
  if (v->is_number_float()) {
    const double x = v->get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) {
      return static_cast<long long>(x);
    }
  }
  problem(join_path(path, key), "expected an integer, got " + v->dump());
  return std::nullopt;
}

std::optional<std::string> FieldReader::string(const Json& obj, const std::string& path,
                                               const std::string& key) {
  const Json* v = member(obj, path, key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_string()) {
    problem(join_path(path, key), "expected a string, got " + v->dump());
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::optional<Range> FieldReader::range(const Json& obj, const std::string& path,
                                        const std::string& key) {
  const Json* v = member(obj, path, key);
  if (v == nullptr) return std::nullopt;
  const std::string full = join_path(path, key);
  if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number()) {
    problem(full, "expected [lo, hi], got " + v->dump());
    return std::nullopt;
  }
  const Range r{(*v)[0].get<double>(), (*v)[1].get<double>()};
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo > r.hi) {
    problem(full, "expected finite lo <= hi, got " + v->dump());
    return std::nullopt;
  }
  return r;
}

void FieldReader::reject_unknown(const Json& obj, const std::string& path,
                                 const std::vector<std::string>& known) {
  if (!obj.is_object()) return;
  for (const auto& [key, value] : obj.items()) {
    bool found = false;
    for (const auto& k : known) found = found || k == key;
    if (!found) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      problem(join_path(path, key), "unknown field (expected one of: " + list + ")");
    }
  }
}

}  // namespace flyer
