// Animated GIFs for slides and READMEs: one palette for the whole movie (median cut over every
// frame's colours), so colours do not flicker from frame to frame.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/atomic_file.h"
#include "render/video/image.h"

namespace flyer {

/// Takes RGBA frames, keeps them (as 15-bit colour, in a temporary file) and a histogram of
/// their colours; finish() chooses the 256-colour palette and encodes every frame with libav's
/// GIF encoder and muxer (looping forever, frame n at n / fps s), adds `tags` as a comment
/// extension ("key=value" lines, the GIF's only text block), then renames the file into place.
/// A writer destroyed before finish() leaves nothing.
class GifWriter {
 public:
  GifWriter(const std::filesystem::path& path, int width, int height, int fps,
            const Provenance& tags = {});
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void add(const Image& frame);
  /// Encodes and writes the file; returns its size in bytes.
  std::uintmax_t finish();

  long long frames() const { return frames_; }

 private:
  PendingFile file_;
  int width_, height_, fps_;
  Provenance tags_;
  long long frames_ = 0;
  std::FILE* store_ = nullptr;            ///< The frames, 2 bytes a pixel.
  std::vector<std::uint32_t> histogram_;  ///< Pixels of each 15-bit colour.
  std::vector<std::uint16_t> row_;
};

/// The palette of `histogram` (counts of the 32768 15-bit colours r5 g5 b5): at most 256
/// colours (8 bits per channel) by median cut, and for each 15-bit colour its nearest entry.
struct GifPalette {
  std::vector<std::uint8_t> rgb;      ///< 3 per entry.
  std::vector<std::uint8_t> nearest;  ///< 32768 entries.
};
GifPalette median_cut_palette(const std::vector<std::uint32_t>& histogram);

/// The tags of a GIF's comment extensions ("key=value" lines; empty when it has none).
/// InputError when the file cannot be read or is not a well-formed GIF.
Provenance read_gif_tags(const std::filesystem::path& path);
/// The same from a GIF's bytes; `name` names it in errors.
Provenance parse_gif_tags(const std::string& bytes, const std::string& name);

}  // namespace flyer
