// The command lines of the reference: a researcher's session from the repository root, each
// command's examples in the order they run (an example may read what an earlier one wrote).
#pragma once

#include <string>
#include <vector>

namespace flyer::cli {

/// One example: the command line and what it does.
struct Example {
  const char* line;
  const char* what;
};

/// The examples of `command`, for its --help and docs/COMMANDS.md (`cli.test_help` checks that
/// each names only options of the command).
std::vector<Example> examples_of(const std::string& command);

/// The examples as --help prints them after the options; empty when there are none.
std::string examples_help(const std::string& command);

/// The examples as a Markdown section; empty when there are none.
std::string examples_markdown(const std::string& command);

}  // namespace flyer::cli
