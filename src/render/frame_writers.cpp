#include "render/frame_writers.h"

#include "render/video/yuv.h"

namespace flyer {

FrameWriters::FrameWriters(int width, int height, EncodeSink encode, PngSink png)
    : width_(width), height_(height), encode_(std::move(encode)), png_(std::move(png)) {
  // Three yuv buffers bound the frames between converter and encoder.
  for (int i = 0; i < 3; ++i) yuv_free_.push_back(std::make_unique<YuvImage>());
  if (encode_) {
    convert_thread_ = std::thread([this] {
      while (auto f = to_convert_.pop()) {
        if (error_.failed()) continue;
        std::unique_ptr<YuvImage> yuv;
        {
          std::unique_lock lock(yuv_mutex_);
          yuv_back_.wait(lock, [&] { return !yuv_free_.empty(); });
          yuv = std::move(yuv_free_.back());
          yuv_free_.pop_back();
        }
        try {
          rgba_to_yuv420p(**f, *yuv);
        } catch (...) {
          error_.set(std::current_exception());
        }
        f->reset();
        to_encode_.push(std::shared_ptr<YuvImage>(yuv.release(), [this](YuvImage* y) {
          std::lock_guard lock(yuv_mutex_);
          yuv_free_.emplace_back(y);
          yuv_back_.notify_all();
        }));
      }
      to_encode_.close();
    });
    encode_thread_ = std::thread([this] {
      while (auto f = to_encode_.pop()) {
        if (error_.failed()) continue;
        try {
          encode_(**f);
        } catch (...) {
          error_.set(std::current_exception());
        }
      }
    });
  }
  if (png_) {
    png_thread_ = std::thread([this] {
      int index = 0;
      while (auto f = to_png_.pop()) {
        if (error_.failed()) continue;
        try {
          png_(**f, index++);
        } catch (...) {
          error_.set(std::current_exception());
        }
      }
    });
  }
}

FrameWriters::~FrameWriters() {
  join();
}

void FrameWriters::push(const std::shared_ptr<Image>& frame) {
  if (encode_) to_convert_.push(frame);
  if (png_) to_png_.push(frame);
}

void FrameWriters::join() {
  to_convert_.close();
  to_png_.close();
  if (convert_thread_.joinable()) convert_thread_.join();
  if (encode_thread_.joinable()) encode_thread_.join();
  if (png_thread_.joinable()) png_thread_.join();
}

void FrameWriters::finish() {
  join();
  error_.rethrow();
}

}  // namespace flyer
