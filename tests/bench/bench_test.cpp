// The bench's pieces on their own: statistics against hand-computed values, the seed and shard
// syntax, the partition into shards, runs.csv rows and their torn tails, and the report.

#include <gtest/gtest.h>

#include <set>

#include "forage/io/bench.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::io {
namespace {

TEST(Wilson, HandComputedIntervals) {
  // (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), z = 1.959964, by hand.
  struct Case {
    std::size_t k, n;
    double lo, hi;
  };
  for (const Case c : {Case{0, 10, 0.0, 0.277533}, Case{5, 10, 0.236593, 0.763407}, Case{87, 100, 0.790196, 0.922428},
                       Case{100, 100, 0.963007, 1.0}, Case{1, 1, 0.206549, 1.0}}) {
    const Interval ci = wilson_interval(c.k, c.n);
    EXPECT_NEAR(ci.lo, c.lo, 1e-6) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.hi, c.hi, 1e-6) << c.k << "/" << c.n;
  }
}

TEST(Quantile, LinearInterpolationBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 2.0, 3.0}, 0.5), 2.5);
  // Type 7: h = (n - 1) q = 9 * 0.95 = 8.55 over 1..10: 9 + 0.55.
  EXPECT_DOUBLE_EQ(quantile({10, 9, 8, 7, 6, 5, 4, 3, 2, 1}, 0.95), 9.55);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.95), 7.0);
}

TEST(Seeds, RangesAndLists) {
  EXPECT_EQ(parse_seeds("1-5"), (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_seeds("7"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(parse_seeds("3,1,10-12"), (std::vector<std::uint64_t>{3, 1, 10, 11, 12}));
  EXPECT_EQ(parse_seeds("0-0"), (std::vector<std::uint64_t>{0}));
  for (const char* bad : {"5-1", "", "a", "1-", "-3", "1,,2", "1-3,2", "0-2000000", "1.5"}) {
    EXPECT_THROW(parse_seeds(bad), InputError) << bad;
  }
  try {
    parse_seeds("5-1");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--seeds 5-1: the range 5-1 is empty: its start is after its end");
  }
}

TEST(Shard, Syntax) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for (const char* bad : {"3/2", "2/2", "1/0", "1", "a/b", "-1/2", "1/2/3"}) {
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  }
}

TEST(Shard, KShardsPartitionTheCombinations) {
  const std::vector<std::uint64_t> seeds = parse_seeds("1-17");
  const std::vector<BenchJob> all = bench_jobs(3, 2, seeds);
  ASSERT_EQ(all.size(), 3u * 2u * 17u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].index, i);
    EXPECT_EQ(all[i].index, (all[i].scenario * 2 + all[i].planner) * 17 + (all[i].seed - 1));
  }
  for (std::uint64_t k : {1u, 2u, 4u, 7u, 200u}) {
    std::set<std::size_t> seen;
    std::size_t total = 0;
    for (std::uint64_t i = 0; i < k; ++i) {
      for (const BenchJob& j : bench_jobs(3, 2, seeds, {i, k})) {
        EXPECT_EQ(j.index % k, i);
        EXPECT_TRUE(seen.insert(j.index).second) << "index " << j.index << " in two shards of " << k;
        ++total;
      }
    }
    EXPECT_EQ(total, all.size()) << k;
    EXPECT_EQ(seen.size(), all.size()) << k;
  }
}

BenchRow row(std::string scenario, std::string planner, std::uint64_t seed, std::string robot, std::string status,
             double time = 10.0) {
  BenchRow r;
  r.scenario = std::move(scenario);
  r.planner = std::move(planner);
  r.seed = seed;
  r.robot = std::move(robot);
  r.status = std::move(status);
  r.time = time;
  r.path_length = 2.0 * time;
  r.optimal_length = 18.0;
  if (r.status == "reached") r.length_ratio = r.path_length / 18.0;
  r.steps = 200;
  r.cpu_seconds = 0.25;
  return r;
}

TEST(RunsCsv, RowsRoundTripAndQuoteOnlyWhenNeeded) {
  BenchRow r = row("odd, \"name\"", "apf", 3, "r1", "stuck", 12.5);
  r.optimal_length.reset();
  r.params_hash = "00ff00ff00ff00ff";
  const std::string line = format_row(r);
  EXPECT_EQ(line,
            "\"odd, \"\"name\"\"\",apf,3,r1,stuck,12.500000,25.000000,,,,,0,0,0.000000,200,0.250000,,00ff00ff00ff00ff,omni\n");
  const RunsFile f = parse_runs_csv(std::string(kRunsHeader) + "\n" + line, "runs.csv");
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_FALSE(f.torn);
  EXPECT_EQ(format_row(f.rows[0]), line);
  EXPECT_FALSE(f.rows[0].optimal_length);
  EXPECT_EQ(row_result(f.rows[0]), "\"odd, \"\"name\"\"\",apf,3,r1,stuck,12.500000,25.000000,,,,,0,0,0.000000,200,,omni");
  // A MovingAI task's own optimal length, then the hash and the sensor, end the row; the length
  // and the sensor are part of the result.
  r.scen_optimal_length = 31.3137085;
  EXPECT_EQ(format_row(r).substr(format_row(r).size() - 41), "0.250000,31.313709,00ff00ff00ff00ff,omni\n");
  EXPECT_NE(row_result(r), row_result(f.rows[0]));
  BenchRow lidar = f.rows[0];
  lidar.sensor = "lidar[fov=4.71,rays=720]";
  EXPECT_NE(row_result(lidar), row_result(f.rows[0]));
  EXPECT_EQ(run_label(lidar), "apf @lidar[fov=4.71,rays=720]");
  EXPECT_EQ(parse_runs_csv(std::string(kRunsHeader) + "\n" + format_row(lidar), "runs.csv").rows[0].sensor,
            "lidar[fov=4.71,rays=720]");
  // A runs.csv written before time_ratio, score and that column still reads, those blank.
  const std::string old = "s,apf,1,r1,stuck,1.000000,1.000000,,,0,0,0.000000,1,0.100000\n";
  const RunsFile v1 = parse_runs_csv(std::string(kRunsHeaderV1) + "\n" + old, "runs.csv");
  ASSERT_EQ(v1.rows.size(), 1u);
  EXPECT_TRUE(v1.old_header);
  EXPECT_FALSE(v1.rows[0].scen_optimal_length);
  EXPECT_EQ(v1.rows[0].sensor, "omni");
  // One written before the sensor column (18 columns) reads as omni, the hash kept; its result
  // is the same row's.
  const std::string v3_line = line.substr(0, line.rfind(','));
  const RunsFile v3 = parse_runs_csv(std::string(kRunsHeaderV3) + "\n" + v3_line + "\n", "runs.csv");
  ASSERT_EQ(v3.rows.size(), 1u);
  EXPECT_TRUE(v3.old_header);
  EXPECT_EQ(v3.rows[0].params_hash, "00ff00ff00ff00ff");
  EXPECT_EQ(v3.rows[0].sensor, "omni");
  EXPECT_EQ(row_result(v3.rows[0]), row_result(f.rows[0]));
  // One written before params_hash (17) reads too, the hash blank and the sensor omni.
  const std::string v2_line = v3_line.substr(0, v3_line.rfind(','));
  const RunsFile v2 = parse_runs_csv(std::string(kRunsHeaderV2) + "\n" + v2_line + "\n", "runs.csv");
  ASSERT_EQ(v2.rows.size(), 1u);
  EXPECT_TRUE(v2.old_header);
  EXPECT_EQ(v2.rows[0].params_hash, "");
  EXPECT_EQ(v2.rows[0].sensor, "omni");
  EXPECT_EQ(row_result(v2.rows[0]), row_result(f.rows[0]));
  // Each layout wants its own count of fields.
  EXPECT_THROW(parse_runs_csv(std::string(kRunsHeader) + "\n" + v3_line + "\n", "runs.csv"), ScenarioError);
  EXPECT_THROW(parse_runs_csv(std::string(kRunsHeaderV3) + "\n" + line, "runs.csv"), ScenarioError);
}

TEST(RunsCsv, ATornLastLineIsLeftOutAndReported) {
  const std::string a = format_row(row("s", "apf", 1, "r1", "reached"));
  const std::string b = format_row(row("s", "apf", 2, "r1", "stuck"));
  const std::string header = std::string(kRunsHeader) + "\n";
  const RunsFile f = parse_runs_csv(header + a + b.substr(0, 20), "runs.csv");
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_TRUE(f.torn);
  EXPECT_EQ(f.header_end, header.size());
  EXPECT_EQ(f.ends[0], header.size() + a.size());
  // A torn header is an empty file; a wrong one is an error naming the file and line.
  EXPECT_TRUE(parse_runs_csv(header.substr(0, 10), "runs.csv").torn);
  EXPECT_THROW(parse_runs_csv("a,b\n", "runs.csv"), ScenarioError);
  try {
    parse_runs_csv(header + a + "s,apf,x,r1,stuck,1,1,,,,,0,0,0,1,0,,,omni\n", "out/runs.csv");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "out/runs.csv:3: seed: not a non-negative integer: 'x'");
  }
}

TEST(Report, GeneratedScenariosPoolIntoTheirSuite) {
  EXPECT_EQ(suite_of("maze-17"), "maze");
  EXPECT_EQ(suite_of("s2-u-shape"), "s2-u-shape");
  EXPECT_EQ(suite_of("swarm-2b"), "swarm-2b");
  EXPECT_EQ(suite_of("-3"), "-3");
  std::vector<BenchRow> rows = {row("maze-1", "swbfo", 1, "r1", "reached", 10), row("maze-2", "swbfo", 1, "r1", "stuck"),
                                row("maze-2", "swbfo", 2, "r1", "reached", 30), row("traps-1", "swbfo", 1, "r1", "reached", 20),
                                row("s1-three", "swbfo", 1, "r1", "reached", 20)};
  const std::vector<BenchCell> pooled = bench_cells(rows, true);
  ASSERT_EQ(pooled.size(), 3u);  // maze (2 scenarios); traps-1 alone in its suite; s1-three
  EXPECT_EQ(pooled[0].scenario, "maze");
  EXPECT_EQ(pooled[0].scenarios, 2u);
  EXPECT_EQ(pooled[0].runs, 3u);  // (maze-1, 1), (maze-2, 1), (maze-2, 2)
  EXPECT_EQ(pooled[0].reached, 2u);
  EXPECT_EQ(pooled[1].scenario, "s1-three");
  EXPECT_EQ(pooled[2].scenario, "traps-1");
  EXPECT_EQ(bench_cells(rows).size(), 4u);  // not pooled
  EXPECT_NE(bench_report(rows, {"forage bench x", "m"}).find("| maze (suite of 2) | swbfo | 3 | 3 |"), std::string::npos);
}

TEST(Report, CellsCountEveryStatusPerScenarioAndPlanner) {
  std::vector<BenchRow> rows = {row("b", "apf", 2, "r1", "reached", 10), row("b", "apf", 1, "r1", "reached", 30),
                                row("b", "apf", 3, "r1", "stuck"),       row("b", "apf", 4, "r1", "collided"),
                                row("a", "swbfo", 1, "r1", "timeout"),   row("a", "swbfo", 1, "r2", "unreachable"),
                                row("a", "apf", 1, "r1", "reached", 20)};
  const std::vector<BenchCell> cells = bench_cells(rows);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0].scenario + "/" + cells[0].planner, "a/apf");
  EXPECT_EQ(cells[1].scenario + "/" + cells[1].planner, "a/swbfo");
  EXPECT_EQ(cells[2].scenario + "/" + cells[2].planner, "b/apf");
  EXPECT_EQ(cells[1].runs, 1u);
  EXPECT_EQ(cells[1].robots, 2u);
  EXPECT_EQ(cells[1].timeout, 1u);
  EXPECT_EQ(cells[1].unreachable, 1u);
  EXPECT_FALSE(cells[1].ratio_median);
  const BenchCell& b = cells[2];
  EXPECT_EQ(b.runs, 4u);
  EXPECT_EQ(b.robots, 4u);
  EXPECT_EQ(b.reached, 2u);
  EXPECT_EQ(b.stuck, 1u);
  EXPECT_EQ(b.collided, 1u);
  EXPECT_DOUBLE_EQ(*b.time_median, 20.0);
  EXPECT_DOUBLE_EQ(*b.ratio_median, 40.0 / 18.0);  // path 2t, ratios 20/18 and 60/18
  EXPECT_DOUBLE_EQ(*b.ratio_p95, (20.0 + 0.95 * 40.0) / 18.0);

  // The report is the same whatever the order of the rows.
  const std::string report = bench_report(rows, {"forage bench x", "m"});
  std::reverse(rows.begin(), rows.end());
  EXPECT_EQ(bench_report(rows, {"forage bench x", "m"}), report);
  EXPECT_NE(report.find("| b | apf | 4 | 4 | 50.0% [15.0, 85.0] | 25.0% [4.6, 69.9] | 25.0% [4.6, 69.9] | "
                        "0.0% [0.0, 49.0] | 0.0% [0.0, 49.0] | 2.222 | 3.222 | 20.0 |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("- Command: `forage bench x`"), std::string::npos);
  EXPECT_NE(report.find("seeds 1-4"), std::string::npos);
}

TEST(Report, ChartsAreDeterministicImages) {
  const std::vector<BenchRow> rows = {row("a", "apf", 1, "r1", "reached"), row("a", "bfo", 1, "r1", "stuck")};
  const std::vector<BenchCell> cells = bench_cells(rows);
  const std::string svg = success_chart_svg(cells);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(success_chart_svg(cells), svg);
  const std::string png = success_chart_png(cells);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(success_chart_png(cells), png);
}

}  // namespace
}  // namespace forage::io

namespace forage::io {
namespace {

// The ETA counts each run at its own group's cost and the runs in flight, so it stays fair to
// the end of a bench whose last runs are its longest (issue 12.5).
TEST(Eta, CountsEachGroupsCostAndTheRunsInFlight) {
  EtaEstimator eta({0, 0, 1, 1}, 2);  // jobs 0 and 1 quick, 2 and 3 slow
  EXPECT_FALSE(eta.remaining(0.0));
  eta.started(0, 0.0);
  eta.started(2, 0.0);
  eta.finished(0, 1.0);
  // Job 1 to start (1 s, its group's mean), job 3 at the mean of all (1 s), job 2 in flight.
  EXPECT_DOUBLE_EQ(*eta.remaining(1.0), (1.0 + 1.0 + 0.0) / 2.0);
  eta.started(1, 1.0);
  eta.finished(1, 2.0);
  eta.finished(2, 100.0);  // the slow group takes 100 s
  eta.started(3, 100.0);
  // Only job 3 is left: 100 s of its group less the 40 s it has run, not shared by two threads.
  EXPECT_DOUBLE_EQ(*eta.remaining(140.0), 60.0);
  EXPECT_DOUBLE_EQ(*eta.remaining(250.0), 0.0);
  eta.finished(3, 200.0);
  EXPECT_DOUBLE_EQ(*eta.remaining(200.0), 0.0);
}

}  // namespace
}  // namespace forage::io
