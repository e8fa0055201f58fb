#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/genome_io.h"
#include "test_helpers.h"

namespace flyer {
namespace {

std::string error_of(const std::string& path) {
  try {
    read_genome_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GenomeFile, ValidFixtureLoads) {
  const Genome g = read_genome_file(test::data_path("genomes/valid.json"));
  EXPECT_EQ(g.name, "fixture");
  EXPECT_EQ(g.segments.size(), 4u);
  EXPECT_EQ(g.segments[1].joint, JointType::kBoth);
  EXPECT_EQ(g.segments[1].sweep.size(), 2u);
}

TEST(GenomeFile, RoundTripIsBitExact) {
  // Awkward doubles: not representable in short decimal form.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Genome g = test::sample_genome();
  g.body_length = 0.2 + 0.6 * unit(rng);
  g.body_radius_ratio = 0.1 + 0.2 * unit(rng);
  g.root_length = (0.2 + 0.7 * unit(rng)) * g.body_length;
  g.root_height = unit(rng) * 2 * g.body_radius();
  g.root_forward = (unit(rng) - 0.5) * 0.8 * g.body_length;
  g.cycle_period = 0.125 + 0.875 * unit(rng);
  g.mutation_rate = unit(rng);
  for (auto& s : g.segments) {
    s.length = 0.02 + 0.48 * unit(rng);
    s.psi = 0.2 + 1.3 * unit(rng);
    for (auto* c : {&s.dihedral, &s.sweep}) {
      for (auto& p : *c) p.u = 2 * unit(rng) - 1;
    }
  }
  const std::string text = genome_to_text(g);
  const Genome back = parse_genome(text, "round trip");
  EXPECT_TRUE(back == g);
  EXPECT_EQ(std::memcmp(&back.body_length, &g.body_length, sizeof(double)), 0);
  EXPECT_EQ(genome_to_text(back), text);
}

TEST(GenomeFile, ShippedFileRewritesToTheSameGenome) {
  const Genome g = read_genome_file(test::data_path("genomes/valid.json"));
  const auto dir = test::temp_dir("genome_rewrite");
  write_genome_file(dir / "again.json", g);
  EXPECT_TRUE(read_genome_file(dir / "again.json") == g);
}

// A fixed-launch creature's file says so, and flies from there (development); an eq. (14)
// file names no launch, as every file before the field did, so those read the same.
TEST(GenomeFile, AFixedLaunchIsWrittenAndReadAndEq14IsTheAbsentDefault) {
  Genome g = test::sample_genome();
  EXPECT_EQ(genome_to_text(g).find("\"launch\""), std::string::npos);
  EXPECT_EQ(parse_genome(genome_to_text(g), "eq14").launch, Launch::kEq14);
  g.launch = Launch::kFixed;
  const std::string text = genome_to_text(g);
  ASSERT_NE(text.find("\"launch\": \"fixed\""), std::string::npos);
  EXPECT_EQ(parse_genome(text, "fixed").launch, Launch::kFixed);
  std::string bad = text;
  bad.replace(bad.find("\"fixed\""), 7, "\"level\"");
  try {
    parse_genome(bad, "bad.json");
    ADD_FAILURE() << "a launch that is neither eq14 nor fixed was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: field launch: \"level\" is not eq14 or fixed"),
              std::string::npos)
        << e.what();
  }
}

TEST(GenomeFile, MetaIsIgnoredOnRead) {
  Genome g = test::sample_genome();
  const std::string text = genome_to_text(g, Json{{"fitness", 1.25}});
  EXPECT_NE(text.find("\"meta\""), std::string::npos);
  EXPECT_TRUE(parse_genome(text, "meta") == g);
}

TEST(GenomeFile, EveryMalformedFixtureIsRejectedNamingTheField) {
  std::ifstream manifest(test::data_path("genomes/bad/EXPECTED.tsv"));
  ASSERT_TRUE(manifest.good());
  std::string line;
  int count = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const std::string file = line.substr(0, tab), expected = line.substr(tab + 1);
    const std::string path = test::data_path("genomes/bad/" + file).string();
    const std::string error = error_of(path);
    EXPECT_FALSE(error.empty()) << file << " was accepted";
    EXPECT_NE(error.find(expected), std::string::npos)
        << file << ": expected \"" << expected << "\" in: " << error;
    EXPECT_NE(error.find(path), std::string::npos) << file << ": the message names no file";
    ++count;
  }
  EXPECT_GE(count, 15);
}

TEST(GenomeFile, OutOfRangeMessageGivesTheAllowedRange) {
  const std::string e = error_of(test::data_path("genomes/bad/psi_out_of_range.json").string());
  EXPECT_NE(e.find("[0.2, 1.5]"), std::string::npos) << e;
}

TEST(GenomeFile, MissingAndEmptyFilesAreRejected) {
  EXPECT_THROW(read_genome_file("/nonexistent/genome.json"), InputError);
  const auto dir = test::temp_dir("genome_empty");
  write_file_atomically(dir / "empty.json", "");
  EXPECT_THROW(read_genome_file(dir / "empty.json"), InputError);
  EXPECT_THROW(read_genome_file(dir), InputError);  // a directory
}

TEST(GenomeFile, GarbageNeverCrashesTheReader) {
  // Random byte strings and random truncations of a valid file: always InputError.
  const std::string valid = read_file(test::data_path("genomes/valid.json"));
  std::mt19937 rng(1);
  const Species medium = load_species("medium");
  int rejected = 0;
  for (int i = 0; i < 300; ++i) {
    std::string text = valid.substr(0, rng() % valid.size());
    if (i % 3 == 0) {
      for (int k = 0; k < 5; ++k) text[rng() % std::max<std::size_t>(1, text.size())] ^= 0x20;
    }
    try {
      // Anything accepted must be a whole, valid genome; anything else an InputError.
      const Genome g = parse_genome(text, "garbage");
      EXPECT_TRUE(genome_problems(g, medium).empty());
    } catch (const InputError&) {
      ++rejected;
    }
  }
  EXPECT_GE(rejected, 299);  // only the untouched full-length prefix could be valid
}

TEST(GenomeChecks, ValidGenomeHasNoProblems) {
  EXPECT_TRUE(genome_problems(test::sample_genome(), load_species("medium")).empty());
}

}  // namespace
}  // namespace flyer
