// NumPy's .npz: a ZIP archive (stored, no compression) of .npy arrays, as numpy.savez writes
// and numpy.load reads (NEP 1, format version 1.0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flyer {

/// Collects arrays, then gives the archive's bytes.
class NpzWriter {
 public:
  /// Adds `name`.npy: little-endian `descr` ("<f8", "<f4", "|u1"), C order, `shape` (every
  /// dimension, possibly 0), `data` the shape's product times the item size in bytes.
  void add(const std::string& name, const std::string& descr, const std::vector<std::size_t>& shape,
           const void* data, std::size_t bytes);
  template <typename T>
  void add(const std::string& name, const std::string& descr, const std::vector<std::size_t>& shape,
           const std::vector<T>& values) {
    add(name, descr, shape, values.data(), values.size() * sizeof(T));
  }
  /// The ZIP archive of every array added, in order.
  std::string bytes() const;

 private:
  struct Entry {
    std::string name;
    std::string data;  ///< The whole .npy file.
  };
  std::vector<Entry> entries_;
};

}  // namespace flyer
