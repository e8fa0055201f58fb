#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "image_compare.h"
#include "recording/recording.h"
#include "render/filmstrip.h"
#include "render/gl/gl_context.h"
#include "render/render_job.h"
#include "render/video/png_writer.h"
#include "test_helpers.h"

namespace flyer {
namespace {

// A fixed recording (1 s of the medium flapper with a pitch impulse at step 50), checked in so
// that the golden images do not move with the simulation.
FlightRecording golden_flight() {
  return read_recording_file(test::data_path("golden_flight.rec"));
}

RenderOptions small_options(CameraMode camera) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.camera = camera;
  o.aa = AntiAliasing::kMsaa;
  o.threads = 2;
  return o;
}

std::filesystem::path output_dir() {
  const auto dir = std::filesystem::current_path() / "render_test_output";
  std::filesystem::create_directories(dir);
  return dir;
}

// Golden images: each camera at t = 0.55 s (the impulse ring is showing), against
// tests/golden/<camera>.png. Thresholds as Magnum's CompareImage: the largest and the mean
// per-channel difference. FLYER_UPDATE_GOLDEN=1 rewrites the goldens.
class Golden : public ::testing::TestWithParam<CameraMode> {};

TEST_P(Golden, CameraMatchesGoldenImage) {
  const FlightRecording r = golden_flight();
  const std::string name = camera_mode_name(GetParam());
  const Image img = render_still(r, small_options(GetParam()), 0.55);
  const auto golden = std::filesystem::path(FLYER_GOLDEN_DIR) / (name + ".png");
  if (std::getenv("FLYER_UPDATE_GOLDEN") != nullptr) {
    write_png(golden, img);
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden;
  const Image want = read_png(golden);
  const test::ImageComparison d = test::compare_images(img, want);
  const bool ok = d.within(test::kGoldenTolerance);
  if (!ok && d.same_size) {
    write_png(output_dir() / (name + ".actual.png"), img);
    write_png(output_dir() / (name + ".diff.png"), d.diff);
  }
  EXPECT_TRUE(ok) << name << ": " << d.describe() << " (images saved in " << output_dir() << ")";
}

// The golden thresholds are tight enough to see a wrong picture: the central body raised by
// 2 cm (a few pixels at this size, the camera fixed) fails them, the same flight passes.
TEST(GoldenTolerance, ABodyMovedByTwoCentimetresFailsTheComparison) {
  const FlightRecording r = golden_flight();
  const RenderOptions o = small_options(CameraMode::kFixed);
  const Image want = render_still(r, o, 0.55);
  FlightRecording moved = r;
  const std::size_t per_frame = 7 * static_cast<std::size_t>(r.body_count());
  ASSERT_EQ(moved.poses.size(), per_frame * r.frame_count());
  for (int f = 0; f < r.frame_count(); ++f) moved.poses[f * per_frame + 2] += 0.02f;  // body 0, z
  const test::ImageComparison same = test::compare_images(render_still(r, o, 0.55), want);
  EXPECT_TRUE(same.within(test::kGoldenTolerance)) << same.describe();
  const test::ImageComparison d = test::compare_images(render_still(moved, o, 0.55), want);
  EXPECT_FALSE(d.within(test::kGoldenTolerance)) << "a 2 cm move passes: " << d.describe();
}

INSTANTIATE_TEST_SUITE_P(AllCameras, Golden,
                         ::testing::Values(CameraMode::kChase, CameraMode::kSide, CameraMode::kTop,
                                           CameraMode::kFront, CameraMode::kFixed),
                         [](const auto& info) {
                           return std::string(camera_mode_name(info.param));
                         });

TEST(Render, GoldenComparisonCatchesAChangedImage) {
  // The thresholds in use must fail for a different picture: the chase golden against the
  // side one, and against itself with one small patch painted over; and pass it against itself.
  const Image chase = read_png(std::filesystem::path(FLYER_GOLDEN_DIR) / "chase.png");
  const Image side = read_png(std::filesystem::path(FLYER_GOLDEN_DIR) / "side.png");
  EXPECT_TRUE(test::compare_images(chase, chase).within(test::kGoldenTolerance));
  EXPECT_FALSE(test::compare_images(chase, side).within(test::kGoldenTolerance));
  Image patched = chase;
  for (int y = 100; y < 120; ++y) {
    for (int x = 150; x < 170; ++x) patched.rgba[(y * chase.width + x) * 4] ^= 0xff;
  }
  EXPECT_FALSE(test::compare_images(chase, patched).within(test::kGoldenTolerance));
}

TEST(ImageCompare, ThresholdsAreInclusiveAndSizesMustAgree) {
  Image a{2, 2, std::vector<std::uint8_t>(16, 100), false};
  Image b = a;
  b.rgba[0] = 100 + 64;  // one channel at the largest difference allowed
  const test::ImageComparison at = test::compare_images(b, a);
  EXPECT_EQ(at.max_channel, 64);
  EXPECT_DOUBLE_EQ(at.mean_channel, 4.0);
  EXPECT_TRUE(at.within({64, 4.0}));
  EXPECT_FALSE(at.within({63, 4.0}));
  EXPECT_FALSE(at.within({64, 3.99}));
  Image wide{4, 1, std::vector<std::uint8_t>(16, 100), false};
  EXPECT_FALSE(test::compare_images(wide, a).within({255, 255.0}));
}

TEST(Render, ContextIsLlvmpipe) {
  GlContext context(64, 64);
  EXPECT_NE(context.renderer().find("llvmpipe"), std::string::npos)
      << "a silent fall-back to another rasterizer: " << context.renderer();
}

TEST(Render, CreatureIsVisibleAndMoves) {
  FlightRecording r = golden_flight();
  RenderOptions o = small_options(CameraMode::kFixed);
  o.hud = false;
  o.trail_seconds = 0.0;
  const Image with = render_still(r, o, 0.0);
  const Image later = render_still(r, o, 1.0);
  // The same view with no creature: remove its bodies, membranes and tail from the recording.
  FlightRecording empty = r;
  for (auto& b : empty.bodies) b.capsules.clear();
  empty.membrane_owner.clear();
  empty.membranes.clear();
  empty.has_tail = false;
  empty.tail.clear();
  const Image without = render_still(empty, o, 0.0);
  auto changed = [](const Image& a, const Image& b) {
    int n = 0;
    for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
      int e = 0;
      for (int c = 0; c < 3; ++c)
        e = std::max(e, std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c])));
      n += e > 24;
    }
    return n;
  };
  const int pixels = o.width * o.height;
  const int creature = changed(with, without);
  EXPECT_GT(creature, pixels / 1000) << "the creature covers too little of the image";
  EXPECT_LT(creature, pixels / 3) << "the creature covers too much of the image";
  // After a second of flight it is elsewhere in the fixed camera's view.
  EXPECT_GT(changed(with, later), pixels / 1000);
}

TEST(Render, SameRecordingGivesIdenticalPngBytes) {
  const FlightRecording r = golden_flight();
  const RenderOptions o = small_options(CameraMode::kChase);
  EXPECT_EQ(encode_png(render_still(r, o, 0.3)), encode_png(render_still(r, o, 0.3)));
}

// A strip's panels a whole number of beats apart show one pose eight times: 1.5 s split
// evenly (42 steps of 5 ms) is 2.995 beats of the small qualifier 19167 (14.26 Hz), and half
// a beat of it (7 steps) is exactly half, two poses. The strips of Figs. 24-26 and of the batch
// render sample at eight phases instead, near the interval they asked for.
TEST(Filmstrip, WingbeatSamplingShowsEightPhasesWhereAnEvenSplitShowsOnePose) {
  const double period = 0.07011408801451852, dt = 0.005;
  EXPECT_LT(wingbeat_phase_spread(period, dt, 42, 8), 0.01);
  const int every = wingbeat_every(period, dt, 42 * dt, 8);
  EXPECT_GE(wingbeat_phase_spread(period, dt, every, 8), 0.08);  // 1/8 at best
  EXPECT_NEAR(every, 42, 5);
  EXPECT_LT(wingbeat_phase_spread(period, dt, 7, 8), 0.01);
  const int half = wingbeat_every(period, dt, 0.5 * period, 8);
  EXPECT_GE(wingbeat_phase_spread(period, dt, half, 8), 0.07);
  EXPECT_NEAR(half, 7, 3);
  // The heavy H1 (1.597 Hz at 20 ms steps): an even split of 1.5 s (10 steps) is 0.32 of a
  // beat, its panels in near pairs (0.04 beat apart); sampled at 7 steps they spread.
  const double heavy = 1 / 1.597;
  EXPECT_LT(wingbeat_phase_spread(heavy, 0.02, 10, 8), 0.05);
  EXPECT_GE(wingbeat_phase_spread(heavy, 0.02, wingbeat_every(heavy, 0.02, 0.2, 8), 8), 0.1);
  // No wingbeat (a glider): the interval asked for.
  EXPECT_EQ(wingbeat_every(0.0, dt, 42 * dt, 8), 42);
}

TEST(Render, StillOutsideTheRecordingIsRefused) {
  const FlightRecording r = golden_flight();
  EXPECT_THROW(render_still(r, small_options(CameraMode::kChase), 1.5), InputError);
  EXPECT_THROW(render_still(r, small_options(CameraMode::kChase), -0.1), InputError);
}

TEST(Render, MovieFrameCountIsSecondsTimesFps) {
  const FlightRecording r = golden_flight();
  RenderOptions o = small_options(CameraMode::kChase);
  o.fps = 25;
  o.seconds = 0.8;
  EXPECT_EQ(movie_frames(r, o), 20);
  o.seconds = 0.0;  // the whole recording
  EXPECT_EQ(movie_frames(r, o), 25);
  o.seconds = 2.0;
  EXPECT_THROW(movie_frames(r, o), InputError);
}

}  // namespace
}  // namespace flyer
