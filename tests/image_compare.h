// Golden-image comparison as Magnum's CompareImage does it: the largest and the mean
// per-channel difference, each against a threshold. One helper and one set of thresholds for
// every image test, so a test of the thresholds tests the ones in use.
#pragma once

#include <string>

#include "render/video/image.h"

namespace flyer::test {

struct ImageTolerance {
  int max_channel = 0;      ///< Largest |a - b| of one channel of one pixel (0-255).
  double mean_channel = 0;  ///< Mean |a - b| over all channels of all pixels.
};

/// The thresholds of the golden images: llvmpipe's rounding moves edges by a pixel between
/// Mesa builds (differences up to ~50 on a few edge pixels), a wrong picture moves the mean.
inline constexpr ImageTolerance kGoldenTolerance{64, 0.5};

struct ImageComparison {
  bool same_size = false;
  int max_channel = 0;
  double mean_channel = 0.0;
  Image diff;  ///< |a - b| amplified 8x, opaque, for inspection.
  bool within(const ImageTolerance& t) const {
    return same_size && max_channel <= t.max_channel && mean_channel <= t.mean_channel;
  }
  std::string describe() const;
};

ImageComparison compare_images(const Image& actual, const Image& expected);

}  // namespace flyer::test
