// The library functions behind flyer evolve and flyer batch-render: runs with their directory,
// and the batch index as typed rows.
#include <gtest/gtest.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "evolve/checkpoint.h"
#include "evolve/run.h"
#include "jobs/batch_render.h"
#include "jobs/index.h"
#include "scored_evaluator.h"
#include "test_helpers.h"

namespace flyer {
namespace {

IndexRow sample_row(int order, const std::string& run) {
  IndexRow r;
  r.order = order;
  r.id = "m-M" + std::to_string(order + 1);
  r.name = "M" + std::to_string(order + 1);
  r.species = "medium";
  r.run = run;
  r.fitness = 1.4524682512345;
  r.mass_kg = 1.75411;
  r.wing_area_m2 = 0.2;
  r.half_span_m = 0.675;
  r.wing_loading_g_cm2 = 0.877;
  r.aspect_ratio = 9.1;
  r.frequency_hz = 2.04;
  r.average_speed_m_s = 9.87;
  r.v_mp_m_s = 10.5;
  r.movie = r.id + ".mp4";
  r.still = r.id + ".png";
  r.strip = r.id + "_strip.png";
  return r;
}

TEST(BatchIndex, HeaderIsTheDocumentedColumnList) {
  // docs/FORMATS.md documents these columns; readers of old indexes rely on them.
  EXPECT_EQ(index_csv_header(),
            "order,id,name,species,run,fitness,mass_kg,wing_area_m2,half_span_m,"
            "wing_loading_g_cm2,aspect_ratio,frequency_hz,average_speed_m_s,v_mp_m_s,movie,still,"
            "strip,playback\n");
}

TEST(BatchIndex, RowsComeBackAsWrittenEvenWithCommasAndQuotesInARunPath) {
  const auto dir = test::temp_dir("index_round_trip");
  const std::vector<IndexRow> rows = {sample_row(1, "runs/a,b"), sample_row(0, "runs/say \"hi\"")};
  const std::string csv = index_csv(rows);
  EXPECT_NE(csv.find("\"runs/a,b\""), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"runs/say \"\"hi\"\"\""), std::string::npos) << csv;
  write_file_atomically(dir / "index.csv", csv);
  const std::vector<IndexRow> back = read_index_csv(dir / "index.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].order, 0);  // written in order
  EXPECT_EQ(back[0].run, "runs/say \"hi\"");
  EXPECT_EQ(back[1].run, "runs/a,b");
  EXPECT_EQ(back[1].strip, "m-M2_strip.png");
  EXPECT_DOUBLE_EQ(back[1].fitness, 1.45246825);  // %.9g, as the file keeps it
  EXPECT_DOUBLE_EQ(back[1].v_mp_m_s, 10.5);
}

TEST(BatchIndex, ABrokenRowIsRefusedNamingTheRowAndField) {
  const auto dir = test::temp_dir("index_broken");
  std::string csv = index_csv({sample_row(0, "runs/m")});
  write_file_atomically(dir / "short.csv", csv + "1,x,M2\n");
  try {
    read_index_csv(dir / "short.csv");
    FAIL() << "a row of three fields was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 3 has 3 fields, expected 18"), std::string::npos)
        << e.what();
  }
  const std::size_t at = csv.find("1.75411");
  ASSERT_NE(at, std::string::npos);
  write_file_atomically(dir / "bad.csv", csv.replace(at, 7, "heavy!!"));
  try {
    read_index_csv(dir / "bad.csv");
    FAIL() << "a mass of \"heavy!!\" was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field mass_kg"), std::string::npos) << e.what();
  }
  write_file_atomically(dir / "open.csv", index_csv_header() + "0,\"runs/m\n");
  EXPECT_THROW(read_index_csv(dir / "open.csv"), InputError);
}

TEST(BatchIndex, MergeJoinsEveryShardInBatchOrderAndRemovesTheParts) {
  const auto dir = test::temp_dir("index_merge");
  write_file_atomically(dir / "index.shard-1-of-2.csv",
                        index_csv({sample_row(0, "r,1"), sample_row(2, "r,1")}));
  EXPECT_THROW(merge_index(dir), InputError);  // shard 2 has not finished
  write_file_atomically(dir / "index.shard-2-of-2.csv", index_csv({sample_row(1, "r,1")}));
  const MergeResult m = merge_index(dir);
  EXPECT_EQ(m.shards, 2);
  EXPECT_EQ(m.creatures, 3u);
  const std::vector<IndexRow> merged = read_index_csv(dir / "index.csv");
  ASSERT_EQ(merged.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(merged[i].order, i);
  EXPECT_FALSE(std::filesystem::exists(dir / "index.shard-1-of-2.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "index.md"));
}

struct Lines : RunObserver {
  std::vector<std::string> logged;
  void log(const std::string& line) override { logged.push_back(line); }
  void show(const std::string&) override {}
};

EvolutionConfig tiny_run(int generations) {
  EvolutionConfig c;
  c.species = load_species("small");
  c.width = c.height = 5;
  c.generations = generations;
  c.seed = 5;
  c.eval.fitness.eval_seconds = 1.0;
  return c;
}

TEST(EvolutionRun, ANewRunResumedToMoreGenerationsEqualsOneRunOfThemAll) {
  const auto dir = test::temp_dir("evolution_run");
  test::ScoredEvaluator evaluator;  // the run's files and generations, not its flights
  Lines lines;
  RunRequest whole{dir / "whole", tiny_run(3), std::nullopt, 2};
  const RunSummary w = run_evolution(whole, evaluator, lines);
  EXPECT_EQ(w.generations, 3);
  EXPECT_EQ(lines.logged.size(), 5u);  // the start, generation 0, then one per generation
  EXPECT_EQ(lines.logged.back().rfind("gen 3/3", 0), 0u) << lines.logged.back();
  RunRequest part{dir / "part", tiny_run(1), std::nullopt, 2};
  run_evolution(part, evaluator, lines);
  RunRequest more{dir / "part", std::nullopt, 3, 1};
  const RunSummary p = run_evolution(more, evaluator, lines);
  EXPECT_EQ(p.generations, 3);
  EXPECT_EQ(p.evaluations, w.evaluations);
  EXPECT_EQ(state_fingerprint(read_checkpoint(dir / "part")),
            state_fingerprint(read_checkpoint(dir / "whole")));
  EXPECT_EQ(read_file(dir / "part" / "hall_of_fame.json"),
            read_file(dir / "whole" / "hall_of_fame.json"));
  // Fewer generations than already run is the user's mistake, not a silent no-op.
  RunRequest fewer{dir / "part", std::nullopt, 2, 1};
  EXPECT_THROW(run_evolution(fewer, evaluator, lines), InputError);
  // A new run never writes into an existing one.
  EXPECT_THROW(run_evolution(whole, evaluator, lines), InputError);
}

std::vector<GenerationStats> walls(const std::vector<double>& seconds) {
  std::vector<GenerationStats> stats(seconds.size());
  for (std::size_t g = 0; g < seconds.size(); ++g) {
    stats[g].generation = static_cast<int>(g);
    stats[g].wall_s = seconds[g];
  }
  return stats;
}

TEST(EvolutionRun, TimeLeftComesFromTheLastTenGenerationsNotTheRunsMean) {
  // Generation 0 (the initial population) took 1000 s and does not count; 1-10 took 1 s each
  // and 11-20 took 10 s: 30 generations to go at 10 s.
  std::vector<double> s(21, 1.0);
  s[0] = 1000.0;
  for (int g = 11; g <= 20; ++g) s[g] = 10.0;
  EXPECT_DOUBLE_EQ(estimate_seconds_left(walls(s), 50), 300.0);
  // A quarter of generation 21 done: 29.75 generations to go.
  EXPECT_DOUBLE_EQ(estimate_seconds_left(walls(s), 50, 0.25), 297.5);
  EXPECT_DOUBLE_EQ(estimate_seconds_left(walls(s), 20), 0.0);
  // A young run: the generations it has (3 s each, 3 to go).
  EXPECT_DOUBLE_EQ(estimate_seconds_left(walls({1000.0, 2.0, 4.0}), 5), 9.0);
  // Nothing to go by: the initial population only, or no stats.
  EXPECT_LT(estimate_seconds_left(walls({1000.0}), 5), 0.0);
  EXPECT_LT(estimate_seconds_left({}, 5), 0.0);
}

TEST(EvolutionRun, TimeLeftAtGenerationZeroComesFromTheInitialPopulationsRate) {
  // 400 creatures in 100 s, 0.25 s each: 150 generations of 200 matings take 7500 s.
  EXPECT_DOUBLE_EQ(initial_seconds_left(400, 100.0, 150, 200), 7500.0);
  EXPECT_DOUBLE_EQ(initial_seconds_left(25, 5.0, 3, 12), 7.2);
  EXPECT_DOUBLE_EQ(initial_seconds_left(400, 100.0, 0, 200), 0.0);
  // Nothing evaluated: nothing to go by.
  EXPECT_LT(initial_seconds_left(0, 1.0, 3, 12), 0.0);
}

}  // namespace
}  // namespace flyer
