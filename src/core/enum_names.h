// One name table per enum: the names files and options use, written once, read both ways.
//
//   constexpr EnumName<CameraMode> kCameraModes[] = {{CameraMode::kChase, "chase"}, ...};
//   enum_name(kCameraModes, m);                        // "chase"
//   enum_from_name(kCameraModes, "--camera", text);    // or InputError naming the choices
#pragma once

#include <cstddef>
#include <string>

#include "core/error.h"

namespace flyer {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `value` ("?" if the table lacks it, which a test of each table rules out).
template <typename E, std::size_t N>
const char* enum_name(const EnumName<E> (&table)[N], E value) {
  for (const auto& e : table) {
    if (e.value == value) return e.name;
  }
  return "?";
}

/// "a, b or c": the names of a table, for messages.
template <typename E, std::size_t N>
std::string enum_choices(const EnumName<E> (&table)[N]) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    s += i == 0 ? "" : i + 1 == N ? " or " : ", ";
    s += table[i].name;
  }
  return s;
}

/// The value named `text`; InputError "WHAT: "text" is not a, b or c" otherwise.
template <typename E, std::size_t N>
E enum_from_name(const EnumName<E> (&table)[N], const std::string& what, const std::string& text) {
  for (const auto& e : table) {
    if (text == e.name) return e.value;
  }
  throw InputError((what.empty() ? "" : what + ": ") + "\"" + text + "\" is not " +
                   enum_choices(table));
}

}  // namespace flyer
