#include "render/font.h"

#include <stb/stb_truetype.h>

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/species.h"

namespace flyer {

std::string default_font_path() {
  return (asset_dir() / "fonts" / "DejaVuSans.ttf").string();
}

FontAtlas::FontAtlas(const std::string& path, float pixel_height)
    : atlas_(kAtlas * kAtlas), chars_(sizeof(stbtt_bakedchar) * kCount), height_(pixel_height) {
  const std::string ttf = read_file(path);
  auto* data = reinterpret_cast<const unsigned char*>(ttf.data());
  stbtt_fontinfo info;
  if (!stbtt_InitFont(&info, data, stbtt_GetFontOffsetForIndex(data, 0))) {
    throw InputError(path + ": not a TrueType font");
  }
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  ascent_ = ascent * stbtt_ScaleForPixelHeight(&info, pixel_height);
  const int rows =
      stbtt_BakeFontBitmap(data, 0, pixel_height, atlas_.data(), kAtlas, kAtlas, kFirst, kCount,
                           reinterpret_cast<stbtt_bakedchar*>(chars_.data()));
  if (rows <= 0) throw InputError(path + ": the glyphs do not fit the atlas at this size");
}

std::vector<FontAtlas::Quad> FontAtlas::layout(const std::string& text, float x, float y) const {
  std::vector<Quad> out;
  const auto* chars = reinterpret_cast<const stbtt_bakedchar*>(chars_.data());
  for (unsigned char c : text) {
    if (c < kFirst || c >= kFirst + kCount) c = '?';
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(chars, kAtlas, kAtlas, c - kFirst, &x, &y, &q, 1);
    out.push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
  }
  return out;
}

float FontAtlas::width(const std::string& text) const {
  float x = 0, y = 0;
  const auto* chars = reinterpret_cast<const stbtt_bakedchar*>(chars_.data());
  for (unsigned char c : text) {
    if (c < kFirst || c >= kFirst + kCount) c = '?';
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(chars, kAtlas, kAtlas, c - kFirst, &x, &y, &q, 1);
  }
  return x;
}

}  // namespace flyer
