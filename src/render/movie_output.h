// Where a movie's frames go: the movie file (MP4 or WebM through the yuv converter and encoder
// stages, GIF from RGBA) and/or a folder of PNG frames, every file tagged with its provenance
// and appearing only when complete. The rasterizer's loop takes frames from it and pushes them
// back; everything else runs on the writers' threads (render/frame_writers.h).
#pragma once

#include <filesystem>
#include <memory>

#include "core/interrupt.h"
#include "render/frame_queue.h"
#include "render/render_job.h"

namespace flyer {

class FrameWriters;
class GifWriter;
class MovieWriter;

class MovieOutput {
 public:
  /// `movie` (.mp4, .webm, .gif) and `frames_dir` (must not exist or be empty) may each be
  /// empty; the size, frame rate and encoder settings come from `o`.
  MovieOutput(const std::filesystem::path& movie, const std::filesystem::path& frames_dir,
              const RenderOptions& o, const Provenance& tags);
  ~MovieOutput();
  MovieOutput(const MovieOutput&) = delete;
  MovieOutput& operator=(const MovieOutput&) = delete;

  /// A frame buffer to draw into (a bounded pool: it waits while the writers are behind).
  std::shared_ptr<Image> frame() { return pool_.acquire(); }
  /// Whether the frames should be drawn bottom-up (GL's order: no copy for the encoder).
  bool bottom_up() const { return bottom_up_; }
  /// A writer failed: stop drawing, finish() reports it.
  bool failed() const;
  void push(const std::shared_ptr<Image>& frame);
  /// Waits for the writers, closes the files, moves them into place; adds any warning to
  /// `result` and rethrows the first error.
  void finish(RenderResult& result);

 private:
  std::filesystem::path movie_, frames_dir_, frames_tmp_;
  InterruptGuard frames_guard_;  ///< Ctrl-C removes the frames' temporary folder.
  bool keep_frames_ = false;
  bool bottom_up_ = true;
  FramePool pool_{4};
  std::unique_ptr<MovieWriter> writer_;
  std::unique_ptr<GifWriter> gif_;
  std::unique_ptr<FrameWriters> writers_;
};

}  // namespace flyer
