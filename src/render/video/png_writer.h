// PNG files through stb_image_write, written atomically.
#pragma once

#include <filesystem>
#include <string>

#include "render/video/image.h"

namespace flyer {

/// The PNG encoding of an image (rows top to bottom), as bytes, with `tags` as tEXt chunks
/// (keywords of 1-79 Latin-1 characters, as the PNG specification asks).
std::string encode_png(const Image& image, const Provenance& tags = {});
/// Writes `image` to `path` through a temporary file; throws InputError on failure.
void write_png(const std::filesystem::path& path, const Image& image, const Provenance& tags = {});
/// The tEXt chunks of a PNG file; InputError when it is not a PNG.
Provenance read_png_tags(const std::filesystem::path& path);
/// The same from a PNG's bytes; `name` names it in errors.
Provenance parse_png_tags(const std::string& bytes, const std::string& name);
/// Reads a PNG (for tests and comparisons) as RGBA; throws InputError if unreadable.
Image read_png(const std::filesystem::path& path);

}  // namespace flyer
