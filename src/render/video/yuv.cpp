#include "render/video/yuv.h"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace flyer {

void rgba_to_yuv420p(const Image& img, YuvImage& out) {
  const int w = img.width, h = img.height;
  if (w % 2 != 0 || h % 2 != 0 || img.rgba.size() != static_cast<std::size_t>(w) * h * 4) {
    throw std::runtime_error("yuv420p wants an even RGBA image, not " + std::to_string(w) + "x" +
                             std::to_string(h));
  }
  out.width = w;
  out.height = h;
  out.y.resize(static_cast<std::size_t>(w) * h);
  out.u.resize(static_cast<std::size_t>(w / 2) * (h / 2));
  out.v.resize(out.u.size());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int j = 0; j < h; j += 2) {
    // Output rows j and j + 1, top to bottom, from wherever they lie in the image.
    const int a = img.bottom_up ? h - 1 - j : j, b = img.bottom_up ? h - 2 - j : j + 1;
    const std::uint8_t* p0 = img.rgba.data() + a * row;
    const std::uint8_t* p1 = img.rgba.data() + b * row;
    std::uint8_t* y0 = out.y.data() + static_cast<std::size_t>(j) * w;
    std::uint8_t* y1 = y0 + w;
    // Integer BT.601 with 8 fractional bits, rounded (the usual fixed-point form).
    for (int i = 0; i < w; ++i) {
      const std::uint8_t* p = p0 + 4 * i;
      const std::uint8_t* q = p1 + 4 * i;
      y0[i] = static_cast<std::uint8_t>(((66 * p[0] + 129 * p[1] + 25 * p[2] + 128) >> 8) + 16);
      y1[i] = static_cast<std::uint8_t>(((66 * q[0] + 129 * q[1] + 25 * q[2] + 128) >> 8) + 16);
    }
    std::uint8_t* u = out.u.data() + static_cast<std::size_t>(j / 2) * (w / 2);
    std::uint8_t* v = out.v.data() + static_cast<std::size_t>(j / 2) * (w / 2);
    for (int i = 0; i < w / 2; ++i) {
      const std::uint8_t* p = p0 + 8 * i;
      const std::uint8_t* q = p1 + 8 * i;
      const int r = p[0] + p[4] + q[0] + q[4];  // sums of four: two more bits in the shift
      const int g = p[1] + p[5] + q[1] + q[5];
      const int bl = p[2] + p[6] + q[2] + q[6];
      u[i] = static_cast<std::uint8_t>(((-38 * r - 74 * g + 112 * bl + 512) >> 10) + 128);
      v[i] = static_cast<std::uint8_t>(((112 * r - 94 * g - 18 * bl + 512) >> 10) + 128);
    }
  }
}

}  // namespace flyer
