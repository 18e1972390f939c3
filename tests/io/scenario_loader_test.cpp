#include "forage/io/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <variant>

namespace forage::io {
namespace {

// The one-line message parse_scenario rejects text with, or a note that it did not.
std::string error_of(std::string_view text) {
  std::string message;
  try {
    parse_scenario(text, "f.yaml");
    return "accepted";
  } catch (const ScenarioError& e) {
    message = e.what();
  } catch (const std::exception& e) {
    return std::string("escaped: ") + e.what();
  }
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

// Syntax: what the loader itself rejects.

TEST(ScenarioLoader, MalformedYaml) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 10\nrobots: []\n"),
            "f.yaml:3:7: invalid yaml: end of sequence flow not found");
}

TEST(ScenarioLoader, EmptyFile) {
  EXPECT_EQ(error_of(""), "f.yaml: empty file: expected a map with name, bounds and robots");
  EXPECT_EQ(error_of("# nothing but a comment\n"),
            "f.yaml: empty file: expected a map with name, bounds and robots");
}

TEST(ScenarioLoader, TopLevelList) {
  EXPECT_EQ(error_of("- name: a\n- bounds: [0, 0, 1, 1]\n"),
            "f.yaml:1:1: the top level must be a map with name, bounds and robots, got a list of 2");
}

TEST(ScenarioLoader, MissingName) {
  EXPECT_EQ(error_of("bounds: [0, 0, 10, 10]\nrobots: [{name: r1, start: [1, 1]}]\n"),
            "f.yaml:1:1: name: required key is missing");
}

TEST(ScenarioLoader, MissingBounds) {
  EXPECT_EQ(error_of("name: a\nrobots: [{name: r1, start: [1, 1]}]\n"),
            "f.yaml:1:1: bounds: required key is missing (only a grid can stand in for it)");
}

TEST(ScenarioLoader, MissingRobots) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 10, 10]\ngoal: [5, 5]\n"),
            "f.yaml:1:1: robots: required key is missing");
}

TEST(ScenarioLoader, UnknownTopLevelKey) {
  EXPECT_EQ(error_of("nmae: a\nbounds: [0, 0, 10, 10]\nrobots: []\n"),
            "f.yaml:1:1: nmae: unknown key (did you mean 'name'?)");
  EXPECT_EQ(error_of("name: a\nrobtos: []\n"), "f.yaml:2:1: robtos: unknown key (did you mean 'robots'?)");
}

TEST(ScenarioLoader, UnknownObstacleKey) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
obstacles:
  - {type: circle, center: [5, 5], radus: 1}
robots: [{name: r1, start: [1, 1], goal: [9, 9]}]
)"),
            "f.yaml:4:36: obstacles[0].radus: unknown key for a circle (did you mean 'radius'?)");
  // A key of another obstacle type is still unknown here.
  EXPECT_EQ(
      error_of(R"(name: a
bounds: [0, 0, 10, 10]
obstacles:
  - {type: wall, points: [[1, 5], [9, 5]], radius: 1}
robots: [{name: r1, start: [1, 1], goal: [9, 9]}]
)"),
      "f.yaml:4:44: obstacles[0].radius: unknown key for a wall (known: type, points, thickness, velocity)");
}

TEST(ScenarioLoader, UnknownRobotKey) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
robot: {radius: 0.5, wheelbase: 0.4}
)"),
            "f.yaml:5:22: robot.wheelbase: unknown key (did you mean 'wheel_base'?)");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots:
  - {name: r1, start: [1, 1], heading: 0}
)"),
            "f.yaml:5:31: robots[0].heading: unknown key for a robot (known: name, start, yaw, goal)");
}

TEST(ScenarioLoader, UnknownSimKey) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim:
  dt: 0.1
  max_tme: 100
)"),
            "f.yaml:7:3: sim.max_tme: unknown key (did you mean 'max_time'?)");
}

TEST(ScenarioLoader, DuplicateKey) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim:
  dt: 0.1
  dt: 0.2
)"),
            "f.yaml:7:3: sim.dt: duplicate key (first given at line 6)");
}

TEST(ScenarioLoader, WrongType) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: circle, center: [5, 5], radius: big}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:44: obstacles[0].radius: must be a number, got 'big'");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {dt: "0.1"}
)"),
            "f.yaml:5:11: sim.dt: must be a number, got the quoted string '0.1'");
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots: r1\n"),
            "f.yaml:4:9: robots: must be a list of robots, got 'r1'");
  EXPECT_EQ(error_of("name: [a, b]\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots: []\n"),
            "f.yaml:1:7: name: must be a string, got a list of 2");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
swarm: {share: maybe}
)"),
            "f.yaml:5:16: swarm.share: must be true or false, got 'maybe'");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {seed: -1}
)"),
            "f.yaml:5:13: sim.seed: must be a non-negative integer, got -1");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {seed: 1.5}
)"),
            "f.yaml:5:13: sim.seed: must be a non-negative integer, got 1.5");
}

TEST(ScenarioLoader, BoundsWithThreeNumbers) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 10]\nrobots: []\n"),
            "f.yaml:2:9: bounds: must be a list of 4 numbers [xmin, ymin, xmax, ymax], got a list of 3");
}

TEST(ScenarioLoader, PointWithThreeCoordinates) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 10, 10]\ngoal: [9, 9, 0]\nrobots: []\n"),
            "f.yaml:3:7: goal: must be a point [x, y], got a list of 3");
}

TEST(ScenarioLoader, NaN) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, .nan, 10, 10]\nrobots: []\n"),
            "f.yaml:2:13: bounds[1]: must be a finite number, got .nan");
}

TEST(ScenarioLoader, Inf) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {max_time: .inf}
)"),
            "f.yaml:5:17: sim.max_time: must be a finite number, got .inf");
}

TEST(ScenarioLoader, UnknownObstacleType) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: box, center: [5, 5]}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:12: obstacles[0].type: unknown obstacle type 'box' (known: circle, wall, polygon, grid)");
}

// Semantics: what validate() rejects, located in the file by its key path.

TEST(ScenarioLoader, InvertedBounds) {
  EXPECT_EQ(error_of("name: a\nbounds: [10, 0, 0, 10]\nrobots: []\n"),
            "f.yaml:2:9: bounds: xmin must be < xmax, got xmin 10, xmax 0");
}

TEST(ScenarioLoader, HugeBounds) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 1e7, 10]\nrobots: []\n"),
            "f.yaml:2:9: bounds: too large to compute with: every |coordinate| must be <= 1e+06, got [0, 0, "
            "1e+07, 10]");
}

TEST(ScenarioLoader, ZeroRadius) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: circle, center: [5, 5], radius: 0}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:44: obstacles[0].radius: must be > 0, got 0");
}

TEST(ScenarioLoader, NegativeRadius) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - type: circle
    center: [5, 5]
    radius: -1
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:7:13: obstacles[0].radius: must be > 0, got -1");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
robot: {radius: -0.5}
)"),
            "f.yaml:5:17: robot.radius: must be > 0, got -0.5");
}

TEST(ScenarioLoader, ZeroThickness) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: wall, points: [[2, 5], [8, 5]], thickness: 0}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:55: obstacles[0].thickness: must be > 0, got 0");
}

TEST(ScenarioLoader, NegativeSpeed) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
robot: {max_wheel_speed: -2}
)"),
            "f.yaml:5:26: robot.max_wheel_speed: must be > 0, got -2");
}

TEST(ScenarioLoader, ZeroDt) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {dt: 0}
)"),
            "f.yaml:5:11: sim.dt: must be > 0, got 0");
}

TEST(ScenarioLoader, NegativeMaxTime) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {max_time: -5}
)"),
            "f.yaml:5:17: sim.max_time: must be > 0, got -5");
}

TEST(ScenarioLoader, DtLongerThanMaxTime) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
sim: {dt: 2, max_time: 1}
)"),
            "f.yaml:5:11: sim.dt: must be <= sim.max_time (1), got 2");
}

TEST(ScenarioLoader, PolygonWithTwoPoints) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: polygon, points: [[4, 4], [6, 6]]}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:29: obstacles[0].points: a polygon needs at least 3 points, got 2");
}

TEST(ScenarioLoader, DegeneratePolygon) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: polygon, points: [[4, 4], [5, 5], [6, 6]]}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:29: obstacles[0].points: polygon is degenerate: its points enclose zero area");
}

TEST(ScenarioLoader, SelfCrossingPolygon) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: polygon, points: [[2, 2], [6, 2], [2, 5], [5, 6]]}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:29: obstacles[0].points: polygon is not simple: edge 1-2 meets edge 3-0");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: polygon, points: [[2, 2], [6, 2], [6, 6], [2, 2]]}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:29: obstacles[0].points: the last point repeats the first: a polygon closes by itself, "
            "drop the last point");
}

TEST(ScenarioLoader, WallWithOnePoint) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: wall, points: [[4, 4]]}
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:5:26: obstacles[0].points: a wall needs at least 2 points, got 1");
}

TEST(ScenarioLoader, UnknownPlannerName) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
planner: {name: astar}
)"),
            "f.yaml:5:17: planner.name: unknown planner 'astar' (known: apf, bfo, swbfo, bug2, tangentbug)");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
planner: {k_att: 1}
)"),
            "f.yaml:5:10: planner.name: required key is missing");
}

TEST(ScenarioLoader, BadPlannerParameter) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
planner:
  name: apf
  k_att: -1
)"),
            "f.yaml:7:10: planner.k_att: must be > 0, got -1");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
planner: {name: apf, k_atr: 1}
)"),
            "f.yaml:5:29: planner.k_atr: unknown parameter 'k_atr' for planner 'apf' (known: k_att, k_rep, "
            "d0, step, stuck_window, stuck_distance)");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
planner: {name: apf, k_att: fast}
)"),
            "f.yaml:5:29: planner.k_att: must be a number or a boolean, got 'fast'");
}

TEST(ScenarioLoader, NoRobots) {
  EXPECT_EQ(error_of("name: a\nbounds: [0, 0, 10, 10]\nrobots: []\n"),
            "f.yaml:3:9: robots: must list at least one robot, got none");
}

TEST(ScenarioLoader, DuplicateRobotNames) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots:
  - {name: r1, start: [1, 1]}
  - {name: r1, start: [3, 1]}
)"),
            "f.yaml:6:12: robots[1].name: duplicate name 'r1', already used by robots[0]");
}

TEST(ScenarioLoader, NoGoal) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
robots:
  - {name: r1, start: [1, 1], goal: [9, 9]}
  - {name: r2, start: [3, 1]}
)"),
            "f.yaml:5:5: robots[1].goal: no goal: give robots[1].goal or a top-level goal");
}

TEST(ScenarioLoader, StartOutsideBounds) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots:
  - {name: r1, start: [12, 1]}
)"),
            "f.yaml:5:23: robots[0].start: outside the bounds [0, 0, 10, 10], got (12, 1)");
}

TEST(ScenarioLoader, GoalOutsideBounds) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 19]
robots: [{name: r1, start: [1, 1]}]
)"),
            "f.yaml:3:7: goal: outside the bounds [0, 0, 10, 10], got (9, 19)");
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
robots:
  - {name: r1, start: [1, 1], goal: [-1, 5]}
)"),
            "f.yaml:4:37: robots[0].goal: outside the bounds [0, 0, 10, 10], got (-1, 5)");
}

TEST(ScenarioLoader, StartInsideCircle) {
  EXPECT_EQ(
      error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: circle, center: [5, 5], radius: 2}
robots:
  - {name: r1, start: [5, 6]}
)"),
      "f.yaml:7:23: robots[0].start: robot body overlaps obstacles[0] at t = 0: the start is inside it");
  // Outside the circle but within a body radius of it.
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: circle, center: [5, 5], radius: 2}
robots:
  - {name: r1, start: [7.25, 5]}
)"),
            "f.yaml:7:23: robots[0].start: robot body overlaps obstacles[0] at t = 0: the start is 0.25 m "
            "from its surface, robot radius 0.5 m");
}

TEST(ScenarioLoader, StartInsideWall) {
  EXPECT_EQ(
      error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: circle, center: [9, 1], radius: 0.5}
  - {type: wall, points: [[1, 5], [9, 5]], thickness: 1}
robots:
  - {name: r1, start: [5, 5.25]}
)"),
      "f.yaml:8:23: robots[0].start: robot body overlaps obstacles[1] at t = 0: the start is inside it");
}

TEST(ScenarioLoader, StartInsidePolygon) {
  EXPECT_EQ(
      error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
obstacles:
  - {type: polygon, points: [[2, 2], [6, 2], [6, 6], [2, 6]]}
robots:
  - {name: r1, start: [1, 1], goal: [9, 1]}
  - {name: r2, start: [4, 4]}
)"),
      "f.yaml:8:23: robots[1].start: robot body overlaps obstacles[0] at t = 0: the start is inside it");
}

TEST(ScenarioLoader, RobotsOverlapAtStart) {
  EXPECT_EQ(error_of(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots:
  - {name: r1, start: [1, 1]}
  - {name: r2, start: [1.6, 1]}
)"),
            "f.yaml:6:23: robots[1].start: robot body overlaps robots[0] ('r1'): starts 0.6 m apart, bodies "
            "need 1 m");
}

TEST(ScenarioLoader, MissingFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "forage-no-such-scenario.yaml";
  std::filesystem::remove(path);
  try {
    load_scenario(path);
    FAIL() << "accepted a missing file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.what(), path.string() + ": no such file");
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(ScenarioLoader, DirectoryIsNotAFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  try {
    load_scenario(dir);
    FAIL() << "accepted a directory";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.what(), dir.string() + ": is a directory, not a file");
  }
}

TEST(ScenarioLoader, ErrorParts) {
  try {
    parse_scenario("name: a\nbounds: [0, 0, 10, 10]\nrobots: []\n", "f.yaml");
    FAIL() << "accepted no robots";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "f.yaml");
    EXPECT_EQ(e.field(), "robots");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 9);
    EXPECT_EQ(e.message(), "must list at least one robot, got none");
  }
}

// Acceptance.

TEST(ScenarioLoader, FullFile) {
  const Scenario s = parse_scenario(R"(name: s2-u-shape
description: a U-shaped trap
bounds: [-10, -5, 40, 30]
goal: [30, 20]
obstacles:
  - {type: circle, center: [10, 10], radius: 2.5, velocity: [0.5, -0.25]}
  - {type: wall, points: [[0, 0], [5, 0], [5, 5]], thickness: 0.5}
  - {type: wall, points: [[20, 0], [20, 8]]}
  - type: polygon
    points: [[15, 15], [18, 15], [18, 18]]
robots:
  - {name: r1, start: [-5, 2], yaw: 1.5708, goal: [35, 25]}
  - {name: r2, start: [-5, 8]}
robot: {radius: 0.4, wheel_base: 0.3, max_wheel_speed: 1.5, max_wheel_accel: 3}
sensor: {range: 12}
planner: {name: apf, k_att: 2.0, d0: 3, step: 0.5}
swarm: {share: false, comm_range: 25, latency: 0.2}
sim: {dt: 0.1, max_time: 300, goal_tolerance: 1.5, seed: 42}
)",
                                    "full.yaml");
  EXPECT_EQ(s.name, "s2-u-shape");
  EXPECT_EQ(s.description, "a U-shaped trap");
  EXPECT_EQ(s.bounds.min, (Vec2{-10, -5}));
  EXPECT_EQ(s.bounds.max, (Vec2{40, 30}));
  ASSERT_TRUE(s.goal.has_value());
  EXPECT_EQ(*s.goal, (Vec2{30, 20}));

  ASSERT_EQ(s.obstacles.size(), 4u);
  const auto& circle = std::get<Circle>(s.obstacles[0].shape);
  EXPECT_EQ(circle.center, (Vec2{10, 10}));
  EXPECT_EQ(circle.radius, 2.5);
  EXPECT_EQ(s.obstacles[0].velocity, (Vec2{0.5, -0.25}));
  const auto& wall = std::get<Wall>(s.obstacles[1].shape);
  EXPECT_EQ(wall.points, (std::vector<Vec2>{{0, 0}, {5, 0}, {5, 5}}));
  EXPECT_EQ(wall.thickness, 0.5);
  EXPECT_EQ(s.obstacles[1].velocity, (Vec2{0, 0}));
  EXPECT_EQ(std::get<Wall>(s.obstacles[2].shape).thickness, 1.0);  // default
  const auto& polygon = std::get<Polygon>(s.obstacles[3].shape);
  EXPECT_EQ(polygon.points, (std::vector<Vec2>{{15, 15}, {18, 15}, {18, 18}}));

  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].name, "r1");
  EXPECT_EQ(s.robots[0].start, (Vec2{-5, 2}));
  EXPECT_EQ(s.robots[0].yaw, 1.5708);
  EXPECT_EQ(s.robots[0].goal, (Vec2{35, 25}));
  EXPECT_EQ(s.robots[1].name, "r2");
  EXPECT_FALSE(s.robots[1].yaw.has_value());
  EXPECT_FALSE(s.robots[1].goal.has_value());
  EXPECT_EQ(s.goal_of(0), (Vec2{35, 25}));
  EXPECT_EQ(s.goal_of(1), (Vec2{30, 20}));
  EXPECT_EQ(s.yaw_of(0), 1.5708);
  EXPECT_DOUBLE_EQ(s.yaw_of(1), std::atan2(12.0, 35.0));

  EXPECT_EQ(s.robot.radius, 0.4);
  EXPECT_EQ(s.robot.wheel_base, 0.3);
  EXPECT_EQ(s.robot.max_wheel_speed, 1.5);
  EXPECT_EQ(s.robot.max_wheel_accel, 3.0);
  EXPECT_EQ(s.sensor.range, 12.0);
  EXPECT_EQ(s.planner.name, "apf");
  using Params = std::vector<std::pair<std::string, double>>;
  EXPECT_EQ(s.planner.params, (Params{{"k_att", 2.0}, {"d0", 3.0}, {"step", 0.5}}));  // file order
  EXPECT_FALSE(s.swarm.share);
  EXPECT_EQ(s.swarm.comm_range, 25.0);
  EXPECT_EQ(s.swarm.latency, 0.2);
  EXPECT_EQ(s.sim.dt, 0.1);
  EXPECT_EQ(s.sim.max_time, 300.0);
  EXPECT_EQ(s.sim.goal_tolerance, 1.5);
  EXPECT_EQ(s.sim.seed, 42u);

  const World world = make_world(s);
  EXPECT_EQ(world.obstacles().size(), 4u);
  EXPECT_EQ(world.bounds().max, (Vec2{40, 30}));
}

TEST(ScenarioLoader, Defaults) {
  const Scenario s = parse_scenario(R"(name: minimal
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
)",
                                    "min.yaml");
  EXPECT_EQ(s.description, "");
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.robot.radius, 0.5);
  EXPECT_EQ(s.robot.wheel_base, 0.5);
  EXPECT_EQ(s.robot.max_wheel_speed, 2.0);
  EXPECT_EQ(s.robot.max_wheel_accel, 4.0);
  EXPECT_EQ(s.sensor.range, 15.0);
  EXPECT_EQ(s.planner.name, PlannerConfig{}.name);
  EXPECT_TRUE(s.planner.params.empty());
  EXPECT_TRUE(s.swarm.share);
  EXPECT_FALSE(s.swarm.comm_range.has_value());
  EXPECT_EQ(s.swarm.latency, 0.0);
  EXPECT_EQ(s.sim.dt, 0.05);
  EXPECT_EQ(s.sim.max_time, 600.0);
  EXPECT_FALSE(s.sim.goal_tolerance.has_value());
  EXPECT_EQ(s.goal_tolerance(), 2.0);  // 4 radii of the default 0.5 m robot
  EXPECT_EQ(s.sim.seed, 1u);
  EXPECT_DOUBLE_EQ(s.yaw_of(0), std::atan2(8.0, 8.0));
}

TEST(ScenarioLoader, NullCommRangeIsUnlimitedAndBooleansAreNumbers) {
  const Scenario s = parse_scenario(R"(name: a
bounds: [0, 0, 10, 10]
goal: [9, 9]
robots: [{name: r1, start: [1, 1]}]
planner: {name: apf, k_rep: 2, stuck_window: true}
swarm: {comm_range: null}
)",
                                    "f.yaml");
  EXPECT_FALSE(s.swarm.comm_range.has_value());
  using Params = std::vector<std::pair<std::string, double>>;
  EXPECT_EQ(s.planner.params, (Params{{"k_rep", 2.0}, {"stuck_window", 1.0}}));
}

}  // namespace
}  // namespace forage::io
