// H.264 in MP4 through libavcodec/libavformat: the encoder flow of FFmpeg's mux.c (send and
// receive loop, flush, trailer, timestamp rescaling) in one owner type.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "render/video/image.h"

namespace flyer {

/// Encoder settings.
struct Mp4Options {
  int fps = 30;
  int crf = 23;                      ///< libx264 quality (lower is better, 18-23 typical).
  std::string preset = "ultrafast";  ///< libx264 speed preset (docs/PERFORMANCE.md: the
                                     ///< fastest keeps up with the rasterizer on two cores).
  int threads = 0;                   ///< Encoder threads (0: libx264 decides).
};

/// Converts RGBA frames to yuv420p (BT.601, limited range) with swscale. One per thread: a
/// movie converts on its own thread, beside the rasterizer and the encoder.
class YuvConverter {
 public:
  YuvConverter(int width, int height);
  ~YuvConverter();
  YuvConverter(const YuvConverter&) = delete;
  YuvConverter& operator=(const YuvConverter&) = delete;
  void convert(const Image& rgba, YuvImage& out);

 private:
  int width_, height_;
  void* sws_;
};

/// Writes frames of one size to an MP4 file: H.264 (libx264), yuv420p, a constant frame rate
/// (frame n at n / fps s) and the index first (+faststart). The file is written under a
/// temporary name and renamed by finish(); a writer destroyed before finish() leaves nothing.
class Mp4Writer {
 public:
  /// `width` and `height` must be even (else InputError). Throws InputError when the file
  /// cannot be written (the user's path), std::runtime_error for internal failures (out of
  /// memory, a missing encoder, an encoder error).
  Mp4Writer(const std::filesystem::path& path, int width, int height, const Mp4Options& options);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  /// Encodes one frame already converted by a YuvConverter.
  void add(const YuvImage& frame);
  /// Flushes the encoder, writes the trailer and moves the file into place.
  void finish();

  long long frames() const { return frames_; }

 private:
  struct Av;
  void drain();
  void send();

  PendingFile file_;
  int width_, height_;
  long long frames_ = 0;
  bool finished_ = false;
  std::unique_ptr<Av> av_;
};

}  // namespace flyer
