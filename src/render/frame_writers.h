// The writer stages of a movie, beside the rasterizer: one thread converts RGBA frames to
// yuv420p for the encoder, one encodes, one writes PNG frames. The first error of any stage
// stops them all and comes back to the rasterizer's thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "render/frame_queue.h"
#include "render/video/image.h"

namespace flyer {

/// The first exception of several threads, kept for the one that waits on them. Writers call
/// set(); the producer polls failed() and, after joining them, calls rethrow().
class FirstError {
 public:
  void set(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(e);
    failed_.store(true, std::memory_order_release);
  }
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  void rethrow() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

/// The stages between the rasterizer and the files. `encode` (may be empty) takes each frame
/// in yuv420p, in order; `png` (may be empty) takes each RGBA frame with its index. Both run
/// on threads of their own; a stage that throws takes no further frame.
class FrameWriters {
 public:
  using EncodeSink = std::function<void(const YuvImage&)>;
  using PngSink = std::function<void(const Image&, int index)>;

  FrameWriters(int width, int height, EncodeSink encode, PngSink png);
  /// Joins the threads (the frames still queued are dropped by failed sinks only).
  ~FrameWriters();
  FrameWriters(const FrameWriters&) = delete;
  FrameWriters& operator=(const FrameWriters&) = delete;

  /// Hands a rendered frame to every stage; blocks while the stages are full.
  void push(const std::shared_ptr<Image>& frame);
  /// Whether a stage has failed: the producer stops rendering.
  bool failed() const { return error_.failed(); }
  /// Ends the queues, waits for every frame to be written, and rethrows the first error.
  void finish();

 private:
  void join();

  int width_, height_;
  EncodeSink encode_;
  PngSink png_;
  FirstError error_;
  // The yuv buffers outlive the queue that hands them on (members go in reverse order).
  std::mutex yuv_mutex_;
  std::condition_variable yuv_back_;
  std::vector<std::unique_ptr<YuvImage>> yuv_free_;
  BlockingQueue<std::shared_ptr<Image>> to_convert_, to_png_;
  BlockingQueue<std::shared_ptr<YuvImage>> to_encode_;
  std::thread convert_thread_, encode_thread_, png_thread_;
};

}  // namespace flyer
