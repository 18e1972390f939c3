// TangentBug: the range scan against brute-force sphere tracing, the tangent graph's endpoints
// and the planner's modes on hand-built cases, and whole runs on every thesis scenario and every
// generated suite (forest, traps, maze): reached, no collision, physically valid.

#include "forage/planning/tangentbug.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "forage/metrics/metrics.hpp"
#include "forage/planning/registry.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

constexpr double kPi = 3.14159265358979323846;

SensedObstacle sensed(const Shape& shape, std::uint32_t id = 0, SensedKind kind = SensedKind::Obstacle) {
  return {kind, id, &shape, {}, {}, {}};
}

TEST(TangentBug, RayMeetsACapsuleWhereHandComputed) {
  // A disc of radius 1 at (5, 0): the ray along +x from the origin meets it at 4.
  EXPECT_NEAR(ray_capsule({0.0, 0.0}, {1.0, 0.0}, {{5.0, 0.0}, {5.0, 0.0}, 1.0}), 4.0, 1e-12);
  // A segment across the ray at x = 2, swept by 0.5: met at its side, 1.5.
  EXPECT_NEAR(ray_capsule({0.0, 0.0}, {1.0, 0.0}, {{2.0, -1.0}, {2.0, 1.0}, 0.5}), 1.5, 1e-12);
  // Past its end (y = 1.4 > 1): met on the round end, x = 2 + sqrt(0.25 - 0.16) = 2 - 0.3.
  EXPECT_NEAR(ray_capsule({0.0, 1.4}, {1.0, 0.0}, {{2.0, -1.0}, {2.0, 1.0}, 0.5}), 1.7, 1e-12);
  EXPECT_TRUE(std::isinf(ray_capsule({0.0, 2.0}, {1.0, 0.0}, {{2.0, -1.0}, {2.0, 1.0}, 0.5})));
  EXPECT_TRUE(std::isinf(ray_capsule({0.0, 0.0}, {-1.0, 0.0}, {{5.0, 0.0}, {5.0, 0.0}, 1.0})));  // behind
  // From inside: the way in is blocked at once, the way out is free.
  EXPECT_EQ(ray_capsule({0.0, 0.0}, {0.0, 1.0}, {{-3.0, 0.4}, {3.0, 0.4}, 1.0}), 0.0);
  EXPECT_TRUE(std::isinf(ray_capsule({0.0, 0.0}, {0.0, -1.0}, {{-3.0, 0.4}, {3.0, 0.4}, 1.0})));
}

/// Sphere tracing of the grown shapes with signed_distance: the slow, obvious scan.
double sphere_trace(std::span<const SensedObstacle> obstacles, Vec2 o, Vec2 u, double inflation, double range,
                    bool& settled) {
  settled = true;
  double t = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const double d = graph_clearance(obstacles, o + u * t) - inflation;
    if (d < 1e-10) return t;
    t += d;
    if (t >= range) return range;
  }
  settled = false;  // a grazing ray that has not made up its mind
  return t;
}

TEST(TangentBug, RangeScanMatchesSphereTracingOnRandomWorlds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-12.0, 12.0), size(0.3, 3.0);
  int compared = 0;
  for (int world = 0; world < 20; ++world) {
    std::vector<Shape> shapes;
    for (int k = 0; k < 6; ++k) {
      const Vec2 c{coord(rng), coord(rng)};
      switch (k % 3) {
        case 0: shapes.emplace_back(Circle{c, size(rng)}); break;
        case 1: shapes.emplace_back(Wall{{c, c + Vec2{size(rng) * 2.0, size(rng)}, c + Vec2{0.0, size(rng) * 3.0}}, 1.0}); break;
        default: shapes.emplace_back(Polygon{{c, c + Vec2{size(rng), 0.0}, c + Vec2{0.0, size(rng)}}}); break;
      }
    }
    std::vector<SensedObstacle> obstacles;
    for (std::size_t k = 0; k < shapes.size(); ++k) obstacles.push_back(sensed(shapes[k], static_cast<std::uint32_t>(k)));
    const double inflation = 1.25;
    if (graph_clearance(obstacles, {0.0, 0.0}) <= inflation) continue;  // the origin must be free
    const RangeScan scan = range_scan({0.0, 0.0}, obstacles, inflation, 180, 14.0, 0.3);
    for (int i = 0; i < scan.size(); ++i) {
      bool settled = false;
      const double expected = sphere_trace(obstacles, {0.0, 0.0}, scan.direction(i), inflation, 14.0, settled);
      if (!settled) continue;
      EXPECT_NEAR(scan.rho[static_cast<std::size_t>(i)], expected, 1e-6) << "world " << world << " ray " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(TangentBug, ADiscAheadHasTwoEndpointsAtItsTangents) {
  // Disc of radius 2 at 8 m, grown by 1.25: the tangents from the robot are at
  // asin(3.25 / 8) = 23.97 degrees either side of the goal direction, 7.31 m long.
  const Shape disc = Circle{{0.0, 8.0}, 2.0};
  const SensedObstacle obstacles[] = {sensed(disc)};
  const RangeScan scan = range_scan({0.0, 0.0}, obstacles, 1.25, 360, 14.0, kPi / 2);
  const std::vector<Endpoint> e = find_endpoints(scan, obstacles, 1.0);
  ASSERT_EQ(e.size(), 2u);
  const double tangent = std::asin(3.25 / 8.0);
  for (const Endpoint& p : e) {
    const double off = angle_of(p.point) - kPi / 2;  // from the goal direction, + to the left
    EXPECT_NEAR(std::abs(off), tangent, 2.0 * kPi / 360) << off;
    // The last ray that hits is up to one spacing inside the tangent, so short of the 7.31 m.
    EXPECT_LE(norm(p.point), std::sqrt(64.0 - 3.25 * 3.25) + 1e-9);
    EXPECT_GE(norm(p.point), 6.0);
    // Going round on the left leaves the disc on the right.
    EXPECT_EQ(p.obstacle_on_right, off > 0.0);
    EXPECT_GT(graph_clearance(obstacles, p.point), 1.25);  // just clear of the grown disc
  }
}

TEST(TangentBug, AWallSeenAtAGrazingAngleIsOneSurface) {
  // A wall 5 m ahead, longer than the range either way: the scan jumps only where the wall
  // leaves the range, not along it where neighbouring rays are far apart.
  const Shape wall = Wall{{{-40.0, 5.0}, {40.0, 5.0}}, 1.0};
  const SensedObstacle obstacles[] = {sensed(wall)};
  const RangeScan scan = range_scan({0.0, 0.0}, obstacles, 1.25, 360, 13.75, kPi / 2);
  const std::vector<Endpoint> e = find_endpoints(scan, obstacles, 1.0);
  ASSERT_EQ(e.size(), 2u);
  for (const Endpoint& p : e) EXPECT_NEAR(std::abs(p.point.x), std::sqrt(13.75 * 13.75 - 3.25 * 3.25), 0.6);
}

TEST(TangentBug, AGapBetweenTwoDiscsShowsItsEdges) {
  // Two discs side by side with a 4 m gap (1.5 m once grown): four endpoints, the two inner
  // ones on either side of the gap, leading through it with a disc on each hand.
  const Shape left = Circle{{-4.0, 8.0}, 2.0}, right = Circle{{4.0, 8.0}, 2.0};
  const SensedObstacle obstacles[] = {sensed(left, 0), sensed(right, 1)};
  const RangeScan scan = range_scan({0.0, 0.0}, obstacles, 1.25, 360, 14.0, kPi / 2);
  const std::vector<Endpoint> e = find_endpoints(scan, obstacles, 1.0);
  ASSERT_EQ(e.size(), 4u);
  int inner = 0;
  for (const Endpoint& p : e) {
    if (std::abs(p.point.x) < 2.0) {
      ++inner;
      EXPECT_EQ(p.obstacle_on_right, p.point.x > 0.0);
    }
  }
  EXPECT_EQ(inner, 2);
}

TEST(TangentBug, HeuristicAndReach) {
  EXPECT_DOUBLE_EQ(heuristic_distance({0.0, 0.0}, {3.0, 4.0}, {3.0, 10.0}), 11.0);
  // Nothing in view: the closest visible point is the range's end on the way to the goal.
  const RangeScan scan = range_scan({0.0, 0.0}, {}, 1.25, 360, 10.0, 0.0);
  const Reach r = closest_visible_point(scan, {20.0, 0.0});
  EXPECT_NEAR(r.distance, 10.0, 1e-9);
  EXPECT_EQ(r.ray, 0);
}

TEST(TangentBug, FollowsWithTheBoundaryOnTheChosenSide) {
  // Boundary below the robot at the wanted clearance: +x keeps it on the right, -x on the left.
  const Vec2 r = follow_direction_sided({0.0, 2.0}, {0.0, 0.0}, 1.5, 1.5, 1.0, true);
  const Vec2 l = follow_direction_sided({0.0, 2.0}, {0.0, 0.0}, 1.5, 1.5, 1.0, false);
  EXPECT_NEAR(r.x, 1.0, 1e-12);
  EXPECT_NEAR(l.x, -1.0, 1e-12);
  EXPECT_NEAR(r.y, 0.0, 1e-12);
  // Too far off: bent towards the boundary, 45 degrees at most.
  const Vec2 far = follow_direction_sided({0.0, 2.0}, {0.0, 0.0}, 6.5, 1.5, 1.0, false);
  EXPECT_NEAR(far.x, -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(far.y, -std::sqrt(0.5), 1e-12);
}

Observation observe(Vec2 p, Vec2 goal, std::span<const SensedObstacle> obstacles) {
  Observation obs;
  obs.pose = {p, 0.0};
  obs.goal = goal;
  obs.obstacles = obstacles;
  return obs;
}

TEST(TangentBug, HeadsForTheGoalInFreeSpace) {
  TangentBugPlanner planner({}, {});
  const PlanStep s = planner.step(observe({0.0, 0.0}, {0.0, 10.0}, {}));
  EXPECT_EQ(s.mode, "goal");
  EXPECT_NEAR(s.target.x, 0.0, 1e-12);
  EXPECT_NEAR(s.target.y, 1.0, 1e-12);
}

TEST(TangentBug, HeadsForATangentPastADiscOnItsWay) {
  const Shape disc = Circle{{0.2, 8.0}, 2.0};  // a little right of the line: pass on the left
  std::vector<SensedObstacle> obstacles{sensed(disc)};
  obstacles[0].surface = surface_point(obstacles[0], {0.0, 0.0});
  TangentBugPlanner planner({}, {});
  const PlanStep s = planner.step(observe({0.0, 0.0}, {0.0, 30.0}, obstacles));
  EXPECT_EQ(s.mode, "tangent");
  EXPECT_LT(s.target.x, -0.3);
  EXPECT_NEAR(norm(s.target), 1.0, 1e-9);
  EXPECT_FALSE(s.local_minimum);
}

TEST(TangentBug, FollowsAtTheBottomOfAPocket) {
  // Deep in a U open towards the robot, the goal beyond its back wall: every endpoint leads
  // back out, further from the goal. Coming down the pocket the heuristic rises: a local
  // minimum, and the robot follows the wall.
  const Shape u = Wall{{{-5.0, 0.0}, {-5.0, 10.0}, {5.0, 10.0}, {5.0, 0.0}}, 1.0};
  std::vector<SensedObstacle> obstacles{sensed(u)};
  TangentBugPlanner planner({}, {});
  bool minimum = false;
  std::string_view mode;
  for (double y = -12.0; y <= 6.0 && !minimum; y += 0.5) {
    obstacles[0].surface = surface_point(obstacles[0], {0.0, y});
    const PlanStep s = planner.step(observe({0.0, y}, {0.0, 40.0}, obstacles));
    minimum = s.local_minimum;
    mode = s.mode;
  }
  EXPECT_TRUE(minimum);
  EXPECT_EQ(mode, "follow");
}

TEST(TangentBug, WaitsForAHigherRobotAndGoesRoundALowerOne) {
  const Shape body = Circle{{0.0, 2.0}, 0.5};
  std::vector<SensedObstacle> obstacles{sensed(body, 3, SensedKind::Robot)};
  obstacles[0].surface = surface_point(obstacles[0], {0.0, 0.0});
  TangentBugPlanner low({}, {.robot_index = 1});
  EXPECT_EQ(low.step(observe({0.0, 0.0}, {0.0, 20.0}, obstacles)).mode, "wait");  // 3 > 1: wait
  TangentBugPlanner high({}, {.robot_index = 5});
  const PlanStep s = high.step(observe({0.0, 0.0}, {0.0, 20.0}, obstacles));  // 3 < 5: an obstacle
  EXPECT_NE(s.mode, "wait");
  EXPECT_GT(std::abs(s.target.x), 0.3);
}

TEST(TangentBug, ParametersAreReadAndChecked) {
  PlannerConfig c{.name = "tangentbug", .params = {{"step", 0.5}, {"rays", 720.0}}};
  EXPECT_NO_THROW(validate_planner(c));
  c.params = {{"rays", 4.0}};
  try {
    validate_planner(c);
    FAIL() << "4 rays accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "planner.rays");
    EXPECT_STREQ(e.what(), "must be >= 8 and <= 3600, got 4");
  }
  c.params = {{"leave", 1.0}};
  EXPECT_THROW(validate_planner(c), InputError);
}

RunSummary run(const Scenario& base, const std::string& planner) {
  const Scenario s = test::with_planner(base, planner, 1);
  Simulation sim(s);
  const Trace& trace = sim.run();
  for (const Violation& v : check_physical_validity(s, sim.world(), trace)) {
    ADD_FAILURE() << s.name << " " << planner << " " << v.robot << " t=" << v.t << ": " << v.what;
  }
  return summarize(s, trace, 0.0);
}

std::vector<Scenario> every_scenario() {
  std::vector<Scenario> all;
  for (const auto& f : test::thesis_scenarios()) all.push_back(io::load_scenario(f));
  for (const char* name : {"forest-1", "forest-2", "forest-3", "traps-1", "traps-2", "traps-3", "maze-1", "maze-2",
                           "maze-3"}) {
    all.push_back(io::load_scenario(test::source_dir() / "scenarios" / "suites" / (std::string(name) + ".yaml")));
  }
  return all;
}

// `forage generate maze --seed 62 --size 8`, copied: the start room holds a free-standing wall.
// Following the room's boundary used to jump to that wall (the closest one on the followed side)
// and circle it for ever: d_followed began at what the start point could reach, which nothing on
// the island beats. It timed out at 600 s; now it is out of the room in under a minute.
constexpr const char* kMaze62 = R"(name: maze-62
description: "Generated: forage generate maze --seed 62 --size 8. A maze of 6 m corridors with loops, from the bottom-left cell to the top-right one."
bounds: [-26, -26, 26, 26]
goal: [21, 21]
obstacles:
  - {type: wall, points: [[-24, -24], [24, -24], [24, 24], [-24, 24], [-24, -24]], thickness: 1}
  - {type: wall, points: [[-18, -18], [-12, -18]], thickness: 1}
  - {type: wall, points: [[6, -18], [18, -18]], thickness: 1}
  - {type: wall, points: [[-18, -12], [-6, -12]], thickness: 1}
  - {type: wall, points: [[0, -12], [12, -12]], thickness: 1}
  - {type: wall, points: [[-12, -6], [-6, -6]], thickness: 1}
  - {type: wall, points: [[12, -6], [24, -6]], thickness: 1}
  - {type: wall, points: [[-18, 0], [6, 0]], thickness: 1}
  - {type: wall, points: [[12, 0], [18, 0]], thickness: 1}
  - {type: wall, points: [[-24, 6], [-18, 6]], thickness: 1}
  - {type: wall, points: [[-6, 6], [0, 6]], thickness: 1}
  - {type: wall, points: [[6, 6], [18, 6]], thickness: 1}
  - {type: wall, points: [[-18, 12], [-6, 12]], thickness: 1}
  - {type: wall, points: [[0, 12], [12, 12]], thickness: 1}
  - {type: wall, points: [[-18, 18], [-12, 18]], thickness: 1}
  - {type: wall, points: [[-6, 18], [6, 18]], thickness: 1}
  - {type: wall, points: [[12, 18], [18, 18]], thickness: 1}
  - {type: wall, points: [[-18, -12], [-18, 0]], thickness: 1}
  - {type: wall, points: [[-18, 6], [-18, 12]], thickness: 1}
  - {type: wall, points: [[-12, 0], [-12, 6]], thickness: 1}
  - {type: wall, points: [[-12, 12], [-12, 18]], thickness: 1}
  - {type: wall, points: [[-6, -24], [-6, -12]], thickness: 1}
  - {type: wall, points: [[-6, -6], [-6, 0]], thickness: 1}
  - {type: wall, points: [[-6, 6], [-6, 12]], thickness: 1}
  - {type: wall, points: [[0, -18], [0, -6]], thickness: 1}
  - {type: wall, points: [[0, 6], [0, 12]], thickness: 1}
  - {type: wall, points: [[6, -24], [6, -18]], thickness: 1}
  - {type: wall, points: [[6, -6], [6, 6]], thickness: 1}
  - {type: wall, points: [[6, 18], [6, 24]], thickness: 1}
  - {type: wall, points: [[12, -12], [12, -6]], thickness: 1}
  - {type: wall, points: [[12, 12], [12, 18]], thickness: 1}
  - {type: wall, points: [[18, -18], [18, -12]], thickness: 1}
  - {type: wall, points: [[18, 0], [18, 12]], thickness: 1}
robots:
  - {name: r1, start: [-21, -21]}
)";

TEST(TangentBug, LeavesTheIslandOfMaze62) {
  const Scenario s = io::parse_scenario(kMaze62, "maze-62.yaml");
  const RunSummary r = run(s, "tangentbug");
  ASSERT_EQ(r.robots.size(), 1u);
  EXPECT_EQ(to_string(r.robots[0].status), "reached");
  EXPECT_LT(r.robots[0].time, 300.0);
}

TEST(TangentBug, TheGuardTakesOffTheWayIntoANearWall) {
  // A wall 0.3 m from the body (below follow_distance / 2): a target straight into it is bent
  // to run along it, and a target along it is left alone.
  const Shape wall = Wall{{{-20.0, 1.3}, {20.0, 1.3}}, 1.0};  // surface at y = 0.8
  std::vector<SensedObstacle> obstacles{sensed(wall)};
  obstacles[0].surface = surface_point(obstacles[0], {0.0, 0.0});
  TangentBugPlanner planner({}, {});
  // The goal beyond the wall, straight up: whatever the mode, the step must not close in.
  const PlanStep s = planner.step(observe({0.0, 0.0}, {0.0, 30.0}, obstacles));
  EXPECT_LE(s.target.y, 1e-9) << s.mode << " " << s.target.x << " " << s.target.y;
}

TEST(TangentBug, ReachesTheGoalOnEveryThesisScenarioAndSuite) {
  // The planner has no randomness: one seed says it all.
  for (const Scenario& s : every_scenario()) {
    const RunSummary r = run(s, "tangentbug");
    for (const RobotSummary& robot : r.robots) {
      EXPECT_EQ(to_string(robot.status), "reached") << s.name << " " << robot.name;
    }
  }
}

TEST(TangentBug, DrivesShorterPathsThanBug2WhereItSeesFurther) {
  for (const char* name : {"forest-1", "traps-1", "maze-1"}) {
    const Scenario s = io::load_scenario(test::source_dir() / "scenarios" / "suites" / (std::string(name) + ".yaml"));
    EXPECT_LT(run(s, "tangentbug").robots[0].path_length, run(s, "bug2").robots[0].path_length) << name;
  }
  EXPECT_LT(run(test::thesis("s2-l-shape"), "tangentbug").robots[0].path_length,
            run(test::thesis("s2-l-shape"), "bug2").robots[0].path_length);
}

TEST(TangentBug, SameInputSameTrace) {
  const Scenario s = test::with_planner(test::thesis("swarm-sharing"), "tangentbug", 1);
  Simulation a(s), b(s);
  const Trace& ta = a.run();
  const Trace& tb = b.run();
  ASSERT_EQ(ta.robots.size(), tb.robots.size());
  for (std::size_t i = 0; i < ta.robots.size(); ++i) {
    EXPECT_EQ(ta.robots[i].path_length, tb.robots[i].path_length);
    EXPECT_EQ(ta.robots[i].end_time, tb.robots[i].end_time);
  }
}

}  // namespace
}  // namespace forage
