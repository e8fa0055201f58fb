// The option parsers of every subcommand: the first byte picks the command, the rest is its
// argv split at NUL bytes, parsed with the command's own table (apps/flyer/commands.h) as
// `flyer CMD ...` would parse it. Bad options are InputError (cxxopts' own parse errors
// become one too); --help prints and throws HelpShown.
#include <cstdio>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "fuzz/fuzz_reader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // --help and the deprecation notes would fill the fuzzer's log.
  if (std::freopen("/dev/null", "w", stdout) == nullptr) return 1;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  const auto& commands = cli::commands();
  if (size == 0) return 0;
  const cli::Command& command = commands[data[0] % commands.size()];
  std::vector<std::string> words = {command.name};
  std::string word;
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == 0) {
      words.push_back(word);
      word.clear();
    } else {
      word += static_cast<char>(data[i]);
    }
  }
  if (size > 1) words.push_back(word);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  try {
    const cli::Args args = command.options().parse(static_cast<int>(words.size()), argv.data());
    (void)args;
  } catch (const InputError& e) {
    fuzz::require(e.what()[0] != '\0', "an empty message");
  } catch (const cli::HelpShown&) {
  }
  return 0;
}
