// Issue 11.2: sensor.range is bounded, and at the bound a run costs what a run in the same
// world costs at any range beyond the world's extent.
#include <gtest/gtest.h>

#include "forage/error.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

Scenario far_sighted(const std::string& planner, double range) {
  Scenario s;
  s.name = "far-sighted";
  s.bounds = {{-20.0, -20.0}, {20.0, 20.0}};
  s.goal = Vec2{0.0, 15.0};
  s.obstacles = {Obstacle{.shape = Wall{.points = {{-5.0, 0.0}, {5.0, 0.0}}, .thickness = 0.5}, .velocity = {}}};
  s.robots = {{.name = "r1", .start = {0.0, -15.0}}, {.name = "r2", .start = {3.0, -15.0}}};
  s.planner.name = planner;
  s.sensor.range = range;
  s.sim.max_time = 5.0;
  validate(s);
  return s;
}

// Each tick once walked (2e6 / 16 m)^2 board cells at this range: a hang.
TEST(SensorRange, EveryPlannerRunsAtTheLargestRange) {
  for (const char* planner : {"apf", "bug2", "bfo", "swbfo", "tangentbug"}) {
    Simulation sim(far_sighted(planner, kMaxCoordinate));
    const Trace& t = sim.run();
    EXPECT_EQ(t.robots.size(), 2u) << planner;
  }
}

TEST(SensorRange, BeyondTheLimitIsAnError) {
  Scenario s = far_sighted("apf", 15.0);
  s.sensor.range = 1e15;
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sensor.range");
    EXPECT_EQ(std::string(e.what()), "too large to compute with: must be <= 1e+06, got 1e+15");
  }
}

}  // namespace
}  // namespace forage
