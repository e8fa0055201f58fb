// Flight recordings (.rec), as `render`, `export`, `strouhal` and `disturb` read them: decoded
// with every check; a decoded recording encodes and decodes to the same bytes.
#include "fuzz/fuzz_reader.h"
#include "recording/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  return fuzz::check_reader(data, size, [](const std::string& bytes) {
    const FlightRecording r = decode_recording(bytes, fuzz::kSource);
    const std::string again = encode_recording(r);
    fuzz::require(encode_recording(decode_recording(again, fuzz::kSource)) == again,
                  "an encoded recording does not decode to the same bytes");
  });
}
