// The lidar as the planners get it: the scan's geometry on a hand-computed world, no true shape
// among the obstacles, and noise and dropouts that follow the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "forage/planning/registry.hpp"
#include "forage/sim/simulation.hpp"
#include "forage/validation/validate.hpp"

namespace forage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// What the first robot's planner was given on its first tick.
struct Seen {
  std::vector<double> ranges;
  std::vector<Vec2> hits;
  std::vector<SensedObstacle> obstacles;
  std::vector<Shape> shapes;
  LaserScan scan;
};
Seen& seen() {
  static Seen s;
  return s;
}

struct RecordParams {};

/// Stands still and keeps robot 0's first observation.
class RecordPlanner : public LocalPlanner {
 public:
  RecordPlanner(RecordParams, const PlannerContext& ctx) : index_(ctx.robot_index) {}
  std::string_view name() const override { return "test-record"; }
  PlanStep step(const Observation& obs) override {
    if (index_ == 0 && first_) {
      first_ = false;
      Seen& s = seen();
      s.ranges.assign(obs.scan.ranges.begin(), obs.scan.ranges.end());
      s.hits.assign(obs.hit_points.begin(), obs.hit_points.end());
      s.obstacles.assign(obs.obstacles.begin(), obs.obstacles.end());
      s.shapes.clear();
      for (const SensedObstacle& o : obs.obstacles) s.shapes.push_back(*o.shape);
      s.scan = obs.scan;
    }
    PlanStep out;
    out.target = obs.pose.position;
    return out;
  }

 private:
  std::uint32_t index_;
  bool first_ = true;
};

Scenario base() {
  static const bool registered = [] {
    register_planner(planner_registration<RecordParams, RecordPlanner>("test-record", "records what it sees",
                                                                       std::span<const ParamSpec<RecordParams>>()));
    return true;
  }();
  (void)registered;
  Scenario s;
  s.name = "lidar";
  s.bounds = {{-10, -10}, {10, 10}};
  s.goal = Vec2{9, 9};
  s.robots = {{.name = "r", .start = {0, 0}, .yaw = 0.0}};
  s.planner.name = "test-record";
  s.sensor = {.model = SensorModel::Lidar, .range = 8.0, .fov = 3.141592653589793, .rays = 3};
  s.sim.max_time = 0.1;
  return s;
}

const Seen& run(Scenario s) {
  validate(s);
  Simulation sim(s);
  sim.run();
  return seen();
}

TEST(Lidar, ScansAHandComputedWorld) {
  Scenario s = base();
  s.obstacles = {{Circle{{5, 0}, 1}, {}}};
  s.robots.push_back({.name = "other", .start = {0, 3}, .yaw = 0.0});
  const Seen& r = run(s);
  // Rays at -90, 0 and +90 degrees: nothing within 8 m below, the disc at 4 m ahead, the other
  // robot's body (radius 0.5) at 2.5 m above.
  ASSERT_EQ(r.ranges.size(), 3u);
  EXPECT_EQ(r.ranges[0], kInf);
  EXPECT_NEAR(r.ranges[1], 4.0, 1e-12);
  EXPECT_NEAR(r.ranges[2], 2.5, 1e-12);
  EXPECT_NEAR(r.scan.angle_min, -0.5 * 3.141592653589793, 1e-15);
  EXPECT_NEAR(r.scan.angle_increment, 0.5 * 3.141592653589793, 1e-15);
  EXPECT_EQ(r.scan.range_max, 8.0);
  ASSERT_EQ(r.hits.size(), 2u);
  EXPECT_NEAR(r.hits[0].x, 4.0, 1e-12);
  EXPECT_NEAR(r.hits[1].y, 2.5, 1e-12);
  ASSERT_EQ(r.obstacles.size(), 2u);
  EXPECT_EQ(r.obstacles[0].kind, SensedKind::Obstacle);
  EXPECT_EQ(r.obstacles[1].kind, SensedKind::Robot);
  EXPECT_EQ(r.obstacles[1].id, 1u);
}

TEST(Lidar, TheArenaEdgeAndOcclusion) {
  Scenario s = base();
  s.sensor.range = 15.0;
  // A wall in front hides the disc behind it.
  s.obstacles = {{Wall{{{3, -2}, {3, 2}}, 0.5}, {}}, {Circle{{6, 0}, 1}, {}}};
  const Seen& r = run(s);
  EXPECT_NEAR(r.ranges[0], 10.0, 1e-12);  // the -y edge of the bounds
  EXPECT_NEAR(r.ranges[1], 2.75, 1e-12);  // the wall's face, not the disc
  EXPECT_EQ(r.obstacles[0].kind, SensedKind::Boundary);
}

TEST(Lidar, PlannersSeeNoTrueShape) {
  Scenario s = base();
  s.sensor = {.model = SensorModel::Lidar, .range = 15.0, .fov = 4.71, .rays = 720};
  s.obstacles = {{Wall{{{3, -5}, {3, 5}}, 0.5}, {}},
                 {Polygon{{{-4, -1}, {-3, -1}, {-3, 1}}}, {}},
                 {Circle{{0, -4}, 1}, {}}};
  const Seen& r = run(s);
  ASSERT_FALSE(r.shapes.empty());
  for (const Shape& shape : r.shapes) {
    ASSERT_TRUE(std::holds_alternative<Circle>(shape));
    EXPECT_EQ(std::get<Circle>(shape).radius, 0.0);
  }
  EXPECT_EQ(r.hits.size(), r.obstacles.size());
}

TEST(Lidar, NoiseAndDropoutFollowTheSeed) {
  Scenario s = base();
  s.sensor = {.model = SensorModel::Lidar, .range = 15.0, .fov = 0.2, .rays = 4000, .noise = 0.05, .dropout = 0.3};
  s.obstacles = {{Wall{{{5, -5}, {5, 5}}, 1.0}, {}}};  // its face at x = 4.5
  const Seen a = run(s);
  const Seen b = run(s);
  EXPECT_EQ(a.ranges, b.ranges);  // same seed, same scan
  double sum = 0.0, sum2 = 0.0;
  int returns = 0;
  for (std::size_t k = 0; k < a.ranges.size(); ++k) {
    if (!std::isfinite(a.ranges[k])) continue;
    const double truth = 4.5 / std::cos(a.scan.angle(k));
    sum += a.ranges[k] - truth;
    sum2 += (a.ranges[k] - truth) * (a.ranges[k] - truth);
    ++returns;
  }
  const double dropped = 1.0 - static_cast<double>(returns) / static_cast<double>(a.ranges.size());
  EXPECT_NEAR(dropped, 0.3, 0.03);
  EXPECT_NEAR(sum / returns, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / returns), 0.05, 0.005);
  s.sim.seed = 2;
  EXPECT_NE(run(s).ranges, a.ranges);
}

}  // namespace
}  // namespace forage
