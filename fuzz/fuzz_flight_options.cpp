// The values of the flight options that are parsed by hand: --impulse KIND:T:DUR:X,Y,Z,
// --wind X,Y,Z (the first byte picks the parser).
#include "fuzz/fuzz_reader.h"
#include "model/sim_options.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  if (size == 0) return 0;
  const bool impulse = data[0] & 1;
  return fuzz::check_reader(data + 1, size - 1, [impulse](const std::string& text) {
    try {
      if (impulse) {
        parse_impulse(text);
      } else {
        parse_vec3(text, fuzz::kSource);
      }
    } catch (const InputError& e) {
      // These messages name the option (--impulse, or the `what` given), not a file.
      throw InputError(fuzz::kSource + ": " + e.what());
    }
  });
}
