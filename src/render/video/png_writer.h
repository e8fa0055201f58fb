// PNG files through stb_image_write, written atomically.
#pragma once

#include <filesystem>
#include <string>

#include "render/video/image.h"

namespace flyer {

/// The PNG encoding of an image (rows top to bottom), as bytes.
std::string encode_png(const Image& image);
/// Writes `image` to `path` through a temporary file; throws InputError on failure.
void write_png(const std::filesystem::path& path, const Image& image);
/// Reads a PNG (for tests and comparisons) as RGBA; throws InputError if unreadable.
Image read_png(const std::filesystem::path& path);

}  // namespace flyer
