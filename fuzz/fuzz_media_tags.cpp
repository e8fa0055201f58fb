// The provenance tags of a PNG or GIF, as `flyer info FILE` reads them: any bytes give tags or
// an InputError naming the file, under both readers.
#include "fuzz/fuzz_reader.h"
#include "render/video/gif_writer.h"
#include "render/video/png_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  fuzz::check_reader(data, size,
                     [](const std::string& bytes) { parse_png_tags(bytes, fuzz::kSource); });
  return fuzz::check_reader(data, size,
                            [](const std::string& bytes) { parse_gif_tags(bytes, fuzz::kSource); });
}
