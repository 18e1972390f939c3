// Issue 14.4: swbfo's field at swarm scale. A field repaired where the map changed holds the
// values a field computed anew would; the window round the robot agrees with the whole box where
// nothing is known beyond it; the swarm's layer read in place gives the field a merged map would;
// a robot's map stays within its bound.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <queue>
#include <random>

#include "forage/planning/memory_map.hpp"
#include "forage/planning/registry.hpp"
#include "forage/planning/swbfo.hpp"
#include "forage/sim/simulation.hpp"

namespace forage {
namespace {

constexpr std::uint8_t kFlagChoices[] = {kMapRoomy, kMapRoomy | kMapTight, kMapRoomy | kMapTight | kMapSolid, kMapClosed,
                                         kMapSeen};

/// Small blobs of flags round centre, so that ways close and open as they do round sensed
/// obstacles: into the map's own cells, or into the swarm's layer when one is given.
void scatter(MemoryMap& map, std::mt19937_64& rng, int cells, Vec2 centre, double spread, MapLayer* layer = nullptr) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::uniform_int_distribution<int> pick(0, 4);
  for (int k = 0; k < cells; ++k) {
    const auto [ix, iy] = map.cell_of(centre + Vec2{u(rng), u(rng)});
    const std::uint8_t f = kFlagChoices[pick(rng)];
    for (int dy = 0; dy < 3; ++dy) {
      for (int dx = 0; dx < 3; ++dx) {
        if (layer != nullptr) layer->add({.ix = ix + dx, .iy = iy + dy, .flags = f});
        else map.add(ix + dx, iy + dy, f);
      }
    }
  }
}

void expect_same_field(const GoalField& a, const GoalField& b, const MemoryMap& map, Vec2 centre, double half) {
  int finite = 0;
  for (double y = centre.y - half; y <= centre.y + half; y += map.resolution()) {
    for (double x = centre.x - half; x <= centre.x + half; x += map.resolution()) {
      const auto [ix, iy] = map.cell_of({x, y});
      const Vec2 c = map.center(ix, iy);
      ASSERT_EQ(a.at(c), b.at(c)) << c.x << ", " << c.y;
      finite += std::isfinite(a.at(c)) ? 1 : 0;
    }
  }
  EXPECT_GT(finite, 100);
}

/// Twelve maps, each changed round the robot five times (dearer, blocked and cheaper ground each
/// time, in the map's own cells and in the swarm's layer it reads; a virtual obstacle in round 1;
/// closed ways opened again, and the layer read without its closed ways, in round 2; in round 3
/// only the virtual obstacle gone and another placed; in round 4 the ground far off forgotten,
/// and a wall round the robot with one gap, which most values hung on, so that update() solves
/// the box anew rather than repair it). After each, the field repaired with update() (focused on the
/// robot when focus is finite) must read as one of the whole box computed anew on the new map.
/// Returns in how many of the 60 rounds the repaired field left cells without a value.
int repairs_read_as_fields_computed_anew(double focus) {
  int partial = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    MemoryMap map({{0.0, 0.0}, {100.0, 100.0}}, 0.25);
    const Vec2 robot{50.0, 50.0};
    // A far goal (the box's sides cut off are sources) and one inside the box.
    const Vec2 goal = seed % 2 == 0 ? Vec2{95.0, 80.0} : Vec2{56.0, 47.0};
    MapLayer layer;
    map.set_overlay(&layer, 0xff);
    scatter(map, rng, 60, robot, 12.0);
    scatter(map, rng, 30, robot, 12.0, &layer);
    scatter(map, rng, 20, robot + Vec2{30.0, 25.0}, 5.0);  // beyond the reach forgotten in round 4
    std::vector<VirtualObstacle> vos;
    GoalField repaired;
    repaired.compute(map, goal, robot, vos, FieldRule::Plan, 3.0, 4.0, 16.0, 10.0, 2.0, false, focus);
    for (int round = 0; round < 5; ++round) {
      if (round != 3) {
        scatter(map, rng, 15, robot, 12.0);
        scatter(map, rng, 8, robot, 12.0, &layer);
      }
      if (round == 1) vos.push_back({.center = robot + Vec2{3.0, 1.0}, .radius = 2.0});
      if (round == 2) {
        map.clear_closed();
        map.set_overlay(&layer, static_cast<std::uint8_t>(~kMapClosed));
      }
      if (round == 3) vos = {{.center = robot + Vec2{-2.0, -3.0}, .radius = 1.5}};
      if (round == 4) {
        const auto [rx, ry] = map.cell_of(robot);
        map.forget_beyond(rx, ry, 80);
        for (int k = 0; k < 400; ++k) {
          const auto [ix, iy] = map.cell_of(robot + from_angle(k * 0.0157) * 4.0);
          if (k > 20) map.add(ix, iy, kMapRoomy | kMapTight | kMapSolid);
        }
      }
      EXPECT_TRUE(repaired.update(map, vos, repaired.cells())) << seed;
      GoalField fresh;
      fresh.compute(map, goal, robot, vos, FieldRule::Plan, 3.0, 4.0, 16.0, 10.0, 2.0);
      SCOPED_TRACE(testing::Message() << "seed " << seed << " round " << round);
      partial += repaired.valued_cells() < fresh.valued_cells() ? 1 : 0;
      // Read through a copy: reading the whole box computes the rest of a focused field, and
      // the next round must repair it focused.
      const GoalField read = repaired;
      EXPECT_EQ(read.descent(robot, 4000), fresh.descent(robot, 4000));
      expect_same_field(read, fresh, map, robot, 12.0);
    }
  }
  return partial;
}

TEST(FieldRepair, ARepairedFieldEqualsOneComputedAnew) {
  EXPECT_EQ(repairs_read_as_fields_computed_anew(GoalField::kInfinity), 0);
}

TEST(FieldRepair, TooManyChangesLeaveTheFieldToBeComputedAnew) {
  MemoryMap map({{0.0, 0.0}, {100.0, 100.0}}, 0.25);
  GoalField field;
  field.compute(map, {90.0, 90.0}, {50.0, 50.0}, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 10.0);
  const double before = field.at({50.0, 50.0});
  map.see({50.0, 50.0}, 8.0, nullptr);
  EXPECT_FALSE(field.update(map, {}, 10));
  EXPECT_EQ(field.at({50.0, 50.0}), before);
  EXPECT_TRUE(field.update(map, {}, field.cells()));
}

/// Brute force: Dijkstra with a binary heap from cell (gx, gy) over the whole w x h grid,
/// 8-connected: entering (x, y) costs cost(x, y) a metre, infinite where it may not be entered,
/// and no diagonal step cuts the corner of such a cell.
template <class Cost>
std::vector<double> brute_field(int w, int h, int gx, int gy, double res, Cost cost) {
  std::vector<double> c(static_cast<std::size_t>(w * h)), d(c.size(), GoalField::kInfinity);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) c[static_cast<std::size_t>(y * w + x)] = cost(x, y);
  }
  auto blocked = [&](int x, int y) { return c[static_cast<std::size_t>(y * w + x)] == GoalField::kInfinity; };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[static_cast<std::size_t>(gy * w + gx)] = 0.0;
  open.push({0.0, gy * w + gx});
  while (!open.empty()) {
    const auto [v, k] = open.top();
    open.pop();
    if (v > d[static_cast<std::size_t>(k)]) continue;
    const int x = k % w, y = k / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h || blocked(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (blocked(x + dx, y) || blocked(x, y + dy))) continue;
        // The field's arithmetic, to the bit: the step's length times the cost, then added, and
        // the sum held as a float.
        const double n = static_cast<float>(
            v + (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0) * res * c[static_cast<std::size_t>(ny * w + nx)]);
        if (n < d[static_cast<std::size_t>(ny * w + nx)]) {
          d[static_cast<std::size_t>(ny * w + nx)] = n;
          open.push({n, ny * w + nx});
        }
      }
    }
  }
  return d;
}

TEST(FieldWindow, ACutFieldAgreesWithTheWholeGridWhenNothingIsKnownBeyondIt) {
  // A wall across the way, 3 m ahead of the robot; the goal 250 m off, beyond kMaxSide cells;
  // unknown ground costs 1. The cut sides hold the octile distance, which is what free ground
  // beyond gives: the robot's value is the whole grid's (brute-force Dijkstra), but for the
  // rounding to a float of each step of the two ways, which differ: half a float's last place
  // a step, at most.
  MemoryMap map({{0.0, 0.0}, {400.0, 200.0}}, 0.25);
  const Vec2 robot{60.0, 100.0}, goal{310.0, 100.0};
  for (double y = 95.0; y <= 104.0; y += 0.1) {
    const auto [ix, iy] = map.cell_of({63.0, y});
    map.add(ix, iy, kMapSolid | kMapTight | kMapRoomy);
  }
  GoalField field;
  field.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 10.0);
  ASSERT_TRUE(field.covers(robot));
  EXPECT_FALSE(field.covers(goal));  // cut: 1000 cells apart
  const auto [gx, gy] = map.cell_of(goal);
  const auto truth = brute_field(map.width(), map.height(), gx, gy, map.resolution(),
                                 [&](int x, int y) { return (map.flags(x, y) & kMapTight) ? GoalField::kInfinity : 1.0; });
  const auto [rx, ry] = map.cell_of(robot);
  for (int dy = -8; dy <= 8; dy += 4) {
    for (int dx = -8; dx <= 8; dx += 4) {
      const Vec2 c = map.center(rx + dx, ry + dy);
      const double want = truth[static_cast<std::size_t>((ry + dy) * map.width() + rx + dx)];
      const double steps = want / map.resolution();
      EXPECT_NEAR(field.at(c), want, steps * want * 0x1p-24) << dx << ", " << dy;
    }
  }
}

TEST(GoalField, HoldsTheValuesOfAHeapDijkstraToTheBit) {
  // The field takes cells from Dial's buckets, or from a binary heap when the costs' range is
  // too wide for buckets (unknown ground at 1e5 here). Either must give, to the bit, the values
  // of Dijkstra with a binary heap under the Plan rule: the cost of entering a cell per metre
  // (1 seen, unknown_cost unseen, roomy 4, at least 3 in a virtual obstacle; solid, tight and
  // closed forbidden) and no diagonal step past a forbidden cell. A queue that loses a cell, or
  // does not take a cell again when its value falls, fails this.
  for (const double unknown : {2.0, 1.0, 1e5}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      std::mt19937_64 rng(seed);
      MemoryMap map({{0.0, 0.0}, {40.0, 40.0}}, 0.25);
      scatter(map, rng, 140, {20.0, 20.0}, 19.0);
      for (int k = 0; k < 400; ++k) map.see({std::uniform_real_distribution<double>(2.0, 38.0)(rng), 20.0 + 18.0 * std::sin(k)}, 1.5, nullptr);
      // Flagged corners: the field's box is then the whole map.
      map.add(0, 0, kMapSeen);
      map.add(map.width() - 1, map.height() - 1, kMapSeen);
      const std::vector<VirtualObstacle> vos{{.center = {14.0, 25.0}, .radius = 3.0}, {.center = {27.0, 12.0}, .radius = 2.0}};
      const Vec2 goal{31.0, 33.0};
      GoalField field;
      field.compute(map, goal, {6.0, 5.0}, vos, FieldRule::Plan, 3.0, 4.0, 16.0, GoalField::kInfinity, unknown);
      const int w = map.width(), h = map.height();
      const double res = map.resolution();
      auto cost = [&](int x, int y) {
        const std::uint8_t f = map.flags(x, y);
        if (f & (kMapSolid | kMapTight | kMapClosed)) return GoalField::kInfinity;
        double c = (f & kMapRoomy) ? 4.0 : (f & kMapSeen) ? 1.0 : unknown;
        for (const VirtualObstacle& v : vos) {
          if (distance(map.center(x, y), v.center) <= v.radius + 0.5 * res) c = std::max(c, 3.0);
        }
        return c;
      };
      const auto [gx, gy] = map.cell_of(goal);
      const auto d = brute_field(w, h, gx, gy, res, cost);
      int finite = 0;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const double want = d[static_cast<std::size_t>(y * w + x)];
          ASSERT_EQ(field.at(map.center(x, y)), want) << "unknown " << unknown << " seed " << seed << " cell " << x << ", " << y;
          finite += std::isfinite(want) ? 1 : 0;
        }
      }
      EXPECT_GT(finite, w * h / 2);
    }
  }
}

// The focus tests' map: blobs of flags and seen ground over 40 m x 40 m, or over a 400 m arena
// whose box is cut round the robot; its corners flagged, so that the box is the whole map.
MemoryMap focus_map(std::uint64_t seed, bool cut) {
  std::mt19937_64 rng(seed);
  MemoryMap map({{0.0, 0.0}, {cut ? 400.0 : 40.0, 40.0}}, 0.25);
  scatter(map, rng, 140, {20.0, 20.0}, 19.0);
  for (int k = 0; k < 400; ++k) map.see({std::uniform_real_distribution<double>(2.0, 38.0)(rng), 20.0 + 18.0 * std::sin(k)}, 1.5, nullptr);
  map.add(0, 0, kMapSeen);
  map.add(map.width() - 1, map.height() - 1, kMapSeen);
  return map;
}
constexpr Vec2 kFocusRobot{6.0, 5.0};
Vec2 focus_goal(bool cut) { return cut ? Vec2{390.0, 33.0} : Vec2{31.0, 33.0}; }

/// Every read of focused, over every column_step-th column of the map, gives whole's value.
void expect_reads_as(const GoalField& focused, const GoalField& whole, const MemoryMap& map, int column_step) {
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); x += column_step) {
      const Vec2 c = map.center(x, y);
      ASSERT_EQ(focused.at(c), whole.at(c)) << "cell " << x << ", " << y;
    }
  }
}

// A robot's field focused on it (issue 14.4): only the cells whose value plus their octile
// distance to the robot lies within the focus of the robot's value are computed, and a read of
// any other computes the rest first. Every read must give the whole box's value to the bit; the
// way down from the robot must be read without computing the rest; and the focus must leave
// cells out, or it saves nothing. Buckets (unknown ground at 2) and the heap (at 1e5), both
// rules swbfo focuses, a box holding the goal and a box cut round the robot.
TEST(FieldFocus, AFocusedFieldReadsAsTheWholeBox) {
  int fewer = 0, cases = 0, dear_cases = 0;
  for (const double unknown : {2.0, 1e5}) {
    for (const FieldRule rule : {FieldRule::Plan, FieldRule::Explore}) {
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const bool cut = seed % 2 == 0;
        const MemoryMap map = focus_map(seed, cut);
        const std::vector<VirtualObstacle> vos{{.center = {14.0, 25.0}, .radius = 3.0}};
        const Vec2 robot = kFocusRobot, goal = focus_goal(cut);
        const double window = cut ? 10.0 : GoalField::kInfinity;
        GoalField whole, focused;
        whole.compute(map, goal, robot, vos, rule, 3.0, 4.0, 16.0, window, unknown);
        focused.compute(map, goal, robot, vos, rule, 3.0, 4.0, 16.0, window, unknown, false, 8.0);
        SCOPED_TRACE(testing::Message() << "unknown " << unknown << " rule " << static_cast<int>(rule) << " seed " << seed);
        ASSERT_EQ(focused.cut(), cut);
        if (!std::isfinite(whole.at(robot))) continue;
        // A way dear enough (unseen ground at 1e5 a metre) lies beyond the values for which a
        // float's rounding leaves the focus sound (2^17 of the least step, 32.8 km here: see
        // GoalField::most_focused_value()); the field then values the whole box.
        const bool dear = whole.at(robot) + 8.0 > 0x1p17 * 0.25;
        ++(dear ? dear_cases : cases);
        const std::size_t valued = focused.valued_cells();
        if (dear) EXPECT_EQ(valued, whole.valued_cells());
        else fewer += valued < whole.valued_cells() ? 1 : 0;
        // The way down, and every neighbour of it step_down() reads, lie within the focus.
        EXPECT_EQ(focused.descent(robot, 4000), whole.descent(robot, 4000));
        EXPECT_EQ(focused.valued_cells(), valued);
        expect_reads_as(focused, whole, map, cut ? 7 : 1);
      }
    }
  }
  EXPECT_GE(cases, 20);
  EXPECT_EQ(fewer, cases);
  EXPECT_GE(dear_cases, 1);
}

// A read just beyond the focus (the robot a few cells off the way the bound was found on)
// widens the focus rather than computing the whole box: the field then values more cells but
// still leaves some out, and every read, then and after, gives the whole box's value to the bit.
TEST(FieldFocus, AReadJustBeyondTheFocusWidensIt) {
  int widened = 0, cases = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const bool cut = seed % 2 == 0;
    const MemoryMap map = focus_map(seed, cut);
    const Vec2 robot = kFocusRobot, goal = focus_goal(cut);
    const double window = cut ? 10.0 : GoalField::kInfinity;
    GoalField whole, focused;
    whole.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, window, 2.0);
    focused.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, window, 2.0, false, 2.0);
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    if (!std::isfinite(whole.at(robot))) continue;
    ++cases;
    // 24 points on the ring of radius r round the robot.
    auto ring = [&](double r, int a) {
      return robot + r * Vec2{std::cos(a * std::numbers::pi / 12.0), std::sin(a * std::numbers::pi / 12.0)};
    };
    // Round the robot, nearest first, until a read values more cells: the first read beyond.
    const std::size_t before = focused.valued_cells();
    bool beyond = false;
    for (double r = 0.25; r <= 6.0 && !beyond; r += 0.25) {
      for (int a = 0; a < 24 && !beyond; ++a) {
        const Vec2 c = ring(r, a);
        ASSERT_EQ(focused.at(c), whole.at(c));
        beyond = focused.valued_cells() != before;
      }
    }
    ASSERT_TRUE(beyond);
    EXPECT_GT(focused.valued_cells(), before);
    widened += focused.valued_cells() < whole.valued_cells() ? 1 : 0;
    // Rings farther out, until every value is computed: each read beyond the focus widened so
    // far widens it again, kMostWidenings times in all, and the next completes the field.
    int reads_beyond = 1;
    for (double r = 0.25; r <= 40.0 && focused.valued_cells() < whole.valued_cells(); r += 0.25) {
      for (int a = 0; a < 24; ++a) {
        const Vec2 c = ring(r, a);
        const std::size_t had = focused.valued_cells();
        ASSERT_EQ(focused.at(c), whole.at(c));
        reads_beyond += focused.valued_cells() != had ? 1 : 0;
      }
    }
    EXPECT_EQ(focused.valued_cells(), whole.valued_cells());
    EXPECT_EQ(reads_beyond, GoalField::kMostWidenings + 1);
    expect_reads_as(focused, whole, map, cut ? 7 : 1);
  }
  EXPECT_GE(cases, 6);
  EXPECT_EQ(widened, cases);
}

// The same through repairs: update() keeps the focus of compute(), and its reads give what a
// field of the whole box computed anew on the new map gives; at least 40 of the 60 repairs
// must keep cells out, or the focus saves nothing.
TEST(FieldFocus, ARepairedFocusedFieldReadsAsOneComputedAnew) {
  EXPECT_GE(repairs_read_as_fields_computed_anew(3.0), 40);
}

TEST(SwarmLayer, AMapReadingTheLayerGivesTheFieldOfAMergedMap) {
  std::mt19937_64 rng(7);
  const Aabb bounds{{0.0, 0.0}, {100.0, 100.0}};
  MemoryMap own(bounds, 0.25), merged(bounds, 0.25), swarm_cells(bounds, 0.25);
  scatter(own, rng, 30, {50.0, 50.0}, 10.0);
  scatter(swarm_cells, rng, 30, {50.0, 50.0}, 10.0);
  MapLayer layer;
  for (const MapCell& c : swarm_cells.cells()) layer.add(c);
  for (const MapCell& c : own.cells()) merged.add(c.ix, c.iy, c.flags);
  for (const MapCell& c : swarm_cells.cells()) merged.add(c.ix, c.iy, c.flags);
  own.set_overlay(&layer, 0xff);
  for (const MapCell& c : merged.cells()) ASSERT_EQ(own.flags(c.ix, c.iy), c.flags);
  const Vec2 goal{90.0, 70.0}, robot{50.0, 50.0};
  GoalField a, b;
  a.compute(own, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 15.0, 2.0);
  b.compute(merged, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 15.0, 2.0);
  expect_same_field(a, b, own, robot, 12.0);
  EXPECT_EQ(own.clear_line(robot, goal, kMapSolid), merged.clear_line(robot, goal, kMapSolid));
  // The mask hides the swarm's closed ways once the robot tries its own again.
  for (const MapCell& c : swarm_cells.cells()) {
    own.set_overlay(nullptr, 0xff);
    const std::uint8_t mine = own.flags(c.ix, c.iy);
    own.set_overlay(&layer, static_cast<std::uint8_t>(~kMapClosed));
    EXPECT_EQ(own.flags(c.ix, c.iy) & kMapClosed, mine & kMapClosed);
    EXPECT_EQ(own.flags(c.ix, c.iy) & ~kMapClosed, (mine | c.flags) & ~kMapClosed);
  }
}

TEST(MemoryBound, AMapForgetsTheTilesBeyondItsReach) {
  MemoryMap map({{0.0, 0.0}, {1000.0, 1000.0}}, 0.25);
  for (double x = 10.0; x < 990.0; x += 2.0) map.see({x, 500.0}, 14.0, nullptr);
  const std::size_t all = map.memory_bytes();
  const auto [ix, iy] = map.cell_of({990.0, 500.0});
  map.forget_beyond(ix, iy, 100);
  // What is left lies within 100 cells and a tile: at most ceil(201 / 32) + 1 tiles a side.
  EXPECT_LT(map.memory_bytes(), all / 10);
  EXPECT_EQ(map.flags(map.cell_of({500.0, 500.0}).first, iy), 0);
  EXPECT_NE(map.flags(ix - 50, iy), 0);
  for (const MapCell& c : map.cells()) {
    EXPECT_LE(std::abs(c.ix - ix), 100 + 32);
    EXPECT_LE(std::abs(c.iy - iy), 100 + 32);
  }
}

Scenario swarm(bool layer) {
  // Six robots to one goal behind a wall: they share what they map.
  Scenario s;
  s.name = "layer";
  s.bounds = {{-40.0, -40.0}, {40.0, 40.0}};
  s.goal = Vec2{0.0, 30.0};
  s.obstacles.push_back({Wall{{{-15.0, 10.0}, {15.0, 10.0}}, 1.0}, {}});
  for (int k = 0; k < 6; ++k) s.robots.push_back({.name = "r" + std::to_string(k), .start = {-10.0 + 4.0 * k, -25.0}});
  s.sim.max_time = 120.0;
  // A comm range beyond the arena delivers everything at once, as the layer does, but through
  // each robot's list.
  if (!layer) s.swarm.comm_range = 1e4;
  return s;
}

TEST(SwarmLayer, RobotsReachTheGoalWithTheLayerAsWithLists) {
  for (bool layer : {true, false}) {
    Simulation sim(swarm(layer));
    const Trace& trace = sim.run();
    for (const RobotTrace& r : trace.robots) EXPECT_EQ(r.status, RobotStatus::Reached) << r.name << " layer " << layer;
  }
}

TEST(MemoryBound, ASwbfoRobotsBytesStayBoundedOnALongRun) {
  // One robot across a 1 km arena: its map keeps what a field can read, not its whole path.
  Scenario s;
  s.name = "long";
  s.bounds = {{0.0, 0.0}, {1000.0, 60.0}};
  s.robots.push_back({.name = "r", .start = {10.0, 30.0}, .goal = Vec2{990.0, 30.0}});
  for (double x = 40.0; x < 980.0; x += 25.0) s.obstacles.push_back({Circle{{x, 30.0 + (static_cast<int>(x) % 2 ? 4.0 : -4.0)}, 2.0}, {}});
  s.sim.max_time = 900.0;
  Simulation sim(s);
  std::size_t most = 0;
  while (sim.step()) most = std::max(most, sim.planner_memory_bytes());
  EXPECT_EQ(sim.trace().robots[0].status, RobotStatus::Reached);
  // The bound: tiles within kMaxSide cells of the robot (a 1 KB tile per 32 x 32 cells, 2·768
  // cells across and 60 m high: 50 x 8 tiles), and the field's box, at most kMaxSide cells long
  // and the arena's 240 high, at 5 bytes a cell (a float's value and a byte of flags).
  const std::size_t field = GoalField::kMaxSide * 240 * 5;
  EXPECT_LT(most, std::size_t{50 * 8 * 1200} + field) << most;
}

TEST(MemoryBound, ARobotThatHasArrivedFreesItsField) {
  // A robot that has reached its goal plans no more: its field goes, its map stays (what it
  // believed, for memory.csv).
  Scenario s;
  s.name = "arrive";
  s.bounds = {{0.0, 0.0}, {120.0, 60.0}};
  s.robots.push_back({.name = "r", .start = {10.0, 30.0}, .goal = Vec2{110.0, 30.0}});
  for (double x = 30.0; x < 100.0; x += 20.0) s.obstacles.push_back({Circle{{x, 30.0}, 3.0}, {}});
  s.sim.max_time = 300.0;
  Simulation sim(s);
  std::size_t before = 0;
  while (sim.step()) before = sim.planner_memory_bytes();
  ASSERT_EQ(sim.trace().robots[0].status, RobotStatus::Reached);
  const std::size_t after = sim.planner_memory_bytes();
  // The field covers the arena (480 x 240 cells at 0.25 m, 5 bytes each, 576 kB); the map
  // the cells the robot saw (a tile of 1 KB per 32 x 32 cells).
  EXPECT_GT(before, std::size_t{500000});
  EXPECT_LT(after, before / 4) << before << " -> " << after;
  const std::vector<RobotMemory> memories = sim.memories();
  ASSERT_EQ(memories.size(), 1u);
  EXPECT_GT(memories[0].cells.size(), std::size_t{10000});
}

}  // namespace
}  // namespace forage
