// Text for people: durations in progress lines.
#pragma once

#include <string>

namespace flyer {

/// "1h02m", "3m05s", "12s" ("?" for a negative or non-finite time).
std::string format_duration(double seconds);

}  // namespace flyer
