// Images as the writers take them: RGBA straight from the renderer, or yuv420p for the encoder.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flyer {

/// An RGBA image, rows top to bottom unless `bottom_up` (GL's order, kept for the encoder
/// to save a copy).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  bool bottom_up = false;
};

/// A frame in yuv420p (planes top to bottom): what the H.264 encoder takes.
struct YuvImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> y, u, v;  ///< width x height, and half that each way
};

/// Text tags of a movie or PNG (the creature, the genome's hash, the flyer version, the render
/// options): MP4/WebM metadata, PNG tEXt chunks.
using Provenance = std::map<std::string, std::string>;

}  // namespace flyer
