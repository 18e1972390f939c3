// swbfo's memory map and its field: what a cell's flags promise, and the field's distances.

#include "forage/planning/memory_map.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <tuple>

#include "forage/planning/rng.hpp"

namespace forage {
namespace {

constexpr double kRadius = 0.5;
constexpr double kKeep = 1.0;

Observation view(Vec2 p, std::span<const SensedObstacle> sensed, double range = 15.0) {
  Observation obs;
  obs.pose = {p, 0.0};
  obs.robot_radius = kRadius;
  obs.sensor_range = range;
  obs.obstacles = sensed;
  return obs;
}

TEST(MemoryMap, MarksOnlyWhatIsInRangeAndStatic) {
  const Aabb bounds{{-50.0, -50.0}, {50.0, 50.0}};
  MemoryMap map(bounds, 0.5);
  const Shape wall = Wall{{{-40.0, 10.0}, {40.0, 10.0}}, 1.0};
  const Shape moving = Circle{{0.0, -10.0}, 2.0};
  const Shape robot = Circle{{5.0, 0.0}, 0.5};
  const SensedObstacle sensed[] = {{.id = 0, .shape = &wall},
                                   {.id = 1, .shape = &moving, .velocity = {1.0, 0.0}},
                                   {.kind = SensedKind::Robot, .id = 0, .shape = &robot}};
  std::vector<MapCell> fresh;
  map.sense(view({0.0, 0.0}, sensed), kKeep, &fresh);
  EXPECT_FALSE(fresh.empty());
  auto at = [&](Vec2 p) { const auto [x, y] = map.cell_of(p); return map.flags(x, y); };
  EXPECT_TRUE(at({0.0, 10.0}) & kMapSolid);    // on the wall, in range
  EXPECT_FALSE(at({30.0, 10.0}) & kMapSolid);  // on the wall, out of range: not seen
  EXPECT_EQ(at({0.0, -10.0}), 0);              // a moving obstacle is not the map's
  EXPECT_EQ(at({5.0, 0.0}), 0);                // nor another robot
  // Each fresh cell is reported once.
  std::vector<MapCell> again;
  map.sense(view({0.0, 0.0}, sensed), kKeep, &again);
  EXPECT_TRUE(again.empty());
}

TEST(MemoryMap, ASolidCellIsWhollyInCollisionAndAFreeCentreIsNotTight) {
  // The promise behind `unreachable`: every point of a solid cell is closer than the body
  // radius to a sensed obstacle. Random discs and walls, random points in flagged cells.
  Rng rng(11);
  const Aabb bounds{{-30.0, -30.0}, {30.0, 30.0}};
  for (int world = 0; world < 20; ++world) {
    MemoryMap map(bounds, 0.5);
    std::vector<Shape> shapes;
    for (int k = 0; k < 6; ++k) {
      const Vec2 c{-25.0 + 50.0 * rng.uniform(), -25.0 + 50.0 * rng.uniform()};
      if (k % 2 == 0) shapes.push_back(Circle{c, 0.3 + 3.0 * rng.uniform()});
      else shapes.push_back(Wall{{c, c + Vec2{-8.0 + 16.0 * rng.uniform(), -8.0 + 16.0 * rng.uniform()}}, 0.2 + rng.uniform()});
    }
    std::vector<SensedObstacle> sensed;
    for (const Shape& s : shapes) sensed.push_back({.id = static_cast<std::uint32_t>(sensed.size()), .shape = &s});
    map.sense(view({0.0, 0.0}, sensed, 100.0), kKeep, nullptr);
    auto clearance = [&](Vec2 q) {
      double d = 1e9;
      for (const Shape& s : shapes) d = std::min(d, signed_distance(s, q));
      return d;
    };
    int solid = 0;
    for (std::int32_t iy = 0; iy < map.height(); ++iy) {
      for (std::int32_t ix = 0; ix < map.width(); ++ix) {
        const std::uint8_t f = map.flags(ix, iy);
        const Vec2 c = map.center(ix, iy);
        if (f & kMapSolid) {
          ++solid;
          for (int k = 0; k < 8; ++k) {
            const Vec2 q = c + Vec2{(rng.uniform() - 0.5) * 0.5, (rng.uniform() - 0.5) * 0.5};
            ASSERT_LT(clearance(q), kRadius) << "world " << world << " cell " << ix << "," << iy;
          }
        }
        if (!(f & kMapTight)) {
          ASSERT_GE(clearance(c), kRadius + 0.25 - 1e-9);
        }
      }
    }
    EXPECT_GT(solid, 0);
  }
}

TEST(GoalField, OpenGroundIsWithinTheGridMetricOfTheStraightDistance) {
  const Aabb bounds{{0.0, 0.0}, {60.0, 60.0}};
  MemoryMap map(bounds, 0.5);
  GoalField f;
  f.compute(map, {50.0, 50.0}, {5.0, 12.0}, {}, FieldRule::Plan);
  const double straight = distance(Vec2{5.0, 12.0}, Vec2{50.0, 50.0});
  EXPECT_GE(f.at({5.0, 12.0}), straight - 1.0);
  EXPECT_LE(f.at({5.0, 12.0}), straight * 1.09 + 1.0);  // 8-connected: at most 8% longer
}

TEST(GoalField, AWallLengthensTheWayAndAClosedRoomCutsItOff) {
  const Aabb bounds{{-40.0, -40.0}, {40.0, 40.0}};
  MemoryMap map(bounds, 0.5);
  const Shape wall = Wall{{{-20.0, 0.0}, {20.0, 0.0}}, 1.0};
  const SensedObstacle sensed[] = {{.shape = &wall}};
  map.sense(view({0.0, -5.0}, sensed, 100.0), kKeep, nullptr);
  GoalField f;
  f.compute(map, {0.0, 10.0}, {0.0, -10.0}, {}, FieldRule::Plan);
  EXPECT_GT(f.at({0.0, -10.0}), 2.0 * std::hypot(20.0, 10.0) - 2.0);  // round an end of the wall
  EXPECT_TRUE(std::isfinite(f.at({0.0, -10.0})));

  const Shape room = Wall{{{-5.0, 5.0}, {5.0, 5.0}, {5.0, 15.0}, {-5.0, 15.0}, {-5.0, 5.0}}, 1.0};
  const SensedObstacle closed[] = {{.shape = &room}};
  MemoryMap known(bounds, 0.5);
  known.sense(view({0.0, 0.0}, closed, 100.0), kKeep, nullptr);
  for (FieldRule rule : {FieldRule::Plan, FieldRule::Explore, FieldRule::Solid}) {
    f.compute(known, {0.0, 10.0}, {0.0, -10.0}, {}, rule);
    EXPECT_FALSE(std::isfinite(f.at({0.0, -10.0}))) << static_cast<int>(rule);
  }
}

TEST(GoalField, AGapTooNarrowForTheMarginIsOpenToTheSolidTestOnly) {
  // A gap of 1.6 m between two walls: the body (1 m) fits, with its 0.5 m margin it does not.
  const Aabb bounds{{-40.0, -40.0}, {40.0, 40.0}};
  MemoryMap map(bounds, 0.5);
  const Shape left = Wall{{{-40.0, 0.0}, {-0.8 - 0.5, 0.0}}, 1.0};
  const Shape right = Wall{{{0.8 + 0.5, 0.0}, {40.0, 0.0}}, 1.0};
  const SensedObstacle sensed[] = {{.id = 0, .shape = &left}, {.id = 1, .shape = &right}};
  map.sense(view({0.0, 0.0}, sensed, 100.0), kKeep, nullptr);
  GoalField f;
  f.compute(map, {0.0, 10.0}, {0.0, -10.0}, {}, FieldRule::Plan);
  EXPECT_FALSE(std::isfinite(f.at({0.0, -10.0})));
  f.compute(map, {0.0, 10.0}, {0.0, -10.0}, {}, FieldRule::Solid);
  EXPECT_NEAR(f.at({0.0, -10.0}), 20.0, 1.0);
}

TEST(GoalField, VirtualObstaclesMakeTheWayDearerButNeverClosed) {
  const Aabb bounds{{-40.0, -40.0}, {40.0, 40.0}};
  MemoryMap map(bounds, 0.5);
  GoalField f;
  f.compute(map, {0.0, 20.0}, {0.0, -20.0}, {}, FieldRule::Plan);
  const double free = f.at({0.0, -20.0});
  const VirtualObstacle vo{.center = {0.0, 0.0}, .radius = 5.0};
  f.compute(map, {0.0, 20.0}, {0.0, -20.0}, {&vo, 1}, FieldRule::Plan);
  EXPECT_GT(f.at({0.0, -20.0}), free + 0.5);
  EXPECT_LT(f.at({0.0, -20.0}), free + 10.0);  // round it, not through it at three times the cost
  // A ring of them round the goal: dear, still open (they are not sensed; the goal may be there).
  std::vector<VirtualObstacle> ring;
  for (int k = 0; k < 12; ++k) ring.push_back({.center = Vec2{0.0, 20.0} + from_angle(k * 0.5236) * 8.0, .radius = 5.0});
  f.compute(map, {0.0, 20.0}, {0.0, -20.0}, ring, FieldRule::Plan);
  EXPECT_TRUE(std::isfinite(f.at({0.0, -20.0})));
}

TEST(GoalField, DescentLeadsDownToTheGoal) {
  const Aabb bounds{{0.0, 0.0}, {40.0, 40.0}};
  MemoryMap map(bounds, 0.5);
  GoalField f;
  f.compute(map, {30.0, 30.0}, {5.0, 5.0}, {}, FieldRule::Plan);
  const auto way = f.descent({5.0, 5.0}, 1000);
  ASSERT_FALSE(way.empty());
  EXPECT_LT(distance(way.back(), {30.0, 30.0}), 0.5);
  for (std::size_t k = 1; k < way.size(); ++k) EXPECT_LT(f.at(way[k]), f.at(way[k - 1]));
}

TEST(GoalField, ACellAtATimeTheDescentTakesTheSameWay) {
  // Round a wall, so that the way turns; step_down() is what waypoint() walks lazily.
  const Aabb bounds{{0.0, 0.0}, {40.0, 40.0}};
  MemoryMap map(bounds, 0.5);
  for (double x = 5.0; x < 30.0; x += 0.25) {
    const auto [ix, iy] = map.cell_of({x, 20.0});
    map.add(ix, iy, kMapSolid | kMapTight);
  }
  GoalField f;
  f.compute(map, {20.0, 35.0}, {15.0, 5.0}, {}, FieldRule::Plan);
  for (std::size_t most : {std::size_t{0}, std::size_t{7}, std::size_t{1000}}) {
    const auto way = f.descent({15.0, 5.0}, most);
    std::int32_t x = 0, y = 0;
    double v = 0.0;
    ASSERT_TRUE(f.descent_start({15.0, 5.0}, x, y, v));
    std::size_t k = 0;
    for (; k < most && f.step_down(x, y, v); ++k) {
      ASSERT_LT(k, way.size());
      EXPECT_EQ(map.center(x, y), way[k]);
    }
    EXPECT_EQ(k, way.size());
  }
  // At the goal it stops and leaves the cell as it was.
  std::int32_t x = 0, y = 0;
  double v = 0.0;
  ASSERT_TRUE(f.descent_start({20.0, 35.0}, x, y, v));
  const auto at = std::pair{x, y};
  EXPECT_FALSE(f.step_down(x, y, v));
  EXPECT_EQ((std::pair{x, y}), at);
  EXPECT_EQ(v, 0.0);
  EXPECT_FALSE(f.descent_start({50.0, 5.0}, x, y, v));  // outside the box
}

/// n cells drawn at random from the width x height cells from the origin, with the flags
/// flag(k) gives the k-th: the even ones into the map's own cells, the odd ones into the layer's,
/// layer_dx cells to the right.
template <class Flag>
void scatter_cells(MemoryMap& map, MapLayer& layer, std::mt19937_64& rng, int n, std::uint64_t width, std::uint64_t height,
                   std::int32_t layer_dx, Flag flag) {
  for (int k = 0; k < n; ++k) {
    const auto ix = static_cast<std::int32_t>(rng() % width), iy = static_cast<std::int32_t>(rng() % height);
    const std::uint8_t f = flag(k);
    if (k % 2 == 0) map.add(ix, iy, f);
    else layer.add({.ix = ix + layer_dx, .iy = iy, .flags = f});
  }
}

TEST(MemoryMap, ClearLineTestsEverySampleOfTheLine) {
  // Against the rule it implements: no sample, half a cell apart along the segment, falls in a
  // cell with a forbidden flag (its own or the swarm's layer's).
  const Aabb bounds{{0.0, 0.0}, {60.0, 60.0}};
  MemoryMap map(bounds, 0.25);
  MapLayer layer;
  std::mt19937_64 rng(9);
  scatter_cells(map, layer, rng, 400, 240, 240, 0, [](int k) {
    if (k % 2 == 0) return k % 4 == 0 ? kMapSolid : (k % 8 == 2 ? kMapClosed : kMapSeen);
    return k % 3 == 0 ? kMapTight : kMapSeen;
  });
  map.set_overlay(&layer, 0xff);
  auto brute = [&](Vec2 a, Vec2 b, std::uint8_t forbidden) {
    const int n = static_cast<int>(std::max(1.0, std::ceil(distance(a, b) / 0.125)));
    for (int k = 0; k <= n; ++k) {
      const auto [ix, iy] = map.cell_of(a + (b - a) * (static_cast<double>(k) / n));
      if (map.flags(ix, iy) & forbidden) return false;
    }
    return true;
  };
  int blocked = 0;
  for (int k = 0; k < 2000; ++k) {
    if (k == 1000) map.clear_closed();  // the cells lose a flag their blocks held
    auto point = [&] { return Vec2{static_cast<double>(rng() % 6000) * 0.01, static_cast<double>(rng() % 6000) * 0.01}; };
    // Short lines; lines along cells' edges and through their corners, where samples fall
    // on an edge (clear_line's cheaper sum must then defer to cell_of()); and any line.
    auto edge = [&] { return static_cast<double>(rng() % 240) * 0.25; };
    Vec2 a = point();
    Vec2 b = point();
    if (k % 5 == 0) b = a + Vec2{0.3, 0.1};
    if (k % 5 == 1) {
      a = {edge(), edge()};
      b = k % 3 == 0 ? Vec2{edge(), a.y} : (k % 3 == 1 ? Vec2{a.x, edge()} : a + Vec2{1.0, 1.0} * (edge() / 4.0));
    }
    const std::uint8_t forbidden = kMapSolid | kMapTight | kMapClosed;
    ASSERT_EQ(map.clear_line(a, b, forbidden), brute(a, b, forbidden)) << k;
    blocked += brute(a, b, forbidden) ? 0 : 1;
  }
  EXPECT_GT(blocked, 200);  // both answers are exercised
  EXPECT_LT(blocked, 1800);
}

TEST(MemoryMap, ClearLineFindsCellOfsCellsOnCellEdges) {
  // Lines along the edges of flagged columns and rows, at a resolution no double holds
  // exactly: whether a line meets a column then turns on the last bit of cell_of()'s quotient,
  // which clear_line must match, not approximate.
  const Aabb bounds{{-7.3, -7.3}, {52.7, 52.7}};
  const double res = 0.1;
  MemoryMap map(bounds, res);
  for (std::int32_t m = 20; m < 600; m += 20) {
    for (std::int32_t j = 0; j < 600; ++j) {
      map.add(m, j, kMapSolid);
      map.add(j, m + 1, kMapSolid);
    }
  }
  auto brute = [&](Vec2 a, Vec2 b) {
    const int n = static_cast<int>(std::max(1.0, std::ceil(distance(a, b) / (0.5 * res))));
    for (int k = 0; k <= n; ++k) {
      const auto [ix, iy] = map.cell_of(a + (b - a) * (static_cast<double>(k) / n));
      if (map.flags(ix, iy) & kMapSolid) return false;
    }
    return true;
  };
  int lines = 0, clear = 0;
  for (std::int32_t m = 1; m < 599; ++m) {
    const double edge = bounds.min.x + m * res;
    for (const double shift : {0.0, 1e-15, -1e-15, 3e-15}) {
      const Vec2 along_x[2] = {{edge + shift, 1.05}, {edge + shift, 1.95}};  // within one row band
      const Vec2 along_y[2] = {{3.05, edge + shift}, {4.15, edge + shift}};
      for (const Vec2* l : {along_x, along_y}) {
        const bool want = brute(l[0], l[1]);
        ASSERT_EQ(map.clear_line(l[0], l[1], kMapSolid), want) << m << " " << shift;
        ++lines;
        clear += want ? 1 : 0;
      }
    }
  }
  EXPECT_GT(clear, lines / 4);  // both answers are exercised
  EXPECT_LT(clear, lines);
}

TEST(MemoryMap, SeeMarksTheCellsWhoseCentreIsInRange) {
  // Against the rule it implements, cell by cell: every cell of the arena whose centre lies
  // within the range of p is seen, and those not seen before are reported in row order. Views
  // at resolutions no double holds, from points on cells' edges and beyond the arena, over
  // ground partly seen before (in tiles made and not).
  std::mt19937_64 rng(17);
  std::size_t reported = 0, skipped = 0;
  for (int k = 0; k < 300; ++k) {
    const double res = std::array{0.1, 0.25, 0.3, 0.7}[k % 4];
    const Aabb bounds{{-13.7, 2.1}, {26.3, 44.1}};
    MemoryMap map(bounds, res);
    for (int m = 0; m < 200; ++m) {
      const auto ix = static_cast<std::int32_t>(rng() % static_cast<std::uint64_t>(map.width()));
      const auto iy = static_cast<std::int32_t>(rng() % static_cast<std::uint64_t>(map.height()));
      map.add(ix, iy, m % 3 == 0 ? kMapSolid : kMapSeen);
    }
    if (k % 3 == 0) map.see({6.3, 23.1}, 6.0, nullptr);
    auto coordinate = [&](double lo, double hi) {
      const double u = lo + (hi - lo) * static_cast<double>(rng() % 10000) * 1e-4;
      return k % 5 == 1 ? lo + std::round((u - lo) / res) * res : u;  // on an edge
    };
    const Vec2 p{coordinate(-20.0, 32.0), coordinate(-4.0, 50.0)};
    const double range = std::array{0.05, 0.5, 3.0, 9.0, 17.3}[static_cast<std::size_t>(k) % 5];
    std::vector<MapCell> want;
    std::vector<std::uint8_t> before;
    for (std::int32_t iy = 0; iy < map.height(); ++iy) {
      for (std::int32_t ix = 0; ix < map.width(); ++ix) {
        const std::uint8_t f = map.flags(ix, iy);
        before.push_back(f);
        if (distance2(map.center(ix, iy), p) <= range * range && !(f & kMapSeen)) {
          want.push_back({.ix = ix, .iy = iy, .flags = static_cast<std::uint8_t>(f | kMapSeen)});
        }
      }
    }
    std::vector<MapCell> fresh;
    map.see(p, range, &fresh);
    ASSERT_EQ(fresh.size(), want.size()) << k;
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(std::tie(fresh[i].ix, fresh[i].iy, fresh[i].flags), std::tie(want[i].ix, want[i].iy, want[i].flags)) << k;
    }
    std::size_t cell = 0;
    for (std::int32_t iy = 0; iy < map.height(); ++iy) {
      for (std::int32_t ix = 0; ix < map.width(); ++ix, ++cell) {
        const bool in_view = distance2(map.center(ix, iy), p) <= range * range;
        ASSERT_EQ(map.flags(ix, iy), in_view ? before[cell] | kMapSeen : before[cell]) << k;
        skipped += in_view && (before[cell] & kMapSeen) ? 1 : 0;
      }
    }
    reported += fresh.size();
  }
  EXPECT_GT(reported, 10000U);  // cells newly seen and cells seen before are both exercised
  EXPECT_GT(skipped, 1000U);
}

TEST(MemoryMap, CopyFlagsReadsEachCellAsFlagsDoes) {
  // Boxes across tiles of the map's own, of the swarm's layer, of both and of neither, with
  // the layer read through a mask.
  const Aabb bounds{{0.0, 0.0}, {50.0, 40.0}};
  MemoryMap map(bounds, 0.25);
  MapLayer layer;
  std::mt19937_64 rng(23);
  scatter_cells(map, layer, rng, 3000, 130, 160, 60, [&](int) { return static_cast<std::uint8_t>(1u << (rng() % 5)); });
  map.set_overlay(&layer, static_cast<std::uint8_t>(~kMapClosed));
  std::vector<std::uint8_t> out;
  for (int k = 0; k < 200; ++k) {
    const auto x0 = static_cast<std::int32_t>(rng() % 200), y0 = static_cast<std::int32_t>(rng() % 160);
    const auto w = static_cast<std::int32_t>(1 + rng() % static_cast<std::uint64_t>(200 - x0));
    const auto h = static_cast<std::int32_t>(1 + rng() % static_cast<std::uint64_t>(160 - y0));
    map.copy_flags(x0, y0, w, h, out);
    ASSERT_EQ(out.size(), static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (std::int32_t y = 0; y < h; ++y) {
      for (std::int32_t x = 0; x < w; ++x) {
        ASSERT_EQ(out[static_cast<std::size_t>(y * w + x)], map.flags(x0 + x, y0 + y)) << k << " " << x << " " << y;
      }
    }
  }
}

TEST(MemoryMap, ClearLineSeesOnlyUnflaggedCells) {
  const Aabb bounds{{-20.0, -20.0}, {20.0, 20.0}};
  MemoryMap map(bounds, 0.5);
  map.add(map.cell_of({0.0, 0.0}).first, map.cell_of({0.0, 0.0}).second, kMapTight);
  EXPECT_FALSE(map.clear_line({-10.0, 0.0}, {10.0, 0.0}, kMapTight));
  EXPECT_TRUE(map.clear_line({-10.0, 0.0}, {10.0, 0.0}, kMapSolid));
  EXPECT_TRUE(map.clear_line({-10.0, 5.0}, {10.0, 5.0}, kMapTight));
}

}  // namespace
}  // namespace forage
