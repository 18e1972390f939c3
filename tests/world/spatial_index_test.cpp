// GridIndex against brute force (nanoflann's oracle style): every query must return exactly
// the items whose box overlaps it, each once, in increasing order; every disc query, exactly
// the items whose box comes within its radius. The comparison is exact: both sides use the
// same tests.

#include "forage/world/spatial_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <utility>
#include <vector>

namespace forage {
namespace {

std::vector<std::uint32_t> brute_force(const std::vector<Aabb>& boxes, const Aabb& q) {
  std::vector<std::uint32_t> out;
  if (!(q.min.x <= q.max.x && q.min.y <= q.max.y)) return out;
  for (std::uint32_t i = 0; i < boxes.size(); ++i)
    if (overlaps(boxes[i], q)) out.push_back(i);
  return out;
}

// The items whose box's nearest point to p lies within r, as World's sensing states it.
std::vector<std::uint32_t> brute_force_disc(const std::vector<Aabb>& boxes, Vec2 p, double r) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    const Aabb& b = boxes[i];
    const double dx = std::max({b.min.x - p.x, 0.0, p.x - b.max.x});
    const double dy = std::max({b.min.y - p.y, 0.0, p.y - b.max.y});
    if (dx * dx + dy * dy <= r * r) out.push_back(i);
  }
  return out;
}

Aabb random_box(std::mt19937_64& rng, double half_world, double max_size) {
  std::uniform_real_distribution<double> centre(-half_world, half_world);
  std::uniform_real_distribution<double> size(0.0, max_size);
  const Vec2 c{centre(rng), centre(rng)};
  const Vec2 h{0.5 * size(rng), 0.5 * size(rng)};
  return {c - h, c + h};
}

// Boxes of mixed sizes: mostly small, some larger than any cell, some degenerate (a point
// or a segment), so single-cell, multi-cell, overflow and zero-area items all occur.
std::vector<Aabb> random_boxes(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> kind(0, 9);
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const int k = kind(rng);
    if (k < 6) {
      boxes.push_back(random_box(rng, 50.0, 2.0));
    } else if (k < 8) {
      boxes.push_back(random_box(rng, 50.0, 30.0));
    } else if (k < 9) {
      boxes.push_back(random_box(rng, 50.0, 120.0));
    } else {
      Aabb b = random_box(rng, 50.0, 5.0);
      b.max.x = b.min.x;  // zero width
      if (i % 2 == 0) b.max.y = b.min.y;  // a point
      boxes.push_back(b);
    }
  }
  return boxes;
}

void check_queries(const GridIndex& index, const std::vector<Aabb>& boxes, std::uint64_t seed,
                   int count) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> got = {12345};  // must be cleared
  for (int k = 0; k < count; ++k) {
    // Queries reach beyond the boxes (|centre| <= 80 against <= 50 + half size) so some fall
    // wholly or partly outside the grid.
    const Aabb q = random_box(rng, 80.0, k % 4 == 0 ? 60.0 : 12.0);
    index.query(q, got);
    ASSERT_EQ(got, brute_force(boxes, q)) << "query " << k << " [" << q.min.x << ", " << q.min.y
                                          << "] - [" << q.max.x << ", " << q.max.y << "]";
    // The disc round the box's centre through its nearer sides.
    const Vec2 c = 0.5 * (q.min + q.max);
    const double r = 0.5 * std::min(q.max.x - q.min.x, q.max.y - q.min.y);
    got = {54321};
    index.query_disc(c, r, got);
    ASSERT_EQ(got, brute_force_disc(boxes, c, r)) << "disc " << k << " (" << c.x << ", " << c.y << ") r " << r;
  }
}

TEST(GridIndex, MatchesBruteForceOverCellSizes) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<Aabb> boxes = random_boxes(seed, 400);
    for (const double cell : {0.3, 1.0, 2.5, 7.0, 40.0, 500.0}) {
      const GridIndex index(boxes, cell);
      ASSERT_EQ(index.size(), boxes.size());
      SCOPED_TRACE(testing::Message() << "seed " << seed << " cell " << cell);
      check_queries(index, boxes, seed * 1000 + 17, 300);
    }
  }
}

// One index rebuilt in place over sets that grow, shrink, empty and overflow answers as a
// fresh one would: nothing of an earlier set (its cells, entries, overflow or extent) survives.
TEST(GridIndex, AssignRebuildsInPlace) {
  GridIndex index;
  const std::vector<std::pair<std::size_t, int>> sets = {{400, 64}, {40, 64}, {0, 64}, {300, 0},
                                                          {1200, 4}, {7, 64},  {400, 64}};
  std::uint64_t seed = 71;
  for (const auto& [n, max_cells] : sets) {
    const std::vector<Aabb> boxes = random_boxes(++seed, n);
    index.assign(boxes, 1.5, max_cells);
    SCOPED_TRACE(testing::Message() << n << " boxes, max_cells_per_item " << max_cells);
    ASSERT_EQ(index.size(), boxes.size());
    check_queries(index, boxes, seed + 1000, 200);
    // And a ray meets what a fresh index's ray meets, in the same order.
    const GridIndex fresh(boxes, 1.5, max_cells);
    for (int k = 0; k < 50; ++k) {
      const Vec2 o{-60.0 + 2.4 * k, 30.0 - 1.2 * k};
      const Vec2 u = from_angle(0.61 * k);
      std::vector<std::uint32_t> want, got;
      fresh.walk_ray(o, u, 90.0, [&](std::uint32_t i) { want.push_back(i); return 90.0; });
      index.walk_ray(o, u, 90.0, [&](std::uint32_t i) { got.push_back(i); return 90.0; });
      ASSERT_EQ(got, want) << k;
    }
  }
}

TEST(GridIndex, OverflowPath) {
  const std::vector<Aabb> boxes = random_boxes(11, 300);
  // 1: every item spanning two cells overflows; 0: every item overflows; huge: none does.
  for (const int max_cells : {0, 1, 4, 64, 1 << 30}) {
    const GridIndex index(boxes, 1.0, max_cells);
    SCOPED_TRACE(testing::Message() << "max_cells_per_item " << max_cells);
    check_queries(index, boxes, 99, 300);
  }
}

TEST(GridIndex, LatticeBoxesOnCellBoundaries) {
  // Integer boxes with integer cell sizes put edges exactly on cell boundaries, where the
  // binning and the lower-left-corner rule must agree to the last bit.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> coord(-20, 20);
  std::uniform_int_distribution<int> len(0, 6);
  std::vector<Aabb> boxes;
  for (int i = 0; i < 300; ++i) {
    const Vec2 lo{static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    boxes.push_back({lo, lo + Vec2{static_cast<double>(len(rng)), static_cast<double>(len(rng))}});
  }
  for (const double cell : {1.0, 2.0, 3.0}) {
    const GridIndex index(boxes, cell, 8);
    std::vector<std::uint32_t> got;
    for (int k = 0; k < 500; ++k) {
      const Vec2 lo{static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
      const Aabb q{lo, lo + Vec2{static_cast<double>(len(rng)), static_cast<double>(len(rng))}};
      index.query(q, got);
      ASSERT_EQ(got, brute_force(boxes, q)) << "cell " << cell << " query " << k;
      // A disc on a lattice point with a whole radius touches box edges exactly, and its
      // square's sides lie on cell boundaries.
      const double r = static_cast<double>(len(rng));
      index.query_disc(lo, r, got);
      ASSERT_EQ(got, brute_force_disc(boxes, lo, r)) << "cell " << cell << " disc " << k;
    }
  }
}

TEST(GridIndex, DiscQueriesOfNoDisc) {
  const std::vector<Aabb> boxes = random_boxes(41, 200);
  const GridIndex index(boxes, 2.0);
  std::vector<std::uint32_t> got = {7};
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [p, r] : {std::pair{Vec2{0, 0}, -1.0}, std::pair{Vec2{0, 0}, kNaN}, std::pair{Vec2{kNaN, 0}, 5.0},
                             std::pair{Vec2{1e6, 1e6}, 5.0}}) {
    index.query_disc(p, r, got);
    EXPECT_TRUE(got.empty()) << p.x << ", " << p.y << " r " << r;
  }
  // A radius of 0 finds the boxes that hold p; an infinite one, every box.
  const Vec2 p = 0.5 * (boxes[3].min + boxes[3].max);
  index.query_disc(p, 0.0, got);
  EXPECT_EQ(got, brute_force_disc(boxes, p, 0.0));
  EXPECT_TRUE(std::find(got.begin(), got.end(), 3u) != got.end());
  index.query_disc(p, std::numeric_limits<double>::infinity(), got);
  EXPECT_EQ(got.size(), boxes.size());
}

TEST(GridIndex, ReportsLabels) {
  // Labels stand in for the items in every answer, in the same order; the overflow list's
  // items too (max_cells_per_item 4 sends the big boxes there).
  const std::vector<Aabb> boxes = random_boxes(51, 300);
  std::vector<std::uint32_t> labels(boxes.size());
  for (std::uint32_t i = 0; i < labels.size(); ++i) labels[i] = 3 * i + 7;
  const GridIndex plain(boxes, 1.5, 4), labelled(boxes, 1.5, 4, labels);
  std::mt19937_64 rng(52);
  std::vector<std::uint32_t> want, got;
  for (int k = 0; k < 300; ++k) {
    const Aabb q = random_box(rng, 80.0, 20.0);
    plain.query(q, want);
    for (std::uint32_t& i : want) i = labels[i];
    labelled.query(q, got);
    ASSERT_EQ(got, want) << k;
    const Vec2 c = q.min;
    plain.query_disc(c, 7.0, want);
    for (std::uint32_t& i : want) i = labels[i];
    labelled.query_disc(c, 7.0, got);
    ASSERT_EQ(got, want) << k;
    // A ray visits the same items, as labels.
    const Vec2 u = from_angle(0.37 * k);
    want.clear();
    got.clear();
    plain.walk_ray(c, u, 40.0, [&](std::uint32_t i) { want.push_back(labels[i]); return 40.0; });
    labelled.walk_ray(c, u, 40.0, [&](std::uint32_t i) { got.push_back(i); return 40.0; });
    ASSERT_EQ(got, want) << k;
  }
}

TEST(GridIndex, EmptyIndex) {
  std::vector<std::uint32_t> got = {1, 2, 3};
  const GridIndex defaulted;
  EXPECT_EQ(defaulted.size(), 0u);
  defaulted.query({{-1, -1}, {1, 1}}, got);
  EXPECT_TRUE(got.empty());

  got = {4};
  const GridIndex built(std::span<const Aabb>{}, 2.0);
  EXPECT_EQ(built.size(), 0u);
  built.query({{-1e9, -1e9}, {1e9, 1e9}}, got);
  EXPECT_TRUE(got.empty());
}

TEST(GridIndex, QueriesOutsideTheGrid) {
  const std::vector<Aabb> boxes = {{{0, 0}, {1, 1}}, {{5, 5}, {6, 7}}, {{-3, 2}, {-2, 2}}};
  const GridIndex index(boxes, 1.0);
  std::vector<std::uint32_t> got;
  for (const Aabb& q : {Aabb{{100, 100}, {101, 101}}, Aabb{{-50, -50}, {-40, 50}},
                        Aabb{{0, -10}, {10, -0.5}}, Aabb{{6.5, 0}, {20, 20}}}) {
    index.query(q, got);
    EXPECT_TRUE(got.empty());
  }
  // A query that contains the whole grid, and one that just touches a box corner.
  index.query({{-100, -100}, {100, 100}}, got);
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0, 1, 2}));
  index.query({{6, 7}, {9, 9}}, got);
  EXPECT_EQ(got, (std::vector<std::uint32_t>{1}));
  // Inverted boxes are empty.
  index.query({{1, 1}, {0, 0}}, got);
  EXPECT_TRUE(got.empty());
}

TEST(GridIndex, FarApartItemsGrowTheCell) {
  // Two clusters 2e5 m apart with a 1 mm cell would need ~4e16 cells; the index grows the
  // cell instead and stays exact.
  std::vector<Aabb> boxes = random_boxes(21, 50);
  for (Aabb& b : boxes) b = {b.min + Vec2{1e5, -1e5}, b.max + Vec2{1e5, -1e5}};
  const std::vector<Aabb> near = random_boxes(22, 50);
  boxes.insert(boxes.end(), near.begin(), near.end());
  const GridIndex index(boxes, 1e-3);
  EXPECT_GT(index.cell_size(), 1e-3);
  check_queries(index, boxes, 23, 200);
  std::vector<std::uint32_t> got;
  const Aabb far{{1e5 - 80, -1e5 - 80}, {1e5 + 80, -1e5 + 80}};
  index.query(far, got);
  EXPECT_EQ(got, brute_force(boxes, far));
  EXPECT_EQ(got.size(), 50u);
}

TEST(GridIndex, ConcurrentQueriesAgree) {
  const std::vector<Aabb> boxes = random_boxes(31, 2000);
  const GridIndex index(boxes, 2.0);
  std::vector<int> failures(2, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(100 + static_cast<std::uint64_t>(t));
      std::vector<std::uint32_t> got;
      for (int k = 0; k < 500; ++k) {
        const Aabb q = random_box(rng, 80.0, 15.0);
        index.query(q, got);
        if (got != brute_force(boxes, q)) ++failures[static_cast<std::size_t>(t)];
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(failures[0], 0);
  EXPECT_EQ(failures[1], 0);
}

}  // namespace
}  // namespace forage
