// swbfo's memory under the lidar: log-odds evidence marks free and occupied cells, unlearns what
// moved away, and makes a cell solid only where the body truly could not stand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "forage/planning/memory_map.hpp"
#include "forage/sensing/map_layer.hpp"

namespace forage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A scan from p facing +x, all round, of n rays, each with range ranges(angle).
struct ScanFixture {
  std::vector<double> ranges;
  std::vector<SensedObstacle> obstacles;
  std::vector<Shape> discs;
  Observation obs;

  template <class Range>
  ScanFixture(Vec2 p, int n, Range range, double noise = 0.0) {
    const double inc = 2.0 * 3.141592653589793 / n;
    discs.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double a = -3.141592653589793 + inc * k;
      const double r = range(a);
      ranges.push_back(r);
      if (!std::isfinite(r)) continue;
      const Vec2 q = p + from_angle(a) * r;
      discs.push_back(Circle{q, 0.0});
      obstacles.push_back({.kind = SensedKind::Obstacle, .id = static_cast<std::uint32_t>(k), .surface = {q, r}});
    }
    for (std::size_t k = 0; k < obstacles.size(); ++k) obstacles[k].shape = &discs[k];
    obs.pose = {p, 0.0};
    obs.robot_radius = 0.5;
    obs.sensor_range = 10.0;
    obs.scan = {.angle_min = -3.141592653589793, .angle_increment = inc, .range_min = 0.0, .range_max = 10.0,
                .noise = noise, .ranges = ranges};
    obs.obstacles = obstacles;
  }
};

/// A wall along x = 3: the range of a ray at angle a from the origin, within 10 m.
double wall_at_3(double a) {
  const double c = std::cos(a);
  if (c <= 1e-9) return kInf;
  const double r = 3.0 / c;
  return r <= 10.0 ? r : kInf;
}

TEST(OccupancyMemory, MarksFreeAndOccupiedWithEvidence) {
  MemoryMap map({{-10, -10}, {10, 10}}, 0.25);
  ScanFixture f({0, 0}, 720, wall_at_3);
  map.integrate_scan(f.obs, 0.75, 0.0, nullptr);
  const auto [wx, wy] = map.cell_of({3.0 + 1e-6, 0.0});
  // One scan is one hit per cell near the robot: evidence, not yet belief.
  EXPECT_GT(map.log_odds(wx, wy), 0.0f);
  map.integrate_scan(f.obs, 0.75, 0.0, nullptr);
  EXPECT_GE(map.log_odds(wx, wy), MemoryMap::kLogOddsOccupied);
  EXPECT_TRUE(map.flags(wx, wy) & kMapSolid);
  const auto [fx, fy] = map.cell_of({1.5, 0.0});
  EXPECT_LT(map.log_odds(fx, fy), 0.0f);
  EXPECT_EQ(map.flags(fx, fy) & (kMapSolid | kMapTight), 0);
  EXPECT_TRUE(map.flags(fx, fy) & kMapSeen);
}

TEST(OccupancyMemory, UnlearnsAnObstacleThatHasGone) {
  MemoryMap map({{-10, -10}, {10, 10}}, 0.25);
  ScanFixture wall({0, 0}, 720, wall_at_3);
  for (int k = 0; k < 3; ++k) map.integrate_scan(wall.obs, 0.75, 0.0, nullptr);
  const auto [wx, wy] = map.cell_of({3.0 + 1e-6, 0.0});
  ASSERT_TRUE(map.flags(wx, wy) & kMapSolid);
  // The wall moved off: rays now run through its cells to a wall at x = 8.
  ScanFixture open({0, 0}, 720, [](double a) { return 8.0 / std::max(std::cos(a), 1e-9) <= 10.0 ? 8.0 / std::cos(a) : kInf; });
  for (int k = 0; k < 60 && (map.flags(wx, wy) & kMapSolid); ++k) map.integrate_scan(open.obs, 0.75, 0.0, nullptr);
  EXPECT_EQ(map.flags(wx, wy) & (kMapSolid | kMapTight | kMapRoomy), 0);
  EXPECT_LT(map.log_odds(wx, wy), MemoryMap::kLogOddsOccupied);
}

TEST(MapStamps, EveryChangeMovesItsTilesStampOrTheWideOne) {
  // What GoalField::update() relies on to read only the tiles changed since it last read: after
  // each change to the map (cells added, seen, scanned in and unlearnt, closed ways cleared,
  // tiles forgotten, the swarm's layer grown or its mask replaced), every tile with a cell that
  // reads otherwise tells so by tile_changed(), or wide_stamp() moved.
  MemoryMap map({{-10, -10}, {10, 10}}, 0.25);
  MapLayer layer;
  map.set_overlay(&layer, 0xff);
  ScanFixture wall({0, 0}, 720, wall_at_3);
  ScanFixture open({0, 0}, 720, [](double a) { return 8.0 / std::max(std::cos(a), 1e-9) <= 10.0 ? 8.0 / std::cos(a) : kInf; });
  auto snapshot = [&] {
    std::vector<std::uint8_t> out;
    for (std::int32_t iy = 0; iy < map.height(); ++iy) {
      for (std::int32_t ix = 0; ix < map.width(); ++ix) out.push_back(map.flags(ix, iy));
    }
    return out;
  };
  int by_tile = 0, wide = 0;
  for (int step = 0; step < 40; ++step) {
    const std::vector<std::uint8_t> before = snapshot();
    const std::uint64_t own = map.stamp(), shared = map.layer_stamp(), wide_before = map.wide_stamp();
    switch (step % 8) {
      case 0: map.add(step, 2 * step % 80, kMapClosed); break;
      case 1: map.integrate_scan(wall.obs, 0.75, 0.0, nullptr); break;
      case 2: map.integrate_scan(open.obs, 0.75, 0.0, nullptr); break;  // unlearns the wall
      case 3: map.see({static_cast<double>(step % 7) - 3.0, -4.0}, 3.0, nullptr); break;
      case 4: layer.add({.ix = 79 - step, .iy = step, .flags = kMapSolid | kMapClosed}); break;
      case 5: map.clear_closed(); break;
      case 6: map.set_overlay(&layer, step % 16 == 6 ? std::uint8_t{0xff} : static_cast<std::uint8_t>(~kMapClosed)); break;
      case 7: map.forget_beyond(step, step, 30); break;
    }
    const std::vector<std::uint8_t> after = snapshot();
    const bool wide_moved = map.wide_stamp() > wide_before;
    for (std::int32_t iy = 0; iy < map.height(); ++iy) {
      for (std::int32_t ix = 0; ix < map.width(); ++ix) {
        const auto k = static_cast<std::size_t>(iy * map.width() + ix);
        if (before[k] == after[k]) continue;
        const bool told = map.tile_changed(ix / MapLayer::kTile, iy / MapLayer::kTile, own, shared);
        ASSERT_TRUE(told || wide_moved) << "step " << step << " cell " << ix << ", " << iy;
        by_tile += told ? 1 : 0;
        wide += told ? 0 : 1;
      }
    }
  }
  EXPECT_GT(by_tile, 1000);  // most changes are told by their tiles
  EXPECT_GT(wide, 0);        // and forgetting and a new mask by the wide stamp
}

TEST(OccupancyMemory, SolidCellsAreInCollisionWithTheTrueSurface) {
  // Noisy scans of the wall at x = 3, many times over: every solid cell must lie wholly within
  // the body's radius of the true wall (its centre within r - h/sqrt(2) of x = 3).
  const double sigma = 0.05;
  MemoryMap map({{-10, -10}, {10, 10}}, 0.25);
  std::uint64_t state = 7;
  auto normal = [&state] {
    auto u = [&state] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return (static_cast<double>(state >> 11) + 0.5) * 0x1.0p-53;
    };
    return std::sqrt(-2.0 * std::log(u())) * std::cos(6.283185307179586 * u());
  };
  for (int scan = 0; scan < 200; ++scan) {
    ScanFixture f({0, 0}, 720, [&](double a) {
      const double r = wall_at_3(a);
      return std::isfinite(r) ? r + sigma * normal() : r;
    }, sigma);
    map.integrate_scan(f.obs, 0.75, 4.0 * sigma, nullptr);
  }
  int solid = 0;
  for (const MapCell& c : map.cells()) {
    if (!(c.flags & kMapSolid)) continue;
    ++solid;
    const Vec2 centre = map.center(c.ix, c.iy);
    EXPECT_LE(std::abs(centre.x - 3.0), 0.5 - 0.25 / std::sqrt(2.0)) << c.ix << " " << c.iy;
  }
  EXPECT_GT(solid, 0);
}

}  // namespace
}  // namespace forage
