// Issue 11.3: swbfo's field and line tests cost what the robot has seen, not the arena, and
// not the distance to a far goal.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(FieldWindow, APlannedWayLeavesACutBoxOnlyTowardsTheGoal) {
  // A goal 200 m north and 20 m east: the box round robot and goal is cut round the robot, at
  // its top (the goal lies beyond) and at its east side (the goal does not). A solid wall across
  // the whole box north of the robot: the planned field has no way, since a way out of the
  // east side at its octile bound would ignore the wall it must still pass; the optimistic
  // Solid field, which proves a goal cut off, keeps every cut side.
  MemoryMap map({{-300.0, -300.0}, {300.0, 300.0}}, 0.25);
  const Vec2 robot{0.0, 0.0}, goal{20.0, 200.0};
  const auto [wx, wy] = map.cell_of({0.0, 10.0});
  for (std::int32_t x = wx - 400; x <= wx + 400; ++x) map.add(x, wy, kMapSolid | kMapTight | kMapRoomy);
  GoalField plan;
  plan.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 30.0);
  ASSERT_TRUE(plan.covers(robot));
  EXPECT_FALSE(plan.covers(robot + Vec2{35.0, 0.0}));
  EXPECT_TRUE(plan.near_cut(robot + Vec2{25.0, 0.0}));  // the east side is cut
  EXPECT_TRUE(std::isinf(plan.at(robot)));
  GoalField solid;
  solid.compute(map, goal, robot, {}, FieldRule::Solid, 3.0, 4.0, 16.0, 30.0);
  EXPECT_TRUE(std::isfinite(solid.at(robot)));
  // Without the wall the planned way leads north.
  const MemoryMap open({{-300.0, -300.0}, {300.0, 300.0}}, 0.25);
  plan.compute(open, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 30.0);
  const auto way = plan.descent(robot, 40);
  ASSERT_EQ(way.size(), 40u);
  EXPECT_GT(way.back().y, 9.0);
}

// Issue 14.4's coarse field: a box cut round the robot knows, through the values of its cut
// sides, the walls known beyond it. A wall 40 m north of the box, across the way to a goal
// 200 m north, runs 60 m to one side and 100 m to the other: the field leads to its nearer
// end, and the robot's value holds the detour round it, which the octile bound (the straight
// 200 m) did not.
TEST(FieldWindow, ACutBoxKnowsTheWallsBeyondIt) {
  for (const double side : {1.0, -1.0}) {
    MemoryMap map({{-300.0, -300.0}, {300.0, 300.0}}, 0.25);
    const Vec2 robot{0.0, 0.0}, goal{0.0, 200.0};
    for (double x = -100.0; x <= 60.0; x += 0.1) {
      const auto [ix, iy] = map.cell_of({side * x, 50.0});
      map.add(ix, iy, kMapSolid | kMapTight | kMapRoomy);
    }
    GoalField field;
    field.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 10.0, 1.0, true);
    ASSERT_TRUE(field.covers(robot));
    ASSERT_FALSE(field.covers({0.0, 30.0}));  // the wall lies beyond the box
    // Round the nearer end, in the grid's metric (eight directions, as the field's values):
    // 81 m to it and 175 m on, 55 m more than straight; within the blocks' grain (2 m).
    auto octile = [](Vec2 a, Vec2 b) {
      const double dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
      return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
    };
    const double round = octile(robot, {60.0, 50.0}) + octile({60.0, 50.0}, goal);
    EXPECT_GT(field.at(robot), round - 4.0) << side;
    EXPECT_LT(field.at(robot), round + 4.0) << side;
    // Downhill towards the nearer end.
    EXPECT_LT(field.at(robot + Vec2{side * 5.0, 0.0}), field.at(robot + Vec2{-side * 5.0, 0.0}) - 5.0) << side;
    // Without walls_beyond, the cut side holds the octile bound: the straight 200 m (at the
    // grid's grain), and no side is preferred.
    GoalField blind;
    blind.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 10.0, 1.0);
    EXPECT_LT(blind.at(robot), 200.5);
    EXPECT_NEAR(blind.at(robot + Vec2{5.0, 0.0}), blind.at(robot + Vec2{-5.0, 0.0}), 1e-9);
    // The Solid field, which proves a goal cut off, keeps the octile bound.
    GoalField solid;
    solid.compute(map, goal, robot, {}, FieldRule::Solid, 3.0, 4.0, 16.0, 10.0, 1.0, true);
    EXPECT_LT(solid.at(robot), 200.5);
  }
}

TEST(FieldWindow, BlockFlagsAreTheOrOfTheirCells) {
  std::mt19937_64 rng(7);
  MemoryMap map({{0.0, 0.0}, {100.0, 60.0}}, 0.25);
  MapLayer layer;
  std::uniform_int_distribution<std::int32_t> x(0, map.width() - 1), y(0, map.height() - 1), bit(0, 4);
  for (int k = 0; k < 300; ++k) {
    map.add(x(rng), y(rng), static_cast<std::uint8_t>(1 << bit(rng)));
    layer.add({.ix = x(rng), .iy = y(rng), .flags = static_cast<std::uint8_t>(1 << bit(rng))});
  }
  map.set_overlay(&layer, static_cast<std::uint8_t>(~kMapClosed));
  for (const int log2 : {3, 4, 6}) {
    const std::int32_t b = 1 << log2, bx0 = 1, by0 = 0, bw = map.width() / b, bh = map.height() / b + 1;
    std::vector<std::uint8_t> got;
    map.block_flags(bx0, by0, bw, bh, log2, got);
    ASSERT_EQ(got.size(), static_cast<std::size_t>(bw * bh));
    for (std::int32_t by = 0; by < bh; ++by) {
      for (std::int32_t bx = 0; bx < bw; ++bx) {
        std::uint8_t want = 0;
        for (std::int32_t cy = (by0 + by) * b; cy < (by0 + by + 1) * b; ++cy) {
          for (std::int32_t cx = (bx0 + bx) * b; cx < (bx0 + bx + 1) * b; ++cx) {
            if (map.inside(cx, cy)) want |= map.flags(cx, cy);
          }
        }
        EXPECT_EQ(got[static_cast<std::size_t>(by * bw + bx)], want) << log2 << ": " << bx << ", " << by;
      }
    }
  }
}

// A wall across the way to a goal far enough off that the field's box is cut round the robot,
// in four arrangements: swbfo with its defaults goes round. Before the cut box's sides beside
// the robot stopped holding sources, the robot went back and forth along the first three walls
// until timeout; the fourth, square across a diagonal way with the robot at its middle, needed
// the window to grow when the robot makes no progress as well. Once it has grown, the cut sides
// take in the walls known beyond the box (the coarse field): the detours round the mirrored
// hook and the diagonal wall were 598 m and 743 m without it, 534 m and 547 m with it.
TEST(FieldWindow, AWallAcrossAFarGoalsWayIsGoneRound) {
  struct Case {
    const char* name;
    Vec2 start, goal;
    std::vector<Vec2> wall;
    double most;  // the longest path that passes [m]
  };
  const std::vector<Case> cases = {
      {"hook east", {0.0, -150.0}, {5.0, 150.0}, {{-90.0, 20.0}, {40.0, 20.0}, {40.0, 5.0}}, 450.0},
      {"hook west", {0.0, -150.0}, {-5.0, 150.0}, {{90.0, 20.0}, {-40.0, 20.0}, {-40.0, 5.0}}, 570.0},
      {"wall east", {-100.0, 0.0}, {200.0, 10.0}, {{30.0, -100.0}, {30.0, 50.0}}, 580.0},
      {"diagonal", {-20.0, -20.0}, {180.0, 180.0}, {{-60.0, 100.0}, {100.0, -60.0}}, 640.0},
  };
  for (const Case& c : cases) {
    Scenario s;
    s.name = "far-wall";
    s.bounds = {{-300.0, -300.0}, {300.0, 300.0}};
    s.goal = c.goal;
    s.obstacles = {{Wall{c.wall, 1.0}, {}}};
    s.robots = {{.name = "r1", .start = c.start}};
    s.sim.max_time = 600.0;
    validate(s);
    Simulation sim(s);
    const RobotTrace& r = sim.run().robots[0];
    EXPECT_EQ(r.status, RobotStatus::Reached) << c.name;
    EXPECT_LT(r.path_length, c.most) << c.name;
  }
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
