#include "export/npz_writer.h"

#include <cstring>
#include <stdexcept>

#include "core/hash.h"

namespace flyer {
namespace {

void put16(std::string& out, std::uint32_t v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>((v >> 8) & 0xff);
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

// The .npy header: magic, version 1.0, then the dictionary padded with spaces to a multiple of
// 64 bytes with its newline (numpy aligns the data that way).
std::string npy(const std::string& descr, const std::vector<std::size_t>& shape, const void* data,
                std::size_t bytes) {
  std::string dims;
  for (std::size_t d : shape) dims += std::to_string(d) + ",";
  if (shape.size() > 1) dims.pop_back();  // (3,) keeps its comma, (3, 4) has none at the end
  std::string dict =
      "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  const std::size_t prefix = 10;
  while ((prefix + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  if (dict.size() > 0xffff) throw std::runtime_error("npy: a header too long for version 1.0");
  std::string out = "\x93NUMPY\x01";
  out += '\0';
  put16(out, static_cast<std::uint32_t>(dict.size()));
  out += dict;
  out.append(static_cast<const char*>(data), bytes);
  return out;
}

}  // namespace

void NpzWriter::add(const std::string& name, const std::string& descr,
                    const std::vector<std::size_t>& shape, const void* data, std::size_t bytes) {
  std::size_t items = 1;
  for (std::size_t d : shape) items *= d;
  const std::size_t item = std::stoul(descr.substr(2));
  if (items * item != bytes) {
    throw std::runtime_error("npz: " + name + " has " + std::to_string(bytes) +
                             " bytes, its shape wants " + std::to_string(items * item));
  }
  entries_.push_back({name + ".npy", npy(descr, shape, data, bytes)});
}

std::string NpzWriter::bytes() const {
  // ZIP (APPNOTE 6.3): a local header and the data per entry, then the central directory and
  // its end record. Stored (method 0), no dates (1980-01-01), sizes below 4 GiB (no ZIP64).
  std::string out, central;
  for (const Entry& e : entries_) {
    if (e.data.size() >= 0xffffffffu || out.size() >= 0xffffffffu) {
      throw std::runtime_error("npz: over 4 GiB, which needs ZIP64");
    }
    const std::uint32_t crc = crc32(e.data);
    const auto size = static_cast<std::uint32_t>(e.data.size());
    const auto offset = static_cast<std::uint32_t>(out.size());
    auto common = [&](std::string& h) {
      put16(h, 20);                       // version needed: 2.0
      put16(h, 0);                        // flags
      put16(h, 0);                        // method: stored
      put16(h, 0);                        // time
      put16(h, (0 << 9) | (1 << 5) | 1);  // date: 1980-01-01
      put32(h, crc);
      put32(h, size);  // compressed
      put32(h, size);  // uncompressed
      put16(h, static_cast<std::uint32_t>(e.name.size()));
      put16(h, 0);  // extra field length
    };
    put32(out, 0x04034b50);
    common(out);
    out += e.name;
    out += e.data;
    put32(central, 0x02014b50);
    put16(central, 20);  // made by: 2.0, MS-DOS attributes
    common(central);
    put16(central, 0);  // comment length
    put16(central, 0);  // disk
    put16(central, 0);  // internal attributes
    put32(central, 0);  // external attributes
    put32(central, offset);
    central += e.name;
  }
  const auto directory_at = static_cast<std::uint32_t>(out.size());
  out += central;
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<std::uint32_t>(entries_.size()));
  put16(out, static_cast<std::uint32_t>(entries_.size()));
  put32(out, static_cast<std::uint32_t>(central.size()));
  put32(out, directory_at);
  put16(out, 0);  // comment length
  return out;
}

}  // namespace flyer
