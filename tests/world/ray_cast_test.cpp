// Ray casts: each shape on hand-computed cases, and the world's indexed cast against brute
// force over every obstacle on seeded random worlds (the nanoflann way).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "forage/world/world.hpp"

namespace forage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RayShape, HandComputedHits) {
  EXPECT_NEAR(ray_shape(Circle{{5, 0}, 1}, {0, 0}, {1, 0}, 10), 4.0, 1e-12);
  EXPECT_EQ(ray_shape(Circle{{5, 0}, 1}, {0, 0}, {0, 1}, 10), kInf);
  EXPECT_EQ(ray_shape(Circle{{5, 0}, 1}, {0, 0}, {1, 0}, 3.9), kInf);  // beyond the range
  // A wall 1 m thick along x = 3: its face at x = 2.5.
  EXPECT_NEAR(ray_shape(Wall{{{3, -5}, {3, 5}}, 1.0}, {0, 0}, {1, 0}, 10), 2.5, 1e-12);
  // A square [2, 4] x [-1, 1]: from the side at 45 degrees it enters at (2, 2 - 2)...
  const Polygon square{{{2, -1}, {4, -1}, {4, 1}, {2, 1}}};
  EXPECT_NEAR(ray_shape(square, {0, 0}, {1, 0}, 10), 2.0, 1e-12);
  EXPECT_NEAR(ray_shape(square, {0, -2}, normalized(Vec2{1, 1}), 10), std::sqrt(8.0), 1e-12);
  EXPECT_EQ(ray_shape(square, {3, 0}, {1, 0}, 10), 0.0);  // from inside
}

TEST(RayShape, GridStopsAtTheCell) {
  // One blocked cell [2, 3] x [0, 1] of a 4 x 1 grid.
  const Grid g{make_grid_data(4, 1, 1.0, {CellState::Free, CellState::Free, CellState::Occupied, CellState::Free}, true),
               {0.0, 0.0}};
  EXPECT_NEAR(ray_shape(g, {0.0, 0.5}, {1, 0}, 10), 2.0, 0.02);
  EXPECT_EQ(ray_shape(g, {0.0, 0.5}, {-1, 0}, 10), kInf);
}

std::vector<Obstacle> random_obstacles(std::mt19937_64& rng, int n, double side, bool moving) {
  std::uniform_real_distribution<double> at(0.0, side), size(0.1, 2.0), unit(-1.0, 1.0);
  std::vector<Obstacle> out;
  for (int k = 0; k < n; ++k) {
    const Vec2 c{at(rng), at(rng)};
    const Vec2 v = moving && k % 7 == 0 ? Vec2{unit(rng), unit(rng)} : Vec2{};
    switch (k % 3) {
      case 0: out.push_back({Circle{c, size(rng)}, v}); break;
      case 1: out.push_back({Wall{{c, c + Vec2{unit(rng), unit(rng)} * 4.0}, size(rng) * 0.5}, v}); break;
      default: {
        const double s = size(rng);
        out.push_back({Polygon{{c, c + Vec2{s, 0}, c + Vec2{s, s}}}, v});
      }
    }
  }
  return out;
}

TEST(WorldRayCast, MatchesBruteForceOnRandomWorlds) {
  std::mt19937_64 rng(13);
  for (int world = 0; world < 6; ++world) {
    const double side = 40.0 + 30.0 * world;
    const World w({{0, 0}, {side, side}}, random_obstacles(rng, 50 + 80 * world, side, world % 2 == 1),
                  world % 3 == 0 ? 0.0 : 2.0 + world);
    std::uniform_real_distribution<double> at(0.0, side), angle(-3.2, 3.2);
    for (int ray = 0; ray < 400; ++ray) {
      const Vec2 o{at(rng), at(rng)};
      const Vec2 u = from_angle(angle(rng));
      const double range = 15.0;
      const double t = 3.0;
      double best = kInf;
      for (std::uint32_t i = 0; i < w.obstacles().size(); ++i) {
        best = std::min(best, ray_shape(w.obstacles()[i].shape, o - w.offset(i, t), u, range));
      }
      const RayHit hit = w.ray_cast(o, u, range, t);
      ASSERT_EQ(hit.distance, best) << "world " << world << " ray " << ray;
      if (std::isfinite(best)) {
        EXPECT_EQ(ray_shape(w.obstacles()[hit.index].shape, o - w.offset(hit.index, t), u, range), best);
      }
    }
  }
}

}  // namespace
}  // namespace forage
