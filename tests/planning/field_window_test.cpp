// Issue 11.3: swbfo's field and line tests cost what the robot has seen, not the arena, and
// not the distance to a far goal.
#include <gtest/gtest.h>

#include <cmath>

#include "forage/planning/memory_map.hpp"
#include "forage/sim/simulation.hpp"
#include "forage/validation/validate.hpp"

namespace forage {
namespace {

TEST(FieldWindow, AFarGoalGetsABoundedFieldThatStillPointsAtIt) {
  // 3.6e6 cells a side between robot and goal: the whole box was 1e13 cells (bad_alloc).
  MemoryMap map({{-1e6, -1e6}, {1e6, 1e6}}, 0.5);
  GoalField field;
  const Vec2 robot{-9e5, -9e5}, goal{9e5, 9e5};
  field.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 30.0);
  EXPECT_TRUE(field.covers(robot));
  EXPECT_FALSE(field.covers(robot + Vec2{0.5 * GoalField::kMaxSide, 0.0}));
  // Sources on the cut sides hold their straight distance to the goal: the robot's value is
  // at least that, and the way down leads towards the goal.
  const double straight = distance(robot, goal);
  EXPECT_GE(field.at(robot), straight - 1.0);
  EXPECT_LE(field.at(robot), straight + 0.1 * GoalField::kMaxSide);
  const auto way = field.descent(robot, 50);
  ASSERT_EQ(way.size(), 50u);
  EXPECT_LT(distance(way.back(), goal), straight - 20.0);
  EXPECT_FALSE(field.near_cut(robot));
  // The box starts near the robot (the low sides are not cut) and is cut 704 cells on.
  EXPECT_TRUE(field.near_cut(robot + Vec2{0.8 * GoalField::kMaxSide * 0.5, 0.0}));
}

TEST(FieldWindow, SolidCutOffIsStillProvedInsideTheWindow) {
  // A ring of solid cells round the robot: no way out, whatever lies beyond the window.
  MemoryMap map({{-1e5, -1e5}, {1e5, 1e5}}, 0.5);
  const auto [cx, cy] = map.cell_of({0.0, 0.0});
  for (int k = -10; k <= 10; ++k) {
    for (const auto& [x, y] : {std::pair{cx + k, cy - 10}, {cx + k, cy + 10}, {cx - 10, cy + k}, {cx + 10, cy + k}}) {
      map.add(x, y, kMapSolid | kMapTight | kMapRoomy);
    }
  }
  GoalField field;
  field.compute(map, {9e4, 9e4}, {0.0, 0.0}, {}, FieldRule::Solid);
  EXPECT_TRUE(std::isinf(field.at({0.0, 0.0})));
}

TEST(FieldWindow, ALineToAFarGoalLooksOnlyAtKnownGround) {
  MemoryMap map({{-1e6, -1e6}, {1e6, 1e6}}, 0.05);
  const auto [x, y] = map.cell_of({10.0, 10.0});
  map.add(x, y, kMapSolid);
  EXPECT_FALSE(map.clear_line({0.0, 0.0}, {9e5, 9e5}, kMapSolid));  // 5e7 samples in all, a few here
  EXPECT_TRUE(map.clear_line({0.0, 1.0}, {9e5, 9e5 + 1.0}, kMapSolid));
  EXPECT_TRUE(map.clear_line({-9e5, 9e5}, {9e5, 9e5}, kMapSolid));
}

// The scenarios: a goal 2.5e6 m away, and an empty 10 km arena.
TEST(FieldWindow, SwbfoDrivesTowardsAFarGoal) {
  for (const double half : {1e6, 5e3}) {
    Scenario s;
    s.name = "far";
    s.bounds = {{-half, -half}, {half, half}};
    s.goal = Vec2{0.9 * half, 0.9 * half};
    s.robots = {{.name = "r1", .start = {-0.9 * half, -0.9 * half}}};
    s.sim.max_time = 10.0;
    validate(s);
    Simulation sim(s);
    const RobotTrace& r = sim.run().robots[0];
    EXPECT_EQ(r.status, RobotStatus::Timeout);
    EXPECT_GT(r.path_length, 15.0) << half;  // it moves, most of 2 m/s for 10 s
    EXPECT_LT(distance(r.samples.back().pose.position, *s.goal), distance(s.robots[0].start, *s.goal) - 15.0);
  }
}

}  // namespace
}  // namespace forage
