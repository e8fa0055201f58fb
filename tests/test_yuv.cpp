// RGBA to yuv420p: the BT.601 limited-range values of known colours, the row order of GL's
// bottom-up images and the 2x2 chroma means.
#include <gtest/gtest.h>

#include "render/video/yuv.h"

namespace flyer {
namespace {

Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image img;
  img.width = w;
  img.height = h;
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
  return img;
}

TEST(Yuv, KnownColoursGiveTheirBt601LimitedRangeValues) {
  struct Case {
    std::uint8_t r, g, b, y, u, v;
  };
  // Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B) / 255, Cb and Cr 128 +- 112 at the extremes.
  for (const Case c : {Case{0, 0, 0, 16, 128, 128}, Case{255, 255, 255, 235, 128, 128},
                       Case{255, 0, 0, 82, 90, 240}, Case{0, 255, 0, 145, 54, 34},
                       Case{0, 0, 255, 41, 240, 110}}) {
    YuvImage out;
    rgba_to_yuv420p(solid(4, 2, c.r, c.g, c.b), out);
    ASSERT_EQ(out.y.size(), 8u);
    ASSERT_EQ(out.u.size(), 2u);
    for (auto y : out.y) EXPECT_NEAR(y, c.y, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    for (auto u : out.u) EXPECT_NEAR(u, c.u, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    for (auto v : out.v) EXPECT_NEAR(v, c.v, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
  }
}

TEST(Yuv, BottomUpImagesComeOutTopToBottom) {
  Image top = solid(2, 4, 0, 0, 0);
  for (int i = 0; i < 8; i += 1) top.rgba[i] = 255;  // row 0 (the top) white: 2 pixels
  for (int i = 0; i < 2 * 4; ++i) top.rgba[4 * i + 3] = 255;
  Image up = top;  // the same picture stored bottom row first
  up.bottom_up = true;
  for (int row = 0; row < 4; ++row) {
    std::copy_n(top.rgba.begin() + row * 8, 8, up.rgba.begin() + (3 - row) * 8);
  }
  YuvImage a, b;
  rgba_to_yuv420p(top, a);
  rgba_to_yuv420p(up, b);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.y[0], 235);  // the top row is the white one
  EXPECT_EQ(a.y[7], 16);
}

TEST(Yuv, ChromaIsTheMeanOfItsTwoByTwoBlock) {
  // Left block: one red pixel of four; right block: four red. Cr rises by a quarter of
  // red's excursion on the left.
  Image img = solid(4, 2, 0, 0, 0);
  auto paint = [&](int x, int y) { img.rgba[4 * (y * 4 + x)] = 255; };
  paint(0, 0);
  for (int x : {2, 3})
    for (int y : {0, 1}) paint(x, y);
  YuvImage out;
  rgba_to_yuv420p(img, out);
  EXPECT_NEAR(out.v[1], 240, 1);
  EXPECT_NEAR(out.v[0], 128 + (240 - 128) / 4, 1);
  EXPECT_EQ(out.y[0], 82);  // luma stays per pixel
  EXPECT_EQ(out.y[1], 16);
}

TEST(Yuv, OddSizesAreRefused) {
  YuvImage out;
  EXPECT_THROW(rgba_to_yuv420p(solid(3, 2, 0, 0, 0), out), std::runtime_error);
}

}  // namespace
}  // namespace flyer
