// The one exception type for problems a user can fix (bad files, bad options).
#pragma once

#include <stdexcept>
#include <string>

namespace flyer {

/// A problem with user input: the message names the file, the field and what was expected.
/// The command-line program prints it on one line and exits with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace flyer
