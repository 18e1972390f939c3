// The scenario generators: every kind, over many seeds, validates, is solvable and is a pure
// function of its seed; the committed suites are what the generators make.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

// The swarm benchmark's world, as a file anyone can run or hand to another simulator: at the
// benchmark's density for every size, with the spacing and clearances the benchmark promises
// (checked by brute force), and read back bit for bit.
TEST(Generators, SwarmIsTheBenchmarksWorldAtEverySize) {
  for (const int size : {100, 1000}) {
    for (const std::uint64_t seed : {5u, 6u}) {
      const Scenario s = generate_swarm(seed, size);
      const std::string what = s.name;
      EXPECT_EQ(s.name, "swarm-" + std::to_string(seed) + "-size" + std::to_string(size));
      EXPECT_NO_THROW(validate(s)) << what;
      const double side = 1000.0 * std::sqrt(size / 10000.0);
      EXPECT_DOUBLE_EQ(s.bounds.max.x, side) << what;
      ASSERT_EQ(s.robots.size(), static_cast<std::size_t>(size)) << what;
      ASSERT_EQ(s.obstacles.size(), static_cast<std::size_t>(size / 2)) << what;
      EXPECT_EQ(s.planner.name, "swbfo") << what;
      double longest = 0.0;
      for (std::size_t i = 0; i < s.robots.size(); ++i) {
        const Vec2 a = s.robots[i].start, g = s.goal_of(i);
        for (Vec2 p : {a, g}) {
          EXPECT_TRUE(p.x >= 5.0 && p.y >= 5.0 && p.x <= side - 5.0 && p.y <= side - 5.0) << what << " r" << i;
        }
        EXPECT_GE(distance(a, g), side / 3.0) << what << " r" << i;
        longest = std::max(longest, distance(a, g));
        for (std::size_t j = 0; j < i; ++j) EXPECT_GT(distance(a, s.robots[j].start), 3.0) << what << " r" << i;
        for (const Obstacle& o : s.obstacles) {
          EXPECT_GE(signed_distance(o.shape, a), 2.0) << what << " r" << i;
          EXPECT_GE(signed_distance(o.shape, g), 3.0) << what << " r" << i;
        }
      }
      for (const Obstacle& o : s.obstacles) {
        const auto& c = std::get<Circle>(o.shape);
        EXPECT_TRUE(c.radius >= 1.0 && c.radius < 4.0) << what;
        EXPECT_TRUE(c.center.x >= 0.0 && c.center.x < side && c.center.y >= 0.0 && c.center.y < side) << what;
      }
      EXPECT_DOUBLE_EQ(s.sim.max_time, 3.0 * longest / s.robot.max_wheel_speed) << what;
      // The goal's Gaussian peaks at half the side: D = 1 / sqrt(2 w_goal).
      for (const auto& [key, value] : s.planner.params) {
        if (key == "w_goal") {
          EXPECT_NEAR(1.0 / std::sqrt(2.0 * value), side / 2.0, 1e-9 * side) << what;
        }
      }
      // The file reads back as exactly this world: coordinates are not rounded.
      const std::string text = io::scenario_yaml(s);
      const Scenario back = io::parse_scenario(text, what);
      EXPECT_EQ(io::scenario_yaml(back), text) << what;
      ASSERT_EQ(back.robots.size(), s.robots.size());
      for (std::size_t i = 0; i < s.robots.size(); ++i) {
        EXPECT_EQ(back.robots[i].start.x, s.robots[i].start.x) << what;
        EXPECT_EQ(back.goal_of(i).y, s.goal_of(i).y) << what;
      }
    }
  }
  EXPECT_EQ(io::scenario_yaml(generate_swarm(5, 100)), io::scenario_yaml(generate_swarm(5, 100)));
  EXPECT_NE(io::scenario_yaml(generate_swarm(5, 100)), io::scenario_yaml(generate_swarm(6, 100)));
  // The default is the headline benchmark's 10,000 robots in 1 km^2.
  const Scenario headline = generate(GeneratorKind::Swarm, 5);
  EXPECT_EQ(headline.name, "swarm-5");
  EXPECT_EQ(headline.robots.size(), 10000u);
  EXPECT_EQ(headline.obstacles.size(), 5000u);
  EXPECT_THROW(generate_swarm(1, 99), InputError);
  EXPECT_THROW(generate_swarm(1, 100001), InputError);
  EXPECT_THROW(swarm_world(1, 10, 10, 19.0), InputError);
  EXPECT_THROW(swarm_world(1, 10, 10, std::nan("")), InputError);
  // Too small to hold its robots 3 m apart: it fails rather than searching for ever.
  EXPECT_THROW(swarm_world(1, 100, 0, 20.0), std::runtime_error);
}

}  // namespace
}  // namespace forage
