#include "image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace flyer::test {

ImageComparison compare_images(const Image& a, const Image& b) {
  ImageComparison d;
  d.same_size = a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
                !a.rgba.empty();
  if (!d.same_size) return d;
  d.diff = a;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const int e = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
    d.max_channel = std::max(d.max_channel, e);
    sum += e;
    d.diff.rgba[i] = (i % 4 == 3) ? 255 : static_cast<std::uint8_t>(std::min(255, 8 * e));
  }
  d.mean_channel = sum / a.rgba.size();
  return d;
}

std::string ImageComparison::describe() const {
  if (!same_size) return "the images differ in size";
  char buf[96];
  std::snprintf(buf, sizeof buf, "max difference %d, mean %.4f", max_channel, mean_channel);
  return buf;
}

}  // namespace flyer::test
