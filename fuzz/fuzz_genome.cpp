// Genome JSON (SPEC section 3) as `flyer validate`, `info` and `simulate` read it: parsed,
// validated against its species, developed into a creature model; a valid genome written
// back reads back to the same text.
#include "fuzz/fuzz_reader.h"
#include "model/development.h"
#include "model/genome_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  return fuzz::check_reader(data, size, [](const std::string& text) {
    const Genome g = parse_genome(text, fuzz::kSource);
    const Species species = load_species(g.species);
    const CreatureModel m = develop(g, species);
    fuzz::require(m.viable || !m.problems.empty(), "a non-viable model names no problem");
    const std::string again = genome_to_text(g);
    fuzz::require(genome_to_text(parse_genome(again, fuzz::kSource)) == again,
                  "a written genome does not read back to the same text");
  });
}
