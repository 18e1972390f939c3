// A fixed scenario and seed give the same trace with 1 and N threads, and thinning the recorded
// samples changes nothing that is measured over every tick.

#include <gtest/gtest.h>

#include <sstream>

#include "forage/io/parallel_executor.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/metrics/metrics.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

std::string csv_with(const Scenario& s, Executor* executor) {
  Simulation sim(s, nullptr, {.executor = executor});
  std::ostringstream out;
  io::write_trajectory_csv(out, sim.run());
  return out.str();
}

TEST(Determinism, OneAndManyThreadsGiveByteIdenticalTrajectories) {
  const Scenario s = test::with_planner(test::thesis("swarm-sharing"), "swbfo", 4);
  const std::string serial = csv_with(s, nullptr);
  for (int threads : {1, 2, 4}) {
    const auto executor = io::make_parallel_executor(threads);
    EXPECT_EQ(csv_with(s, executor.get()), serial) << threads << " threads";
  }
}

TEST(Determinism, AGridWorldGivesByteIdenticalTrajectoriesOnOneAndTwoThreads) {
  // The Nav2 depot with its eight robots: the grid's tables are shared by every thread's queries.
  Scenario s = io::load_scenario(test::source_dir() / "scenarios" / "maps" / "depot-fleet.yaml");
  s.sim.max_time = 30.0;
  const std::string serial = csv_with(s, nullptr);
  EXPECT_EQ(csv_with(s, nullptr), serial);
  const auto executor = io::make_parallel_executor(2);
  EXPECT_EQ(csv_with(s, executor.get()), serial);
}

TEST(Determinism, ThinnedRecordingKeepsTheMeasures) {
  const Scenario s = test::with_planner(test::thesis("swarm-sharing"), "swbfo", 2);
  Simulation full(s);
  Simulation thin(s, nullptr, {.record_every = 20});
  Simulation none(s, nullptr, {.record_every = 0});
  const Trace& a = full.run();
  const Trace& b = thin.run();
  const Trace& c = none.run();
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].path_length, b.robots[i].path_length);
    EXPECT_EQ(a.robots[i].path_length, c.robots[i].path_length);
    EXPECT_EQ(a.robots[i].min_clearance, c.robots[i].min_clearance);
    EXPECT_EQ(a.robots[i].status, c.robots[i].status);
    EXPECT_EQ(a.robots[i].end_time, c.robots[i].end_time);
    EXPECT_EQ(a.robots[i].steps + 1, a.robots[i].samples.size());
    EXPECT_EQ(c.robots[i].samples.size(), 2u);  // start and end only
    EXPECT_EQ(c.robots[i].samples.back().pose.position, a.robots[i].samples.back().pose.position);
    EXPECT_LE(b.robots[i].samples.size(), a.robots[i].samples.size() / 20 + 2);
    EXPECT_NEAR(a.robots[i].path_length, path_length(a.robots[i].samples), 1e-9);
  }
}

}  // namespace
}  // namespace forage
