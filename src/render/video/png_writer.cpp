#include "render/video/png_writer.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <array>
#include <cstdint>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"

namespace flyer {
namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
}

std::uint32_t get32(const std::string& in, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(in[at + k]);
  return v;
}

constexpr std::size_t kSignature = 8;

}  // namespace

std::string encode_png(const Image& image, const Provenance& tags) {
  std::string out;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    throw InputError("cannot encode a PNG image");
  }
  if (tags.empty()) return out;
  // tEXt chunks right after IHDR (8-byte signature, then IHDR: 4 + 4 + 13 + 4 bytes).
  std::string chunks;
  for (const auto& [key, value] : tags) {
    const std::string body = "tEXt" + key + std::string(1, '\0') + value;
    put32(chunks, static_cast<std::uint32_t>(body.size() - 4));
    chunks += body;
    put32(chunks, crc32(body));
  }
  out.insert(kSignature + 25, chunks);
  return out;
}

void write_png(const std::filesystem::path& path, const Image& image, const Provenance& tags) {
  write_file_atomically(path, encode_png(image, tags));
}

Provenance read_png_tags(const std::filesystem::path& path) {
  return parse_png_tags(read_file(path), path.string());
}

Provenance parse_png_tags(const std::string& bytes, const std::string& name) {
  if (bytes.size() < kSignature || bytes.compare(0, kSignature, "\x89PNG\r\n\x1a\n") != 0) {
    throw InputError(name + ": not a PNG image");
  }
  Provenance tags;
  for (std::size_t at = kSignature; at + 12 <= bytes.size();) {
    const std::uint32_t n = get32(bytes, at);
    if (n > bytes.size() - at - 12) throw InputError(name + ": a truncated PNG chunk");
    const std::string type = bytes.substr(at + 4, 4);
    if (type == "tEXt") {
      const std::string body = bytes.substr(at + 8, n);
      const auto zero = body.find('\0');
      if (zero != std::string::npos) tags[body.substr(0, zero)] = body.substr(zero + 1);
    }
    if (type == "IEND") break;
    at += 12 + n;
  }
  return tags;
}

Image read_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (data == nullptr) throw InputError(path.string() + ": not a PNG image");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace flyer
