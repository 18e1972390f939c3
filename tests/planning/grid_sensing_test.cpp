// Planners' views of an occupancy grid: swbfo's memory maps only the cells within the sensor
// range, and tangentbug's rays meet the cells where they meet the same squares as polygons.

#include <gtest/gtest.h>

#include <cmath>

#include "forage/geometry/grid.hpp"
#include "forage/planning/memory_map.hpp"
#include "forage/planning/registry.hpp"
#include "forage/planning/tangentbug.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

// A 100 x 100 m grid of 0.5 m cells, blocked along its whole row at y = 10 (a long wall) and
// in one 2 x 2 m block at (20, -20).
Grid test_grid() {
  const std::int32_t n = 200;
  std::vector<CellState> cells(static_cast<std::size_t>(n * n), CellState::Free);
  for (std::int32_t i = 0; i < n; ++i) cells[static_cast<std::size_t>(120 * n + i)] = CellState::Occupied;
  for (std::int32_t j = 60; j < 64; ++j) {
    for (std::int32_t i = 140; i < 144; ++i) cells[static_cast<std::size_t>(j * n + i)] = CellState::Occupied;
  }
  return Grid{make_grid_data(n, n, 0.5, cells, true), {-50.0, -50.0}};
}

TEST(GridSensing, MemoryMapMarksOnlyTheCellsInRange) {
  const Shape grid = test_grid();
  const Vec2 p{0.0, 0.0};
  const double range = 15.0;
  const SensedObstacle seen{.kind = SensedKind::Obstacle, .id = 0, .shape = &grid, .offset = {}, .velocity = {},
                            .surface = closest_point(grid, p)};
  Observation obs;
  obs.pose = {p, 0.0};
  obs.robot_radius = 0.5;
  obs.sensor_range = range;
  obs.obstacles = std::span(&seen, 1);
  MemoryMap map({{-50.0, -50.0}, {50.0, 50.0}}, 0.5);
  map.sense(obs, 1.0, nullptr);
  std::size_t solid = 0;
  for (const MapCell& c : map.cells()) {
    EXPECT_LE(distance(map.center(c.ix, c.iy), p), range + 1e-9) << "a cell beyond the range was mapped";
    if (c.flags & kMapSolid) {
      ++solid;
      EXPECT_NEAR(map.center(c.ix, c.iy).y, 10.25, 0.5) << "only the wall is solid in range";
    }
  }
  // The wall's cells within range: |x| <= sqrt(15^2 - 10.25^2) = 10.95 m, 2 cells a metre.
  EXPECT_GE(solid, 40u);
  EXPECT_LE(solid, 46u);
  // The block at (20, -20), 28 m away, is not mapped.
  EXPECT_EQ(map.flags(map.cell_of({20.5, -19.5}).first, map.cell_of({20.5, -19.5}).second), 0);
}

TEST(GridSensing, TangentBugRaysMeetTheCellsAsTheyMeetPolygons) {
  const Shape grid = test_grid();
  // The same obstacles as polygons: the wall's row and the block.
  const Shape wall = Polygon{{{-50.0, 10.0}, {50.0, 10.0}, {50.0, 10.5}, {-50.0, 10.5}}};
  const Shape block = Polygon{{{20.0, -20.0}, {22.0, -20.0}, {22.0, -18.0}, {20.0, -18.0}}};
  const Vec2 p{5.0, -5.0};
  const SensedObstacle as_grid[] = {{SensedKind::Obstacle, 0, &grid, {}, {}, closest_point(grid, p)}};
  const SensedObstacle as_polygons[] = {{SensedKind::Obstacle, 0, &wall, {}, {}, closest_point(wall, p)},
                                        {SensedKind::Obstacle, 1, &block, {}, {}, closest_point(block, p)}};
  const double inflation = 0.8;
  const RangeScan a = range_scan(p, as_grid, inflation, 360, 25.0, 0.3);
  const RangeScan b = range_scan(p, as_polygons, inflation, 360, 25.0, 0.3);
  int hits = 0;
  for (int i = 0; i < 360; ++i) {
    EXPECT_EQ(std::isfinite(a.rho[i]) && a.rho[i] < 25.0, std::isfinite(b.rho[i]) && b.rho[i] < 25.0) << "ray " << i;
    if (b.rho[i] < 25.0) {
      ++hits;
      // Never past the true hit (the polygons' edges are capsules of the inflation, as the grown
      // squares are), and stopped within 2% of a cell of the grown surface, ray_grid's tolerance.
      EXPECT_LE(a.rho[i], b.rho[i] + 1e-9) << "ray " << i;
      const double gap = signed_distance(grid, p + a.direction(i) * a.rho[i]) - inflation;
      EXPECT_GE(gap, -1e-9) << "ray " << i;
      EXPECT_LE(gap, 0.02 * 0.5 + 1e-9) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 100);
}

// Every planner on a real grid world: MovingAI's room map, rooms of 3 x 3 cells with doors, at
// 1 m a cell, a robot of radius 0.25 m with a 8 m sensor (the bench's --scen robot). Whatever the
// outcome with today's parameters, no planner drives into a cell and every trace is physically
// valid. Every planner of the library: not those this test binary's other tests register for
// themselves (named test-...), such as conformance_test's deliberately faulty one, which a run
// of the whole binary (ctest runs each test alone) would otherwise meet here.
TEST(GridSensing, EveryPlannerDrivesAGridWorldWithoutCollision) {
  const auto dir = test::temp_dir("grid-planners");
  const std::string map = (test::shared_data() / "movingai" / "room-32-32-4.map").string();
  for (const std::string_view planner : planner_names()) {
    if (planner.starts_with("test-")) continue;
    const Scenario s = io::parse_scenario(
        "name: room\nobstacles:\n  - {type: grid, file: \"" + map + "\"}\n"
        "robot: {radius: 0.25, wheel_base: 0.5}\nsensor: {range: 8}\nsim: {max_time: 40, goal_tolerance: 0.5}\n"
        "robots:\n  - {name: a, start: [1.5, 29.5], goal: [10.5, 25.5]}\n"
        "planner: {name: " + std::string(planner) + "}\n",
        (dir / "room.yaml").string());
    Simulation sim(s);
    const Trace& trace = sim.run();
    EXPECT_NE(trace.robots[0].status, RobotStatus::Collided) << planner;
    for (const Violation& v : check_physical_validity(s, sim.world(), trace)) ADD_FAILURE() << planner << ": " << v.what;
  }
}

}  // namespace
}  // namespace forage
