// The occupancy grid shape against brute force: the distance transform over every pair of
// cells, and the closest point over every blocked cell's square, on seeded random grids.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "forage/geometry/grid.hpp"
#include "forage/geometry/shapes.hpp"

namespace forage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct RandomGrid {
  std::int32_t w = 0, h = 0;
  std::vector<CellState> cells;
};

RandomGrid random_grid(std::uint64_t seed, std::int32_t w, std::int32_t h, double fill) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomGrid g{w, h, {}};
  for (std::int32_t k = 0; k < w * h; ++k) {
    const double x = u(rng);
    g.cells.push_back(x < fill ? CellState::Occupied : x < fill + 0.05 ? CellState::Unknown : CellState::Free);
  }
  return g;
}

// Distance from p to the square [x0, x0 + h] x [y0, y0 + h].
double square_distance(Vec2 p, double x0, double y0, double h) {
  const double dx = std::max({0.0, x0 - p.x, p.x - (x0 + h)});
  const double dy = std::max({0.0, y0 - p.y, p.y - (y0 + h)});
  return std::sqrt(dx * dx + dy * dy);
}

double brute_distance(const Grid& g, Vec2 p) {
  const GridData& d = *g.data;
  double best = kInf;
  for (std::int32_t j = 0; j < d.height; ++j) {
    for (std::int32_t i = 0; i < d.width; ++i) {
      if (!d.is_blocked(i, j)) continue;
      best = std::min(best, square_distance(p, g.origin.x + i * d.resolution, g.origin.y + j * d.resolution,
                                            d.resolution));
    }
  }
  return best;
}

TEST(DistanceTransform, MatchesBruteForceOnRandomGrids) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const std::int32_t w = 5 + static_cast<std::int32_t>(seed * 7 % 23), h = 3 + static_cast<std::int32_t>(seed * 5 % 19);
    const RandomGrid g = random_grid(seed, w, h, seed == 6 ? 0.002 : 0.1 * static_cast<double>(seed));
    std::vector<std::uint8_t> blocked;
    for (CellState c : g.cells) blocked.push_back(c == CellState::Occupied ? 1 : 0);
    const std::vector<double> dt = squared_distance_transform(w, h, blocked);
    for (std::int32_t j = 0; j < h; ++j) {
      for (std::int32_t i = 0; i < w; ++i) {
        double best = kInf;
        for (std::int32_t b = 0; b < h; ++b) {
          for (std::int32_t a = 0; a < w; ++a) {
            if (blocked[b * w + a]) best = std::min(best, double((a - i) * (a - i) + (b - j) * (b - j)));
          }
        }
        EXPECT_EQ(dt[j * w + i], best) << "seed " << seed << " cell " << i << "," << j;
      }
    }
  }
}

TEST(DistanceTransform, EmptyGridIsInfinite) {
  const std::vector<double> dt = squared_distance_transform(4, 3, std::vector<std::uint8_t>(12, 0));
  for (double d : dt) EXPECT_EQ(d, kInf);
}

TEST(GridShape, ClosestPointMatchesBruteForceOverSquares) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const RandomGrid r = random_grid(seed, 17, 11, 0.05 * static_cast<double>(seed));
    const bool unknown_occupied = seed % 2 == 0;
    const Grid g{make_grid_data(r.w, r.h, 0.25, r.cells, unknown_occupied), {-1.5, 2.0}};
    std::mt19937_64 rng(seed + 100);
    std::uniform_real_distribution<double> ux(-3.0, 4.0), uy(0.5, 6.0);
    for (int k = 0; k < 400; ++k) {
      const Vec2 p{ux(rng), uy(rng)};
      const SurfacePoint s = closest_point(g, p);
      const double brute = brute_distance(g, p);
      if (s.distance < 0.0) {
        // Inside a blocked square: the depth is the distance to free space, at most half a cell
        // ... unless blocked cells surround it; it is never more than the square's own reach.
        EXPECT_EQ(brute, 0.0);
        continue;
      }
      ASSERT_NEAR(s.distance, brute, 1e-12) << "seed " << seed << " p " << p.x << "," << p.y;
      // The point is on a blocked square and at that distance.
      EXPECT_NEAR(distance(s.point, p), s.distance, 1e-12);
      EXPECT_NEAR(brute_distance(g, s.point), 0.0, 1e-12);
      EXPECT_EQ(signed_distance(g, p), s.distance);
      // The bounded query agrees within its bound and gives up beyond it.
      const SurfacePoint near = closest_point_within(g, p, s.distance + 1e-9);
      EXPECT_EQ(near.distance, s.distance);
      if (s.distance > 0.1) {
        EXPECT_EQ(closest_point_within(g, p, s.distance - 0.05).distance, kInf);
      }
      EXPECT_LE(grid_distance_lower_bound(g, p), s.distance + 1e-12);
    }
  }
}

TEST(GridShape, InsideABlockedCellTheDepthIsToTheNearestFreeSquare) {
  // 3 x 3 blocked in a 5 x 5 grid of 1 m cells at the origin.
  std::vector<CellState> cells(25, CellState::Free);
  for (int j = 1; j <= 3; ++j) {
    for (int i = 1; i <= 3; ++i) cells[j * 5 + i] = CellState::Occupied;
  }
  const Grid g{make_grid_data(5, 5, 1.0, cells, true), {}};
  const SurfacePoint s = closest_point(g, {2.5, 2.3});
  EXPECT_NEAR(s.distance, -1.3, 1e-12);
  EXPECT_NEAR(s.point.x, 2.5, 1e-12);
  EXPECT_NEAR(s.point.y, 1.0, 1e-12);
  // On the surface: zero, and a disc there of any radius collides.
  EXPECT_EQ(signed_distance(g, {1.0, 2.5}), 0.0);
  // Unknown cells count only when unknown_occupied.
  std::vector<CellState> u(4, CellState::Free);
  u[0] = CellState::Unknown;
  EXPECT_NEAR(signed_distance(Grid{make_grid_data(2, 2, 1.0, u, true), {}}, {1.5, 1.5}), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(signed_distance(Grid{make_grid_data(2, 2, 1.0, u, false), {}}, {1.5, 1.5}), kInf);
}

TEST(GridShape, BoxAndTranslationShareTheCells) {
  const Grid g{make_grid_data(4, 2, 0.5, std::vector<CellState>(8, CellState::Occupied), true), {1.0, -1.0}};
  const Aabb box = bounding_box(g);
  EXPECT_EQ(box.min, (Vec2{1.0, -1.0}));
  EXPECT_EQ(box.max, (Vec2{3.0, 0.0}));
  const Shape moved = translated(g, {2.0, 0.0});
  EXPECT_EQ(std::get<Grid>(moved).data, g.data);
  EXPECT_EQ(std::get<Grid>(moved).origin, (Vec2{3.0, -1.0}));
}

TEST(GridShape, RayStopsAtTheGrownSurface) {
  // One blocked cell [2, 3] x [0, 1] in a 4 x 1 grid.
  std::vector<CellState> cells(4, CellState::Free);
  cells[2] = CellState::Occupied;
  const Grid g{make_grid_data(4, 1, 1.0, cells, true), {}};
  const double t = ray_grid(g, {0.0, 0.5}, {1.0, 0.0}, 0.5, 10.0);
  EXPECT_NEAR(t, 1.5, 0.02);
  EXPECT_EQ(ray_grid(g, {0.0, 0.5}, {-1.0, 0.0}, 0.5, 10.0), kInf);
  EXPECT_EQ(ray_grid(g, {0.0, 0.5}, {1.0, 0.0}, 0.5, 1.0), kInf);  // beyond range
}

}  // namespace
}  // namespace forage
