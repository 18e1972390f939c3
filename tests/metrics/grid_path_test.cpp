// Paths on grids: MovingAI's own optimal lengths reproduced by octile_distance, and the lattice
// search behind optimal_length on a grid world against hand-computed cases.

#include "forage/metrics/grid_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "forage/io/grid_reader.hpp"
#include "forage/metrics/optimal_path.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

TEST(OctileDistance, ReproducesEveryTaskOfTheMovingAiScenario) {
  const auto dir = test::shared_data() / "movingai";
  const auto tasks = io::read_movingai_scen(dir / "random-32-32-20-random-1.scen");
  ASSERT_EQ(tasks.size(), 409u);
  const Grid g = io::read_grid_file(dir / tasks[0].map);
  for (const io::ScenTask& t : tasks) {
    // The file counts rows from the top; the grid from the bottom.
    const Cell s{t.start.x, g.data->height - 1 - t.start.y};
    const Cell e{t.goal.x, g.data->height - 1 - t.goal.y};
    const auto d = octile_distance(*g.data, s, e);
    ASSERT_TRUE(d) << "bucket " << t.bucket;
    EXPECT_NEAR(*d, t.optimal_length, 1e-6) << "bucket " << t.bucket << " from " << t.start.x << "," << t.start.y;
  }
}

std::shared_ptr<const GridData> from_rows(const std::vector<std::string>& rows) {
  const auto h = static_cast<std::int32_t>(rows.size()), w = static_cast<std::int32_t>(rows[0].size());
  std::vector<CellState> cells(static_cast<std::size_t>(w * h));
  for (std::int32_t y = 0; y < h; ++y) {
    for (std::int32_t x = 0; x < w; ++x) {
      cells[static_cast<std::size_t>((h - 1 - y) * w + x)] = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '@' ? CellState::Occupied : CellState::Free;
    }
  }
  return make_grid_data(w, h, 1.0, cells, true);
}

TEST(OctileDistance, NoCornerCutting) {
  // The diagonal from (0,0) to (1,1) passes beside a blocked cell: 2 straight moves instead.
  const auto g = from_rows({"..", "@."});
  EXPECT_DOUBLE_EQ(*octile_distance(*g, {0, 1}, {1, 0}), 2.0);
  const auto open = from_rows({"..", ".."});
  EXPECT_DOUBLE_EQ(*octile_distance(*open, {0, 1}, {1, 0}), std::sqrt(2.0));
  EXPECT_FALSE(octile_distance(*from_rows({".@", "@."}), {0, 1}, {1, 0}));
  EXPECT_FALSE(octile_distance(*g, {0, 0}, {1, 0})) << "a blocked start";
}

TEST(LatticePath, AroundAWallOfCells) {
  // A 10 x 10 m world of 1 m cells with a wall from x = 4 to 5, y = 0 to 8: the way goes over
  // its top corner (5, 8) ... (4, 8) grown by the radius.
  std::vector<std::string> rows(10, "..........");
  for (int y = 2; y < 10; ++y) rows[static_cast<std::size_t>(y)][4] = '@';
  const Grid g{from_rows(rows), {0, 0}};
  const std::vector<Obstacle> obstacles{{g, {}}};
  const Aabb bounds{{0, 0}, {10, 10}};
  const double r = 0.3;
  const auto path = shortest_path(bounds, obstacles, {1.5, 1.0}, {8.5, 1.0}, r);
  ASSERT_TRUE(path);
  // Exact: tangent to the disc of radius r round each corner (4, 8) and (5, 8).
  const Vec2 a{1.5, 1.0}, c1{4, 8}, c2{5, 8};
  const double leg = std::sqrt(norm2(c1 - a) - r * r);
  const double arc_angle = std::atan2(c1.x - a.x, c1.y - a.y) - std::asin(r / norm(c1 - a));
  const double exact = 2.0 * (leg + r * (std::acos(-1.0) / 2.0 - arc_angle)) + distance(c1, c2);
  EXPECT_GE(path->length, exact - 1e-9);
  EXPECT_LE(path->length, exact * 1.03) << "within 3% of the exact length";
  for (std::size_t k = 0; k + 1 < path->points.size(); ++k) {
    for (int s = 0; s <= 50; ++s) {
      const Vec2 p = path->points[k] + (path->points[k + 1] - path->points[k]) * (s / 50.0);
      EXPECT_GE(signed_distance(g, p), r - 1e-3);  // the segments' stated tolerance, cell / 1000
    }
  }
  // Walled in: no path.
  std::vector<std::string> closed(10, "..........");
  for (auto& row : closed) row[4] = '@';
  const std::vector<Obstacle> wall{{Grid{from_rows(closed), {0, 0}}, {}}};
  EXPECT_FALSE(shortest_path(bounds, wall, {1.5, 1.0}, {8.5, 1.0}, r));
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

// The demos on real maps are solvable: every robot has a finite optimal length.
TEST(MapDemos, EveryRobotHasAPath) {
  for (const char* name : {"depot-fleet", "warehouse-fleet"}) {
    const Scenario s = io::load_scenario(test::source_dir() / "scenarios" / "maps" / (std::string(name) + ".yaml"));
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const auto length = optimal_length(s, i);
      ASSERT_TRUE(length) << name << " robot " << s.robots[i].name;
      EXPECT_GT(*length, 0.0);
    }
  }
}

}  // namespace
}  // namespace forage
