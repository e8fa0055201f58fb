// RGBA to yuv420p for the encoders: BT.601 coefficients, limited range (16-235 luma), each
// chroma sample the mean of its 2x2 block (centre siting). Our own loop instead of swscale:
// 0.9 ms a 720p frame against swscale's 3.3 ms (docs/PERFORMANCE.md), the same luma to one
// level on smooth images, and exact per pixel on thin lines.
#pragma once

#include "render/video/image.h"

namespace flyer {

/// Converts `rgba` (even width and height) into `out`, resizing its planes.
void rgba_to_yuv420p(const Image& rgba, YuvImage& out);

}  // namespace flyer
