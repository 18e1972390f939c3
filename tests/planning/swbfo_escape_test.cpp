// swbfo beyond the thesis's scenarios: a start inside a pocket (no path to back up along), and
// the generated forest, trap and maze suites, over several seeds, without collisions.

#include <gtest/gtest.h>

#include "forage/generators/generators.hpp"
#include "forage/metrics/metrics.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

void expect_all_reach(const Scenario& base, std::uint64_t seeds) {
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const Scenario s = test::with_planner(base, "swbfo", seed);
    Simulation sim(s);
    const Trace& trace = sim.run();
    for (const Violation& v : check_physical_validity(s, sim.world(), trace)) {
      ADD_FAILURE() << s.name << " seed " << seed << " " << v.robot << " t=" << v.t << ": " << v.what;
    }
    for (const RobotTrace& r : trace.robots) {
      EXPECT_EQ(to_string(r.status), "reached") << s.name << " seed " << seed << " " << r.name;
    }
  }
}

TEST(SwbfoEscape, StartsInsideAPocketFacingItsBackWall) {
  // The robot starts 4 m from the closed end of a pocket that opens away from its goal: it has
  // no recorded path yet, so it backs up along the longest free line its sensor shows.
  Scenario s;
  s.name = "start-in-pocket";
  s.bounds = {{-40.0, -40.0}, {40.0, 60.0}};
  s.goal = Vec2{0.0, 45.0};
  s.obstacles.push_back({Wall{{{-5.0, -8.0}, {-5.0, 4.0}, {5.0, 4.0}, {5.0, -8.0}}, 1.0}, {}});
  s.robots.push_back({.name = "r1", .start = {0.0, 0.0}});
  validate(s);
  expect_all_reach(s, 10);
}

TEST(SwbfoEscape, ACrowdSwapsSidesWithoutSeedingVirtualObstacles) {
  // Twelve robots on a circle, each bound for the opposite point: they jam in the middle. A jam
  // of robots clears as they move; it must not be marked with virtual obstacles.
  Scenario s;
  s.name = "crowd-swap";
  s.bounds = {{-50.0, -50.0}, {50.0, 50.0}};
  for (int i = 0; i < 12; ++i) {
    const Vec2 p = from_angle(2.0 * 3.14159265358979323846 * i / 12.0) * 30.0;
    s.robots.push_back({.name = "r" + std::to_string(i), .start = p, .goal = -p});
  }
  validate(s);
  expect_all_reach(s, 5);
  Simulation sim(test::with_planner(s, "swbfo", 1));
  EXPECT_TRUE(sim.run().virtual_obstacles.empty());
}

TEST(SwbfoEscape, TheThesisMethodCrossesADenseSwarm) {
  // The swarm benchmark's world at 100 robots, each bound for a goal of its own, under its own
  // planner, swbfo memory 0. The robots ahead of a robot, a few metres off, leave it no
  // admissible candidate long before any is near: counted as a trap, each such jam sent it back
  // along its path with a virtual obstacle, and 36-53% of each world timed out. As traffic,
  // waited for or given way to, 3-13% do (sixteenth pass, PERFORMANCE.md). At least 80% of
  // every world must reach, and none may collide.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Scenario s = generate_swarm(seed, 100);
    Simulation sim(s);
    const Trace& trace = sim.run();
    for (const Violation& v : check_physical_validity(s, sim.world(), trace)) {
      ADD_FAILURE() << s.name << " " << v.robot << " t=" << v.t << ": " << v.what;
    }
    std::size_t reached = 0;
    for (const RobotTrace& r : trace.robots) {
      reached += r.status == RobotStatus::Reached ? 1 : 0;
      EXPECT_NE(r.status, RobotStatus::Collided) << s.name << " " << r.name;
    }
    EXPECT_GE(reached, 80u) << s.name;
  }
}

TEST(SwbfoEscape, ThreeRobotsThroughACombOfPockets) {
  Scenario s;
  s.name = "comb";
  s.bounds = {{-60.0, -60.0}, {60.0, 100.0}};
  s.goal = Vec2{0.0, 90.0};
  s.obstacles.push_back({Wall{{{-30.0, 20.0}, {30.0, 20.0}}, 1.0}, {}});
  for (double x = -30.0; x <= 30.0; x += 10.0) s.obstacles.push_back({Wall{{{x, 20.0}, {x, 5.0}}, 1.0}, {}});
  s.robots = {{.name = "r1", .start = {3.0, -50.0}}, {.name = "r2", .start = {-8.0, -55.0}},
              {.name = "r3", .start = {12.0, -58.0}}};
  validate(s);
  expect_all_reach(s, 5);
}

TEST(SwbfoEscape, GeneratedForestTrapAndMazeSuites) {
  // Mazes too: with its memory map swbfo solves them (the thesis's method timed out in each).
  for (const char* name : {"forest-1", "forest-2", "forest-3", "traps-1", "traps-2", "traps-3", "maze-1", "maze-2", "maze-3"}) {
    expect_all_reach(io::load_scenario(test::source_dir() / "scenarios" / "suites" / (std::string(name) + ".yaml")), 10);
  }
}

}  // namespace
}  // namespace forage
