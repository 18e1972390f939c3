// Sensing (World::query within the 15 m sensor range) in worlds of 10^2 to 10^6 discs at the
// same density: with the spatial index its cost depends on the discs near the robot, not on
// how many the world holds, so it must stay flat.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "forage/generators/generators.hpp"
#include "forage/sim/robot_step.hpp"

namespace forage {
namespace {

/// Times World::query from 1024 random points of the square [0, side]^2, in turn, and counts
/// what each sees (the counter sensed_per_query).
void time_queries(benchmark::State& state, const World& world, double side, double range, std::mt19937_64& rng) {
  std::vector<Vec2> queries(1024);
  for (Vec2& q : queries) {
    q = {side * static_cast<double>(rng() >> 11) * 0x1.0p-53, side * static_cast<double>(rng() >> 11) * 0x1.0p-53};
  }
  std::vector<ObstacleHit> hits;
  std::size_t k = 0, seen = 0;
  for (auto _ : state) {
    world.query(queries[k++ & 1023], range, 0.0, hits);
    seen += hits.size();
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["sensed_per_query"] = static_cast<double>(seen) / static_cast<double>(state.iterations());
}

void BM_Sensing(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double density = 0.005;  // discs per m^2: the swarm benchmark's 5,000 per km^2
  const double side = std::sqrt(static_cast<double>(n) / density);
  const World world({{0.0, 0.0}, {side, side}}, random_discs(n, side, 11));
  std::mt19937_64 rng(3);
  time_queries(state, world, side, 15.0, rng);
  state.counters["obstacles"] = static_cast<double>(n);
}
BENCHMARK(BM_Sensing)->Arg(100)->Arg(10000)->Arg(1000000);

// Sensing as the simulator does it: a robot driving 0.1 m a tick (2 m/s in 0.05 s) through
// the same worlds, its static obstacles from its neighbour list (sim/robot_step.hpp), taken
// again from the index each time it has left its skin (1.5 m: a tenth of the range).
void BM_SensingOnTheMove(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double density = 0.005;
  const double side = std::sqrt(static_cast<double>(n) / density);
  const World world({{0.0, 0.0}, {side, side}}, random_discs(n, side, 11));
  std::mt19937_64 rng(3);
  // 64 robots, each on a straight line from a random point, taking turns as in a swarm.
  std::vector<Vec2> at(64), heading(64);
  std::vector<NeighbourList> lists(64, NeighbourList(1.5));
  for (std::size_t k = 0; k < at.size(); ++k) {
    at[k] = {side * static_cast<double>(rng() >> 11) * 0x1.0p-53, side * static_cast<double>(rng() >> 11) * 0x1.0p-53};
    const double a = 6.283185307179586 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    heading[k] = Vec2{std::cos(a), std::sin(a)} * 0.1;
  }
  std::vector<ObstacleHit> hits;
  std::size_t k = 0, seen = 0;
  for (auto _ : state) {
    const std::size_t r = k++ & 63;
    at[r] = at[r] + heading[r];
    if (at[r].x < 0.0 || at[r].y < 0.0 || at[r].x > side || at[r].y > side) heading[r] = heading[r] * -1.0;
    world.query_among(at[r], 15.0, 0.0, lists[r].around(world, at[r], 15.0), hits);
    seen += hits.size();
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["sensed_per_query"] = static_cast<double>(seen) / static_cast<double>(state.iterations());
  state.counters["obstacles"] = static_cast<double>(n);
}
BENCHMARK(BM_SensingOnTheMove)->Arg(100)->Arg(10000)->Arg(1000000);

// A lidar scan (720 rays over 270 degrees, 15 m, as World::ray_cast casts them for each robot)
// from random points in worlds of 10^2, 10^4 and 10^6 discs at the same density: each ray walks
// the spatial index's cells up to its first hit, so the cost must stay flat in the disc count.
void BM_LidarScan(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double density = 0.005;  // as BM_Sensing
  const double side = std::sqrt(static_cast<double>(n) / density);
  const World world({{0.0, 0.0}, {side, side}}, random_discs(n, side, 11), 7.5);
  std::mt19937_64 rng(3);
  std::vector<Vec2> origins(256);
  for (Vec2& q : origins) {
    q = {side * static_cast<double>(rng() >> 11) * 0x1.0p-53, side * static_cast<double>(rng() >> 11) * 0x1.0p-53};
  }
  constexpr int kRays = 720;
  constexpr double kFov = 4.71238898038469;
  std::size_t k = 0, returns = 0;
  for (auto _ : state) {
    const Vec2 o = origins[k++ & 255];
    for (int i = 0; i < kRays; ++i) {
      const RayHit hit = world.ray_cast(o, from_angle(-0.5 * kFov + kFov * i / (kRays - 1)), 15.0, 0.0);
      returns += std::isfinite(hit.distance) ? 1 : 0;
    }
  }
  state.SetItemsProcessed(state.iterations() * kRays);
  state.counters["returns_per_scan"] = static_cast<double>(returns) / static_cast<double>(state.iterations());
  state.counters["obstacles"] = static_cast<double>(n);
}
BENCHMARK(BM_LidarScan)->Arg(100)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

// Sensing on an occupancy grid of 0.05 m cells, 20% of them blocked in 1 m blocks, from 200 x
// 200 to 4,000 x 4,000 cells (10 m to 200 m a side), with a 5 m sensor: the distance transform
// and the per-column runs keep one query within the range, so the cost must stay flat. (The
// 4,000 x 4,000 grid takes about 150 MB and a few seconds to build.)
void BM_GridSensing(benchmark::State& state) {
  const auto n = static_cast<std::int32_t>(state.range(0));
  const double h = 0.05;
  std::vector<CellState> cells(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), CellState::Free);
  std::mt19937_64 rng(5);
  const std::int32_t block = 20;  // cells: 1 m
  for (std::int32_t by = 0; by < n / block; ++by) {
    for (std::int32_t bx = 0; bx < n / block; ++bx) {
      if (rng() % 5 != 0) continue;
      for (std::int32_t j = by * block; j < (by + 1) * block; ++j) {
        for (std::int32_t i = bx * block; i < (bx + 1) * block; ++i) cells[static_cast<std::size_t>(j) * n + i] = CellState::Occupied;
      }
    }
  }
  const Grid grid{make_grid_data(n, n, h, std::move(cells), true), {}};
  const double side = n * h;
  const World world({{0.0, 0.0}, {side, side}}, {Obstacle{grid, {}}});
  time_queries(state, world, side, 5.0, rng);
  state.counters["cells"] = static_cast<double>(n) * n;
}
BENCHMARK(BM_GridSensing)->Arg(200)->Arg(4000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace forage
