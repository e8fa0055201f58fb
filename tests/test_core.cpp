// The basics: enum name tables and document headers.
#include <gtest/gtest.h>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "evolve/evaluation.h"
#include "evolve/fitness.h"
#include "experiments/disturbance.h"
#include "model/genome.h"
#include "model/sim_options.h"
#include "recording/flight_summary.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace flyer {
namespace {

// Every name of a table reads back as its value, and no two entries share a name or a value.
template <typename E, std::size_t N>
void expect_table_round_trips(const EnumName<E> (&table)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    EXPECT_EQ(enum_from_name(table, "--x", table[i].name), table[i].value) << table[i].name;
    EXPECT_STREQ(enum_name(table, table[i].value), table[i].name);
    for (std::size_t k = i + 1; k < N; ++k) {
      EXPECT_STRNE(table[i].name, table[k].name);
      EXPECT_NE(table[i].value, table[k].value) << table[i].name;
    }
  }
}

TEST(EnumNames, EveryTableRoundTrips) {
  expect_table_round_trips(kStepperNames);
  expect_table_round_trips(kServoNames);
  expect_table_round_trips(kTargetSpeedNames);
  expect_table_round_trips(kFitnessMeanNames);
  expect_table_round_trips(kEarlyReferenceNames);
  expect_table_round_trips(kEarlyReferenceOptionNames);
  expect_table_round_trips(kEndReasonNames);
  expect_table_round_trips(kJointTypeNames);
  expect_table_round_trips(kSideNames);
  expect_table_round_trips(kCameraModeNames);
  expect_table_round_trips(kAntiAliasingNames);
  expect_table_round_trips(kRollPathNames);
  expect_table_round_trips(kLaunchNames);
}

TEST(EnumNames, AnUnknownNameIsRefusedWithTheChoices) {
  try {
    enum_from_name(kCameraModeNames, "--camera", "drone");
    FAIL() << "\"drone\" was taken for a camera";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--camera: \"drone\" is not chase, side, top, front or fixed");
  }
  FieldReader r("g.json");
  EXPECT_FALSE(r.choice(Json{{"joint", "hinge"}}, "segments[2]", "joint", kJointTypeNames));
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_EQ(r.problems()[0],
            "g.json: field segments[2].joint: \"hinge\" is not dihedral, sweep or both");
}

TEST(FieldReader, ExpectFormatNamesTheWrongFormatAndVersion) {
  FieldReader ok("a.json");
  ok.expect_format(Json{{"format", "flyer-genome"}, {"version", 1}}, "flyer-genome", 1);
  EXPECT_TRUE(ok.ok());
  FieldReader bad("b.json");
  bad.expect_format(Json{{"format", "flyer-species"}, {"version", 2}}, "flyer-genome", 1);
  ASSERT_EQ(bad.problems().size(), 2u);
  EXPECT_EQ(bad.problems()[0], "b.json: field format: \"flyer-species\" is not \"flyer-genome\"");
  EXPECT_EQ(bad.problems()[1], "b.json: field version: 2 is not supported (expected 1)");
  FieldReader missing("c.json");
  missing.expect_format(Json::object(), "flyer-genome", 1);
  EXPECT_EQ(missing.problems().size(), 2u);  // both fields are required
}

}  // namespace
}  // namespace flyer
