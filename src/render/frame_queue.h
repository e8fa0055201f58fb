// Bounded hand-over of rendered frames from the rasterizer to the writers: a fixed pool of
// image buffers (memory stays bounded however long the movie) and blocking queues.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "render/renderer.h"

namespace flyer {

/// `count` reusable frames. acquire() waits until one is free; an image returns to the pool
/// when the last shared_ptr to it goes.
class FramePool {
 public:
  explicit FramePool(int count) {
    for (int i = 0; i < count; ++i) free_.push_back(std::make_unique<Image>());
  }
  ~FramePool() {
    // Every frame must be back before the pool goes (the writers are joined first).
    std::unique_lock lock(mutex_);
    back_.wait(lock, [&] { return out_ == 0; });
  }

  std::shared_ptr<Image> acquire() {
    std::unique_lock lock(mutex_);
    back_.wait(lock, [&] { return !free_.empty(); });
    Image* img = free_.back().release();
    free_.pop_back();
    ++out_;
    return std::shared_ptr<Image>(img, [this](Image* i) {
      std::lock_guard l(mutex_);
      free_.emplace_back(i);
      --out_;
      back_.notify_all();
    });
  }

 private:
  std::mutex mutex_;
  std::condition_variable back_;
  std::vector<std::unique_ptr<Image>> free_;
  int out_ = 0;
};

/// A blocking first-in first-out queue; close() ends it for the consumer.
template <typename T>
class BlockingQueue {
 public:
  void push(T item) {
    {
      std::lock_guard lock(mutex_);
      items_.push_back(std::move(item));
    }
    ready_.notify_one();
  }
  /// The next item, or nothing once closed and empty.
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    return item;
  }
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace flyer
