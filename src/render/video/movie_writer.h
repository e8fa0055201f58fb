// Movies through libavcodec/libavformat: H.264 in MP4 or VP9 in WebM, the encoder flow of
// FFmpeg's mux.c (send and receive loop, flush, trailer, timestamp rescaling) in one owner
// type. GIFs have a writer of their own (gif_writer.h): they take RGBA, not yuv420p.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "render/video/image.h"

namespace flyer {

/// The movie containers `--out` chooses from its extension.
enum class MovieFormat { kMp4, kWebm, kGif };
/// The format of `path` by its extension (.mp4, .webm, .gif; any case); InputError naming the
/// option `option` for another.
MovieFormat movie_format(const std::filesystem::path& path, const std::string& option = "--out");

/// Checks a libx264 speed preset (ultrafast ... placebo, as x264 names them); InputError
/// naming `option` and the presets for another, so a typo is the user's error, not the encoder's.
void check_x264_preset(const std::string& preset, const std::string& option = "--preset");

/// Encoder settings.
struct MovieOptions {
  int fps = 30;
  int crf = 23;                      ///< Quality (lower is better): libx264 0-51, libvpx 0-63.
  std::string preset = "ultrafast";  ///< libx264 speed preset (docs/PERFORMANCE.md: the
                                     ///< fastest keeps up with the rasterizer on two cores).
  int threads = 0;                   ///< Encoder threads (0: libx264 decides).
};

/// Writes frames of one size to a movie file: H.264 (libx264) in MP4 with the index first
/// (+faststart), or VP9 (libvpx) in WebM; yuv420p, a constant frame rate (frame n at n / fps s)
/// and `tags` as the container's metadata. The file is written under a temporary name and
/// renamed by finish(); a writer destroyed before finish() leaves nothing.
class MovieWriter {
 public:
  /// `width` and `height` must be even (else InputError). Throws InputError when the file
  /// cannot be written (the user's path), std::runtime_error for internal failures (out of
  /// memory, a missing encoder, an encoder error).
  MovieWriter(const std::filesystem::path& path, int width, int height, const MovieOptions& options,
              const Provenance& tags = {});
  ~MovieWriter();
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  /// Encodes one frame (rgba_to_yuv420p converts the renderer's).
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

/// The metadata tags of a movie file (MP4, WebM), names in lower case; InputError when it
/// cannot be read as one.
Provenance read_movie_tags(const std::filesystem::path& path);

}  // namespace flyer
