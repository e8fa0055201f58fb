// The contract every fuzz target checks: a reader given any bytes returns or throws
// InputError whose message names the input (the user's file), and nothing else: no crash, no
// sanitizer report, no other exception (libFuzzer reports an escaping one as a crash).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace flyer::fuzz {

/// The name the targets give their input in messages.
inline const std::string kSource = "fuzz-input";

/// Runs `read(text)`; an InputError must name kSource.
template <typename Read>
int check_reader(const std::uint8_t* data, std::size_t size, Read&& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const InputError& e) {
    if (std::string(e.what()).find(kSource) == std::string::npos) {
      std::fprintf(stderr, "an InputError that does not name the input: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}

/// Aborts with `what` unless `ok`: a property of what a reader returned.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "property broken: %s\n", what);
    std::abort();
  }
}

}  // namespace flyer::fuzz
