#include <gtest/gtest.h>

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"
#include "recording/recording.h"
#include "recording/recording_csv.h"
#include "sim/flight.h"
#include "test_helpers.h"

namespace flyer {
namespace {

FlightRecording short_flight() {
  const CreatureModel m = test::shipped_creature("medium", "flapper");
  SimOptions o;
  o.seconds = 0.5;
  o.impulses.push_back({Impulse::Kind::kTorque, 10, 5, Vec3(0, -10, 0), true});
  FlightRecording r;
  simulate_flight(m, o, &r);
  return r;
}

TEST(Recording, WrittenAndReadBackIsIdentical) {
  const FlightRecording r = short_flight();
  ASSERT_EQ(r.frame_count(), 51);
  const auto dir = test::temp_dir("recording_roundtrip");
  write_recording_file(dir / "f.rec", r);
  const FlightRecording back = read_recording_file(dir / "f.rec");
  EXPECT_EQ(back.frame_count(), r.frame_count());
  EXPECT_EQ(back.time, r.time);
  EXPECT_EQ(back.com, r.com);
  EXPECT_EQ(back.poses, r.poses);
  EXPECT_EQ(back.membranes, r.membranes);
  EXPECT_EQ(back.tail, r.tail);
  EXPECT_EQ(back.dof_angles, r.dof_angles);
  EXPECT_EQ(back.dof_torques, r.dof_torques);
  EXPECT_EQ(back.aero_forces, r.aero_forces);
  EXPECT_EQ(back.genome, r.genome);
  EXPECT_EQ(back.options, r.options);
  EXPECT_EQ(back.dof_names, r.dof_names);
  EXPECT_EQ(back.summary.steps, r.summary.steps);
  EXPECT_EQ(back.events.size(), r.events.size());
  EXPECT_EQ(back.morphometrics.v_mp_m_s, r.morphometrics.v_mp_m_s);
  // And byte for byte.
  EXPECT_EQ(encode_recording(back), encode_recording(r));
}

TEST(Recording, HoldsTheImpulseAndEndEvents) {
  const FlightRecording r = short_flight();
  ASSERT_EQ(r.events.size(), 3u);
  EXPECT_EQ(r.events[0].kind, "impulse_start");
  EXPECT_EQ(r.events[0].step, 10);
  EXPECT_EQ(r.events[1].kind, "impulse_end");
  EXPECT_EQ(r.events[1].step, 15);
  EXPECT_EQ(r.events[2].kind, "completed");
}

TEST(Recording, TruncatedFilesAreRejected) {
  const std::string bytes = encode_recording(short_flight());
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{7}, std::size_t{39}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(decode_recording(bytes.substr(0, keep), "cut"), InputError) << keep;
  }
  try {
    decode_recording(bytes.substr(0, bytes.size() - 100), "cut.rec");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.rec: truncated"), std::string::npos) << e.what();
  }
}

TEST(Recording, EveryFlippedBitIsCaught) {
  const std::string bytes = encode_recording(short_flight());
  // A spread of positions across header, metadata, frames and checksum.
  for (std::size_t i = 0; i < bytes.size(); i += bytes.size() / 97 + 1) {
    for (int bit : {0, 5}) {
      std::string bad = bytes;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      EXPECT_THROW(decode_recording(bad, "flip"), InputError) << "byte " << i;
    }
  }
}

TEST(Recording, ForeignFileIsRejected) {
  EXPECT_THROW(decode_recording(std::string(100, 'x'), "junk"), InputError);
  EXPECT_THROW(read_recording_file("/nonexistent.rec"), InputError);
}

TEST(Recording, CsvHasOneRowPerFrame) {
  const FlightRecording r = short_flight();
  const std::string csv = recording_to_csv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), r.frame_count() + 1);
  EXPECT_EQ(csv.rfind("time_s,com_x_m,com_y_m,com_z_m", 0), 0u);
}

TEST(Recording, WingtipsAreMirrorImagesInSymmetricFlight) {
  const FlightRecording r = short_flight();
  for (int f = 0; f < 10; ++f) {  // before the (pitch) impulse: pitch keeps symmetry anyway
    const Vec3 a = r.point(f, r.right_tip), b = r.point(f, r.left_tip);
    EXPECT_NEAR(a.x(), b.x(), 1e-5);
    EXPECT_NEAR(a.y(), -b.y(), 1e-5);
    EXPECT_NEAR(a.z(), b.z(), 1e-5);
  }
}

}  // namespace
}  // namespace flyer
