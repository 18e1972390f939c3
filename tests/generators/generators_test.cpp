// The scenario generators: every kind, over many seeds, validates, is solvable and is a pure
// function of its seed; the committed suites are what the generators make.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "forage/io/scenario_writer.hpp"
#include "forage/metrics/optimal_path.hpp"
#include "forage/generators/generators.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

constexpr GeneratorKind kKinds[] = {GeneratorKind::Forest, GeneratorKind::Traps, GeneratorKind::Maze};

std::string fmt_name(double scale, std::uint64_t seed) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "rooms-s%g-%llu", scale, static_cast<unsigned long long>(seed));
  return buf;
}

TEST(Generators, EveryKindValidatesAndIsSolvableOverTwentySeeds) {
  for (GeneratorKind kind : kKinds) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario s = generate(kind, seed);
      const std::string what = std::string(to_string(kind)) + " seed " + std::to_string(seed);
      EXPECT_NO_THROW(validate(s)) << what;
      EXPECT_EQ(s.name, std::string(to_string(kind)) + "-" + std::to_string(seed));
      ASSERT_EQ(s.robots.size(), 1u) << what;
      EXPECT_EQ(s.planner.name, PlannerConfig{}.name) << what;  // no planner section
      const auto path = shortest_path(s.bounds, s.obstacles, s.robots[0].start, s.goal_of(0), s.robot.radius);
      ASSERT_TRUE(path) << what;
      EXPECT_TRUE(optimal_length(s, 0)) << what;
      // The file reads back to a scenario that validates, with the same text.
      const std::string text = io::scenario_yaml(s);
      const Scenario back = io::parse_scenario(text, what);
      EXPECT_EQ(io::scenario_yaml(back), text) << what;
      EXPECT_EQ(back.obstacles.size(), s.obstacles.size()) << what;
      if (kind == GeneratorKind::Traps) {
        // The pockets lie across the way: the straight line to the goal is blocked.
        EXPECT_GT(path->points.size(), 2u) << what;
        EXPECT_GT(path->length, distance(s.robots[0].start, s.goal_of(0)) + 0.1) << what;
      }
    }
  }
}

TEST(Generators, SameSeedSameScenarioOtherSeedAnother) {
  for (GeneratorKind kind : kKinds) {
    EXPECT_EQ(io::scenario_yaml(generate(kind, 7)), io::scenario_yaml(generate(kind, 7)));
    EXPECT_NE(io::scenario_yaml(generate(kind, 7)), io::scenario_yaml(generate(kind, 8)));
  }
}

TEST(Generators, SizeIsTheNumberOfDiscsPocketsOrCells) {
  const Scenario forest = generate_forest(3, 12);
  EXPECT_EQ(forest.obstacles.size(), 12u);
  EXPECT_EQ(forest.name, "forest-3-size12");
  const Scenario traps = generate_traps(3, 5);
  EXPECT_GE(traps.obstacles.size(), 5u);  // a comb is several walls
  const Scenario maze = generate_maze(3, 4);
  EXPECT_NEAR(maze.bounds.max.x - maze.bounds.min.x, 4 * 6.0 + 4.0, 1e-9);
  EXPECT_TRUE(optimal_length(generate_maze(5, 12), 0));
  EXPECT_THROW(generate_forest(1, 0), InputError);
  EXPECT_THROW(generate_traps(1, 21), InputError);
  EXPECT_THROW(generate(GeneratorKind::Maze, 1, 1), InputError);
}

TEST(Generators, TheSuitesAreWhatTheGeneratorsMake) {
  const auto dir = test::source_dir() / "scenarios" / "suites";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const std::string stem = e.path().stem().string();  // kind-seed
    const auto dash = stem.rfind('-');
    const auto kind = generator_from_string(stem.substr(0, dash));
    ASSERT_TRUE(kind) << e.path();
    const Scenario s = io::load_scenario(e.path());
    EXPECT_TRUE(optimal_length(s, 0)) << e.path();
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), io::scenario_yaml(generate(*kind, std::stoull(stem.substr(dash + 1))))) << e.path();
  }
  EXPECT_GE(files, 9);
}

TEST(Generators, RoomsScaleEverythingWithTheirScale) {
  for (double scale : {1.0, 5.0, 20.0}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Scenario s = generate_rooms(seed, scale);
      const std::string what = s.name;
      EXPECT_NO_THROW(validate(s)) << what;
      EXPECT_EQ(s.name, fmt_name(scale, seed));
      EXPECT_DOUBLE_EQ(s.robot.radius, 0.2 * scale) << what;
      EXPECT_DOUBLE_EQ(s.bounds.max.x, 10.0 * scale) << what;
      EXPECT_FALSE(s.sim.goal_tolerance) << what;  // derived from the robot
      EXPECT_TRUE(optimal_length(s, 0)) << what;
      // The partition's two walls leave one door 2.5 to 4 body diameters wide.
      ASSERT_GE(s.obstacles.size(), 5u) << what;
      const auto& low = std::get<Wall>(s.obstacles[0].shape);
      const auto& high = std::get<Wall>(s.obstacles[1].shape);
      const double door = high.points[0].y - low.points[1].y - low.thickness;
      EXPECT_GE(door, 2.5 * 0.4 * scale - 0.02 * scale) << what;
      EXPECT_LE(door, 4.0 * 0.4 * scale + 0.02 * scale) << what;
      // The start and the goal lie on either side of it.
      EXPECT_LT((s.robots[0].start.x - low.points[0].x) * (s.goal_of(0).x - low.points[0].x), 0.0) << what;
    }
  }
  EXPECT_THROW(generate_rooms(1, 0.0), InputError);
  EXPECT_THROW(generate_rooms(1, 1000.0), InputError);
}

}  // namespace
}  // namespace forage
