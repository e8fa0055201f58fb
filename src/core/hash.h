// 64-bit FNV-1a, the checksum of recordings and the fingerprint of determinism tests; CRC-32,
// the checksum PNG chunks and ZIP (NPZ) entries carry.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace flyer {

/// Incremental FNV-1a (64 bit). Any change of a single byte changes the result, because each
/// step (xor, then multiply by an odd prime) is a bijection of the running state.
class Fnv1a {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      state_ = (state_ ^ bytes[i]) * 0x100000001b3ULL;
    }
  }
  void add(std::string_view text) { add(text.data(), text.size()); }
  std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

/// FNV-1a of a whole buffer.
inline std::uint64_t fnv1a(const void* data, std::size_t size) {
  Fnv1a h;
  h.add(data, size);
  return h.value();
}

/// FNV-1a of a string.
inline std::uint64_t fnv1a(std::string_view text) {
  return fnv1a(text.data(), text.size());
}

/// CRC-32 (ISO 3309, as zlib's crc32) of a buffer.
inline std::uint32_t crc32(std::string_view bytes) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

}  // namespace flyer
