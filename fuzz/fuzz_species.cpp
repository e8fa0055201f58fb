// Species files (`--species path/to/x.json`): parsed and validated; a species written back
// reads back to the same text.
#include "fuzz/fuzz_reader.h"
#include "model/species.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  return fuzz::check_reader(data, size, [](const std::string& text) {
    const Species s = parse_species(text, fuzz::kSource);
    const std::string again = species_to_text(s);
    fuzz::require(species_to_text(parse_species(again, fuzz::kSource)) == again,
                  "a written species does not read back to the same text");
  });
}
