#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "render/frame_writers.h"

namespace flyer {
namespace {

std::shared_ptr<Image> grey_frame(int w, int h) {
  auto img = std::make_shared<Image>();
  img->width = w;
  img->height = h;
  img->rgba.assign(static_cast<std::size_t>(w) * h * 4, 128);
  return img;
}

// The producer's loop of render_movie: push frames until done or a writer fails.
int push_until_failed(FrameWriters& writers, int total) {
  int pushed = 0;
  for (; pushed < total && !writers.failed(); ++pushed) writers.push(grey_frame(16, 16));
  return pushed;
}

TEST(FrameWriters, EveryFrameReachesEveryWriterInOrder) {
  std::atomic<int> encoded{0};
  std::vector<int> png_indices;
  FrameWriters writers(
      16, 16, [&](const YuvImage& f) { encoded += f.width == 16 ? 1 : 1000; },
      [&](const Image&, int index) { png_indices.push_back(index); });
  EXPECT_EQ(push_until_failed(writers, 40), 40);
  writers.finish();
  EXPECT_EQ(encoded.load(), 40);
  ASSERT_EQ(png_indices.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(png_indices[i], i);
}

// A writer's error is set on its own thread and read by the producer: the data race of
// issue 13 (caught by the ThreadSanitizer build, tools/test.sh --sanitize thread).
TEST(FrameWriters, AFailingEncoderStopsTheProducerAndItsErrorComesBack) {
  std::atomic<int> encoded{0};
  FrameWriters writers(
      16, 16,
      [&](const YuvImage&) {
        if (++encoded == 3) throw InputError("movie.mp4: cannot write: No space left on device");
      },
      nullptr);
  const int pushed = push_until_failed(writers, 100000);
  EXPECT_LT(pushed, 100000);
  try {
    writers.finish();
    FAIL() << "finish() did not rethrow the encoder's error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "movie.mp4: cannot write: No space left on device");
  }
  EXPECT_EQ(encoded.load(), 3) << "a failed encoder must take no further frame";
}

TEST(FrameWriters, AFailingPngWriterStopsTheProducerAndTheEncoderToo) {
  std::atomic<int> encoded{0}, written{0};
  FrameWriters writers(
      16, 16, [&](const YuvImage&) { ++encoded; },
      [&](const Image&, int index) {
        if (index == 5) throw std::runtime_error("frame_00005.png: disk full");
        ++written;
      });
  const int pushed = push_until_failed(writers, 100000);
  EXPECT_LT(pushed, 100000);
  EXPECT_THROW(writers.finish(), std::runtime_error);
  EXPECT_EQ(written.load(), 5);
  EXPECT_LE(encoded.load(), pushed);
}

// The message of the exception `error` rethrows ("" when none).
std::string rethrown(FirstError& error) {
  try {
    error.rethrow();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(FirstError, KeepsTheFirstOfSeveralThreadsErrors) {
  FirstError error;
  EXPECT_FALSE(error.failed());
  EXPECT_EQ(rethrown(error), "");
  error.set(std::make_exception_ptr(std::runtime_error("first")));
  // Eight threads fail after it: the first error is the one kept, whatever their order.
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back(
        [&error, i] { error.set(std::make_exception_ptr(std::runtime_error(std::to_string(i)))); });
  }
  for (auto& t : threads) t.join();
  EXPECT_TRUE(error.failed());
  EXPECT_EQ(rethrown(error), "first");
  EXPECT_EQ(rethrown(error), "first");  // rethrowing does not consume it
}

}  // namespace
}  // namespace flyer
