// Text drawn with a real TrueType font through stb_truetype: glyphs baked into an atlas.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace flyer {

/// A font baked at one pixel height: an 8-bit coverage atlas and the quads of printable ASCII.
class FontAtlas {
 public:
  /// Bakes the TrueType file at `path` at `pixel_height`; throws InputError if unreadable.
  FontAtlas(const std::string& path, float pixel_height);

  /// One glyph quad: screen rectangle (pixels, y down) and atlas rectangle (0-1).
  struct Quad {
    float x0, y0, x1, y1;
    float s0, t0, s1, t1;
  };
  /// The quads of `text` starting with its baseline at (x, y); advances x.
  std::vector<Quad> layout(const std::string& text, float x, float y) const;
  /// Width in pixels of `text`.
  float width(const std::string& text) const;

  int atlas_size() const { return kAtlas; }
  const std::vector<unsigned char>& atlas() const { return atlas_; }
  float pixel_height() const { return height_; }
  /// Distance from the top of a line to its baseline (pixels).
  float ascent() const { return ascent_; }

 private:
  static constexpr int kAtlas = 1024;
  static constexpr int kFirst = 32, kCount = 95;
  std::vector<unsigned char> atlas_;
  std::vector<unsigned char> chars_;  // stbtt_bakedchar[kCount], opaque here
  float height_;
  float ascent_;
};

/// The font shipped in assets/fonts (DejaVu Sans).
std::string default_font_path();

}  // namespace flyer
