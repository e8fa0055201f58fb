// H.264 in MP4 through libavcodec/libavformat: the encoder flow of FFmpeg's mux.c (send and
// receive loop, flush, trailer, timestamp rescaling) in one owner type.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "atomic_file.h"
#include "renderer.h"

namespace flyer {

/// Encoder settings.
struct Mp4Options {
  int fps = 30;
  int crf = 20;                     ///< libx264 quality (lower is better, 18-23 typical).
  std::string preset = "veryfast";  ///< libx264 speed preset.
  int threads = 0;                  ///< Encoder threads (0: libx264 decides).
};

/// Writes frames of one size to an MP4 file: H.264 (libx264), yuv420p, a constant frame rate
/// (frame n at n / fps s) and the index first (+faststart). The file is written under a
/// temporary name and renamed by finish(); a writer destroyed before finish() leaves nothing.
class Mp4Writer {
 public:
  /// `width` and `height` must be even. Throws InputError when the file cannot be opened or
  /// the encoder is missing.
  Mp4Writer(const std::filesystem::path& path, int width, int height, const Mp4Options& options);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  /// Encodes one frame (RGBA, the writer's size; either row order).
  void add(const Image& frame);
  /// Flushes the encoder, writes the trailer and moves the file into place.
  void finish();

  long long frames() const { return frames_; }

 private:
  struct Av;
  void drain(bool flush);
  void send();

  PendingFile file_;
  int width_, height_;
  long long frames_ = 0;
  bool finished_ = false;
  std::unique_ptr<Av> av_;
};

}  // namespace flyer
