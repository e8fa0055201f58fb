// A run's checkpoint.json, as `evolve --resume`, `best`, `table` and `figures` read it.
#include "evolve/checkpoint.h"
#include "fuzz/fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  return fuzz::check_reader(data, size, [](const std::string& text) {
    const EvolutionState s = checkpoint_from_json(parse_json(text, fuzz::kSource), fuzz::kSource);
    fuzz::require(static_cast<int>(s.cells.size()) == s.config.population(),
                  "a checkpoint read with a population that does not fill its grid");
  });
}
