// Movies that show what a flyer does (issue 14): frames at their exact time, slow motion, the
// wingbeat warning, the shadow and the ghost of the undisturbed twin.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image_compare.h"
#include "recording/flight_sample.h"
#include "recording/recording.h"
#include "render/font.h"
#include "render/gl/gl_context.h"
#include "render/render_job.h"
#include "render/renderer.h"
#include "render/video/gif_writer.h"
#include "render/video/png_writer.h"
#include "test_helpers.h"

namespace flyer {
namespace {

FlightRecording golden_flight() {
  return read_recording_file(test::data_path("golden_flight.rec"));
}

// The golden flight's first frame carried at constant velocity `v` for `seconds`, recorded
// every `dt`: every body, membrane and tail vertex and the centre of mass on straight lines.
FlightRecording constant_velocity(const Vec3& v, double dt, double seconds) {
  const FlightRecording g = golden_flight();
  FlightRecording r = g;
  const int n = static_cast<int>(std::lround(seconds / dt)) + 1;
  r.time_step_s = dt;
  r.events.clear();
  r.time.clear();
  r.com.clear();
  r.com_velocity.clear();
  r.poses.clear();
  r.membranes.clear();
  r.tail.clear();
  r.dof_angles.clear();
  r.dof_torques.clear();
  r.aero_forces.clear();
  auto shifted = [&](const float* p, std::size_t count, std::size_t stride, double t,
                     std::vector<float>& out) {
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t c = 0; c < stride; ++c) {
        out.push_back(c < 3 ? static_cast<float>(p[i * stride + c] + v[c] * t) : p[i * stride + c]);
      }
    }
  };
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    r.time.push_back(t);
    for (int c = 0; c < 3; ++c) {
      r.com.push_back(g.com[c] + v[c] * t);
      r.com_velocity.push_back(v[c]);
    }
    shifted(g.poses.data(), g.bodies.size(), 7, t, r.poses);
    shifted(g.membranes.data(), 3 * g.membrane_owner.size(), 3, t, r.membranes);
    if (g.has_tail) shifted(g.tail.data(), 3, 3, t, r.tail);
    r.dof_angles.insert(r.dof_angles.end(), g.dof_angles.begin(),
                        g.dof_angles.begin() + g.dof_count());
    r.dof_torques.insert(r.dof_torques.end(), g.dof_torques.begin(),
                         g.dof_torques.begin() + g.dof_count());
    r.aero_forces.insert(r.aero_forces.end(), g.aero_forces.begin(),
                         g.aero_forces.begin() + 3 * g.body_count());
  }
  return r;
}

RenderOptions bare_options() {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.camera = CameraMode::kFixed;
  o.aa = AntiAliasing::kNone;
  o.hud = false;
  o.trail_seconds = 0.0;
  o.shadow = false;
  o.threads = 2;
  return o;
}

// Pixels that differ from `background` by more than a little.
struct Blob {
  int pixels = 0;
  double x = 0, y = 0;  // centroid, pixels from the top-left
};
Blob blob(const Image& img, const Image& background, int threshold = 24) {
  Blob b;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::size_t p = (static_cast<std::size_t>(y) * img.width + x) * 4;
      int e = 0;
      for (int c = 0; c < 3; ++c)
        e = std::max(e, std::abs(int(img.rgba[p + c]) - int(background.rgba[p + c])));
      if (e <= threshold) continue;
      ++b.pixels;
      b.x += x;
      b.y += y;
    }
  }
  if (b.pixels > 0) {
    b.x /= b.pixels;
    b.y /= b.pixels;
  }
  return b;
}

FlightRecording without_creature(FlightRecording r) {
  for (auto& b : r.bodies) b.capsules.clear();
  r.membrane_owner.clear();
  r.membranes.clear();
  r.has_tail = false;
  r.tail.clear();
  return r;
}

TEST(FlightSampler, GivesRecordedFramesExactlyAndInterpolatesBetween) {
  const FlightRecording r = golden_flight();
  const FlightSampler flight(r);
  const FlightSample at = flight.frame(20);
  EXPECT_EQ(at.frame, 20);
  EXPECT_EQ(at.fraction, 0.0);
  EXPECT_EQ(at.com, r.com_at(20));
  EXPECT_EQ(at.membranes[0][1], r.membrane_vertex(20, 0, 1));
  // Half-way: positions at the midpoint, orientations on the slerp, and every membrane vertex
  // carried by its body, so the wing keeps its shape (no vertex far from both ends).
  const FlightSample mid = flight.at(r.time[20] + 0.5 * r.time_step_s);
  EXPECT_EQ(mid.frame, 20);
  EXPECT_NEAR(mid.fraction, 0.5, 1e-9);
  for (int b = 0; b < r.body_count(); ++b) {
    EXPECT_LT((mid.positions[b] - 0.5 * (r.position(20, b) + r.position(21, b))).norm(), 1e-6);
    EXPECT_NEAR(mid.orientations[b].angularDistance(r.orientation(20, b)),
                mid.orientations[b].angularDistance(r.orientation(21, b)), 1e-6);
  }
  const double step = (r.membrane_vertex(21, 0, 2) - r.membrane_vertex(20, 0, 2)).norm();
  const Vec3 m = mid.membranes[0][2];
  EXPECT_LE((m - r.membrane_vertex(20, 0, 2)).norm(), step);
  EXPECT_LE((m - r.membrane_vertex(21, 0, 2)).norm(), step);
  // Clamped to the recording.
  EXPECT_EQ(flight.at(99.0).frame, r.frame_count() - 1);
  EXPECT_EQ(flight.at(-1.0).frame, 0);
}

// Movie frame i of `r` as render_movie samples it (FlightSampler at movie_frame_time), seen
// from a camera that does not move.
Image still_camera_frame(Renderer& renderer, const FlightSampler& flight, const RenderOptions& o,
                         int i) {
  // Abeam of the middle of the path, 3 m off it (the path runs 2.5 m along y).
  const Vec3 start = flight.recording().com_at(0);
  CameraPose pose;
  pose.target = start + Vec3(0.0, 1.25, 0.0);
  pose.eye = pose.target + Vec3(-3.0, 0.0, 0.5);
  pose.fov_deg = 60.0;
  SceneOptions so;
  so.trail_seconds = 0;
  so.hud = false;
  so.shadow = false;
  so.width = o.width;
  so.height = o.height;
  Image img;
  renderer.render(build_scene(flight.recording(), flight.at(movie_frame_time(o, i)), pose, so),
                  img);
  return img;
}

TEST(MovieTime, FramesAt60FpsFrom50HzStepsShowTheCreatureWhereItIsThen) {
  // 5 m/s sideways past a still camera: 10 cm between the 50 Hz steps. Every frame of a
  // 60 frames/s movie must show the creature where a recording at 600 Hz (each frame time a
  // step) shows it, and on the line of its motion: pixel centroids within 1 px.
  const Vec3 v(0.0, 5.0, 0.0);
  const FlightRecording coarse = constant_velocity(v, 0.02, 0.5);
  const FlightRecording fine = constant_velocity(v, 1.0 / 600.0, 0.5);
  RenderOptions o = bare_options();
  o.fps = 60;
  o.seconds = 0.5;
  ASSERT_EQ(movie_frames(coarse, o), 30);
  GlContext context(o.width, o.height, 2);
  Renderer renderer(o.width, o.height, AntiAliasing::kMsaa, default_font_path());
  const FlightRecording empty = without_creature(coarse);
  const FlightSampler coarse_flight(coarse), fine_flight(fine), empty_flight(empty);
  const Image background = still_camera_frame(renderer, empty_flight, o, 0);
  std::vector<Blob> blobs;
  double worst = 0.0;
  for (int i = 0; i < 30; ++i) {
    const Blob c = blob(still_camera_frame(renderer, coarse_flight, o, i), background);
    const Blob f = blob(still_camera_frame(renderer, fine_flight, o, i), background);
    ASSERT_GT(c.pixels, 50) << "frame " << i;
    worst = std::max(worst, std::hypot(c.x - f.x, c.y - f.y));
    blobs.push_back(c);
  }
  EXPECT_LT(worst, 1.0) << "a frame's creature is not where the flight is at its time";
  const Blob& a = blobs.front();
  const Blob& b = blobs.back();
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  ASSERT_GT(len, 100.0) << "the creature hardly moved across the image";
  for (const Blob& c : blobs) {
    const double off = std::abs((b.x - a.x) * (a.y - c.y) - (a.x - c.x) * (b.y - a.y)) / len;
    EXPECT_LT(off, 1.0);
  }
}

TEST(MovieTime, PlaybackSpeedScalesTheFrameCount) {
  const FlightRecording r = golden_flight();
  RenderOptions o = bare_options();
  o.fps = 30;
  o.seconds = 0.8;
  EXPECT_EQ(movie_frames(r, o), 24);
  o.playback = 0.5;
  EXPECT_EQ(movie_frames(r, o), 48);
  EXPECT_DOUBLE_EQ(movie_frame_time(o, 48), 0.8);
  o.playback = 0.1;
  EXPECT_EQ(movie_frames(r, o), 240);
  for (double bad : {0.0, -1.0, 0.009, 10.5}) {
    o.playback = bad;
    EXPECT_THROW(movie_frames(r, o), InputError) << bad;
  }
}

TEST(MovieTime, WarnsOfAnAliasedWingbeatAndNamesAPlaybackThatShowsIt) {
  FlightRecording r = golden_flight();
  r.name = "S1";
  RenderOptions o = bare_options();
  o.fps = 30;
  r.cycle_period_s = 1.0 / 20.0;
  EXPECT_EQ(wingbeat_warning(r, o),
            "S1 beats at 20 Hz: use --playback 0.1 or lower to see the wingbeat");
  o.playback = 0.1;
  EXPECT_EQ(wingbeat_warning(r, o), "");
  o.playback = 1.0;
  r.cycle_period_s = 1.0 / 2.0;
  EXPECT_EQ(wingbeat_warning(r, o), "");
  r.cycle_period_s = 0.0;  // a glider
  EXPECT_EQ(wingbeat_warning(r, o), "");
  EXPECT_DOUBLE_EQ(playback_for_wingbeat(2.0, 30), 1.0);
  EXPECT_DOUBLE_EQ(playback_for_wingbeat(20.0, 30), 0.1);
  EXPECT_DOUBLE_EQ(playback_for_wingbeat(7.0, 30), 0.2);
}

// One frame of the golden flight from the side, the sun straight above.
Image side_view(const FlightRecording& r, bool shadow, double t = 0.3) {
  GlContext context(320, 240, 2);
  Renderer renderer(320, 240, AntiAliasing::kMsaa, default_font_path());
  RenderOptions o = bare_options();
  o.camera = CameraMode::kSide;
  const FlightSampler flight(r);
  SceneOptions so;
  so.trail_seconds = 0;
  so.hud = false;
  so.shadow = shadow;
  so.width = 320;
  so.height = 240;
  Scene s = build_scene(r, flight.at(t), camera_at(flight, o, static_cast<int>(t * o.fps)), so);
  s.sun = Vec3f(0, 0, 1);
  Image img;
  renderer.render(s, img);
  return img;
}

TEST(Shadow, WithTheSunOverheadItLiesBelowTheCreatureAndDarkensTheGround) {
  // Low over the ground, so that the side camera sees creature and shadow.
  FlightRecording r = golden_flight();
  const double drop = r.com_at(15)[2] - 0.6 * r.morphometrics.half_span_m;
  for (std::size_t k = 2; k < r.poses.size(); k += 7) r.poses[k] -= static_cast<float>(drop);
  for (std::size_t k = 2; k < r.membranes.size(); k += 3)
    r.membranes[k] -= static_cast<float>(drop);
  for (std::size_t k = 2; k < r.tail.size(); k += 3) r.tail[k] -= static_cast<float>(drop);
  for (std::size_t k = 2; k < r.com.size(); k += 3) r.com[k] -= drop;
  const Image lit = side_view(r, true);
  const Image bare = side_view(r, false);
  const Image ground = side_view(without_creature(r), false);
  const Blob creature = blob(bare, ground);
  const Blob shadow = blob(lit, bare, 8);
  ASSERT_GT(creature.pixels, 30);
  ASSERT_GT(shadow.pixels, 30) << "no shadow";
  EXPECT_GT(shadow.y, creature.y + 3.0) << "the shadow is not below the creature";
  EXPECT_NEAR(shadow.x, creature.x, 0.25 * 320);
  // Darker there than the same ground without it.
  double with = 0, without = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const std::size_t p = (static_cast<std::size_t>(y) * 320 + x) * 4;
      int e = 0;
      for (int c = 0; c < 3; ++c)
        e = std::max(e, std::abs(int(lit.rgba[p + c]) - int(bare.rgba[p + c])));
      if (e <= 8) continue;
      for (int c = 0; c < 3; ++c) {
        with += lit.rgba[p + c];
        without += bare.rgba[p + c];
      }
    }
  }
  EXPECT_LT(with, 0.85 * without);
  // Golden image with thresholds; without the shadow it no longer matches.
  const auto golden = std::filesystem::path(FLYER_GOLDEN_DIR) / "shadow_sun_overhead.png";
  if (std::getenv("FLYER_UPDATE_GOLDEN") != nullptr) {
    write_png(golden, lit);  // the update mode compares nothing: it skips, never passes
    GTEST_SKIP() << "wrote " << golden;
  }
  const Image want = read_png(golden);
  EXPECT_TRUE(test::compare_images(lit, want).within(test::kGoldenTolerance));
  EXPECT_FALSE(test::compare_images(bare, want).within(test::kGoldenTolerance))
      << "without its shadow the image still matches the golden one";
}

TEST(Ghost, CoincidesBeforeTheImpulseAndSeparatesAfterIt) {
  // The golden flight is the undisturbed twin; the "disturbed" flight is the same until step
  // 25 and then climbs away from it.
  const FlightRecording twin = golden_flight();
  FlightRecording disturbed = twin;
  const int impulse = 25;
  const int per_frame = twin.body_count() * 7;
  for (int k = impulse; k < twin.frame_count(); ++k) {
    const float up = 0.02f * (k - impulse);
    for (int b = 0; b < twin.body_count(); ++b) disturbed.poses[k * per_frame + b * 7 + 2] += up;
    for (int j = 0; j < 3 * twin.membrane_count(); ++j)
      disturbed.membranes[(k * twin.membrane_count() * 3 + j) * 3 + 2] += up;
    if (twin.has_tail) {
      for (int j = 0; j < 3; ++j) disturbed.tail[(k * 3 + j) * 3 + 2] += up;
    }
    disturbed.com[3 * k + 2] += up;
  }
  RenderOptions o = bare_options();
  RenderOptions g = o;
  g.ghost = &twin;
  auto ghost_pixels = [&](double t) {
    return blob(render_still(disturbed, g, t), render_still(disturbed, o, t), 12).pixels;
  };
  const double before = twin.time[impulse - 5], after = twin.time.back();
  EXPECT_LT(ghost_pixels(before), 20) << "before the impulse the ghost should hide in the creature";
  EXPECT_GT(ghost_pixels(after), 100) << "after the impulse the ghost should show beside it";
  // A ghost of another time step is refused.
  FlightRecording other = twin;
  other.time_step_s *= 2;
  g.ghost = &other;
  EXPECT_THROW(render_still(disturbed, g, 0.1), InputError);
}

TEST(MovieOutput, AGifAndPngFramesOfOneMovieComeOutTogether) {
  // The GIF takes its RGBA frames on the PNG stage's thread, after each PNG.
  const FlightRecording r = golden_flight();
  RenderOptions o = bare_options();
  o.width = 64;
  o.height = 48;
  o.seconds = 0.3;
  const auto dir = test::temp_dir("movie_output_gif");
  const RenderResult res = render_movie(r, o, dir / "m.gif", dir / "frames");
  EXPECT_EQ(res.frames, 9);
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames")) {
    pngs += e.path().extension() == ".png";
    EXPECT_EQ(read_png_tags(e.path()).at("flyer_creature"), r.name);
  }
  EXPECT_EQ(pngs, 9);
  const std::string gif = read_file(dir / "m.gif");
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  EXPECT_TRUE(res.warnings.empty());
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(GifPalette, KeepsFewColoursExactlyAndMapsManyToNearEntries) {
  std::vector<std::uint32_t> few(1 << 15, 0);
  const int colours[] = {0, (31 << 10), (31 << 5), 31, (10 << 10) | (20 << 5) | 5};
  for (int c : colours) few[c] = 100;
  const GifPalette p = median_cut_palette(few);
  ASSERT_EQ(p.rgb.size(), 3u * 5);
  for (int c : colours) {
    const int e = p.nearest[c];
    for (int ch = 0; ch < 3; ++ch) {
      const int c5 = (c >> (10 - 5 * ch)) & 31;
      EXPECT_EQ(p.rgb[3 * e + ch], (c5 * 255 + 15) / 31) << c << " channel " << ch;
    }
  }
  // Every 15-bit colour present: 256 entries, each colour within a small distance of its own.
  std::vector<std::uint32_t> all(1 << 15, 1);
  const GifPalette q = median_cut_palette(all);
  EXPECT_EQ(q.rgb.size(), 3u * 256);
  int worst = 0;
  for (int c = 0; c < (1 << 15); ++c) {
    const int e = q.nearest[c];
    for (int ch = 0; ch < 3; ++ch) {
      const int c8 = (((c >> (10 - 5 * ch)) & 31) * 255 + 15) / 31;
      worst = std::max(worst, std::abs(c8 - int(q.rgb[3 * e + ch])));
    }
  }
  EXPECT_LE(worst, 40);
}

TEST(Provenance, PngTagsRoundTripAndTheImageStillReads) {
  const auto dir = test::temp_dir("png_tags");
  Image img{4, 2, std::vector<std::uint8_t>(32, 200), false};
  const Provenance tags = {{"flyer_creature", "S1"}, {"flyer_render", "320x240, playback 0.1"}};
  write_png(dir / "a.png", img, tags);
  EXPECT_EQ(read_png_tags(dir / "a.png"), tags);
  EXPECT_EQ(read_png(dir / "a.png").rgba, img.rgba);
  write_png(dir / "b.png", img);
  EXPECT_TRUE(read_png_tags(dir / "b.png").empty());
}

TEST(Provenance, GifTagsLongerThanOneSubBlockRoundTripAndTheGifStillDecodes) {
  const auto dir = test::temp_dir("gif_tags");
  const Provenance tags = {{"flyer_creature", "S1"}, {"flyer_render", std::string(600, 'x')}};
  {
    GifWriter g(dir / "a.gif", 8, 6, 10, tags);
    Image img{8, 6, std::vector<std::uint8_t>(8 * 6 * 4, 90), false};
    for (int i = 0; i < 3; ++i) g.add(img);
    g.finish();
  }
  EXPECT_EQ(read_gif_tags(dir / "a.gif"), tags);
  const std::string gif = read_file(dir / "a.gif");
  EXPECT_EQ(gif.back(), '\x3B');  // the trailer still ends it
  // Without tags, none; cut short, refused.
  {
    GifWriter g(dir / "b.gif", 8, 6, 10);
    g.add(Image{8, 6, std::vector<std::uint8_t>(8 * 6 * 4, 90), false});
    g.finish();
  }
  EXPECT_TRUE(read_gif_tags(dir / "b.gif").empty());
  write_file_atomically(dir / "c.gif", gif.substr(0, gif.size() - 40));
  EXPECT_THROW(read_gif_tags(dir / "c.gif"), InputError);
}

}  // namespace
}  // namespace flyer
