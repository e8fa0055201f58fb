// The basics: enum name tables and document headers.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/csv.h"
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
#include "test_helpers.h"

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

TEST(AtomicFile, TemporariesOfKilledWritersAreRemovedAndThoseOfRunningOnesStay) {
  const auto dir = test::temp_dir("stale_temporaries");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);  // a writer that is gone
  const std::string d = std::to_string(dead), me = std::to_string(getpid());
  const std::vector<std::string> stale = {".movie.mp4.tmp." + d + ".3", ".index.csv.tmp." + d};
  const std::vector<std::string> kept = {".movie.mp4.tmp." + me + ".4", "movie.mp4",
                                         "notes.tmp." + d, ".x.tmp.abc", ".y.tmp." + d + "z"};
  for (const auto& n : stale) std::ofstream(dir / n) << "partial";
  for (const auto& n : kept) std::ofstream(dir / n) << "keep";
  std::filesystem::create_directories(dir / (".frames.tmp." + d) / "inner");
  EXPECT_EQ(remove_stale_temporaries(dir), 3);
  for (const auto& n : stale) EXPECT_FALSE(std::filesystem::exists(dir / n)) << n;
  EXPECT_FALSE(std::filesystem::exists(dir / (".frames.tmp." + d)));
  for (const auto& n : kept) EXPECT_TRUE(std::filesystem::exists(dir / n)) << n;
}

TEST(Csv, FieldsWithCommasQuotesSpacesAndLineBreaksComeBackAsWritten) {
  const std::vector<std::string> fields = {"plain",      "runs/a, b", "say \"hi\"",
                                           "two\nlines", "",          "cr\r\nlf"};
  std::string text;
  for (int row = 0; row < 2; ++row) {
    for (std::size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + csv_field(fields[i]);
    text += row == 0 ? "\r\n" : "\n";
  }
  EXPECT_EQ(csv_field("plain"), "plain");  // quoted only when it must be
  const std::vector<CsvRecord> back = parse_csv(text, "t.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].fields, fields);
  EXPECT_EQ(back[1].fields, fields);
  EXPECT_EQ(back[0].line, 1);
  EXPECT_EQ(back[1].line, 4);  // the first record spans lines 1 to 3
}

TEST(Csv, BrokenQuotesAreRefusedNamingTheLine) {
  EXPECT_THROW(parse_csv("a,b\nc,\"open\n", "t.csv"), InputError);
  try {
    parse_csv("a,b\n\"x\"y,z\n", "t.csv");
    FAIL() << "text after a closing quote was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv: line 2: text after the closing quote of a field");
  }
  EXPECT_EQ(parse_csv("\n\na\n\n", "t.csv").size(), 1u);  // blank lines are no records
  EXPECT_EQ(parse_csv("\"\"\n", "t.csv").size(), 1u);     // one empty quoted field is one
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
