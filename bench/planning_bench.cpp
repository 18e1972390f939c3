// One swbfo planning step (sample 100 bacteria, score them, select) with 1, 10 and 100 sensed
// obstacles around the robot.

#include <benchmark/benchmark.h>

#include <random>

#include "forage/planning/memory_map.hpp"
#include "forage/planning/swbfo.hpp"

namespace forage {
namespace {

void BM_SwbfoPlanningStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Rng rng(7);
  std::vector<Shape> shapes;
  std::vector<SensedObstacle> sensed;
  shapes.reserve(n);
  const Vec2 p{0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    // Discs 3-15 m away in every direction, within the 15 m sensor range.
    const double a = 2.0 * 3.14159265358979 * static_cast<double>(i) / static_cast<double>(n);
    const double d = 3.0 + 12.0 * static_cast<double>((i * 7919) % 97) / 97.0;
    shapes.push_back(Circle{from_angle(a) * (d + 1.0), 1.0});
  }
  for (const Shape& s : shapes) sensed.push_back({.shape = &s, .surface = closest_point(s, p)});
  Observation obs;
  obs.pose = {p, 0.0};
  obs.goal = {300.0, 200.0};
  obs.obstacles = sensed;
  const SwbfoParams params;
  for (auto _ : state) benchmark::DoNotOptimize(bfo_forage(obs, params, Scale{}, rng));
  state.SetItemsProcessed(state.iterations());
  state.counters["sensed"] = static_cast<double>(n);
}
BENCHMARK(BM_SwbfoPlanningStep)->Arg(1)->Arg(10)->Arg(100);

// swbfo's memory: one distance-to-goal field (Dijkstra over the window round robot and goal)
// on a map of a maze-like world of walls every 6 m, the window side given in metres. The map is
// filled as a robot's sensing would fill it.
void BM_MemoryField(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  const Aabb bounds{{0.0, 0.0}, {side, side}};
  MemoryMap map(bounds, 0.5);
  std::vector<Shape> walls;
  for (double y = 6.0; y < side; y += 6.0) walls.push_back(Wall{{{0.0, y}, {side - 8.0, y}}, 1.0});
  std::vector<SensedObstacle> sensed;
  for (const Shape& w : walls) sensed.push_back({.shape = &w});
  Observation obs;
  obs.sensor_range = 2.0 * side;  // everything in view: the whole map known
  obs.pose = {{side / 2, side / 2}, 0.0};
  obs.obstacles = sensed;
  map.sense(obs, 1.0, nullptr);
  GoalField field;
  for (auto _ : state) {
    field.compute(map, {side - 2.0, side - 2.0}, {2.0, 2.0}, {}, FieldRule::Plan);
    benchmark::DoNotOptimize(field.at({2.0, 2.0}));
  }
  state.counters["cells"] = (side / 0.5) * (side / 0.5);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MemoryField)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

// A field cut round the robot as swbfo makes it at swarm scale: a 1 km arena at swbfo's
// resolution (0.25 m), a goal 1.4 km off, the window 30 m (twice the default sensor range), so
// the box is 249 cells a side. The whole arena is known: a wall every 6 m, as BM_MemoryField's.
// Arg 1 takes in the walls beyond the box (walls_beyond, the coarse field over every known
// block): its cost when a robot's window has grown, against Arg 0, the octile bound alone.
// Arg 2 is Arg 0 focused on the robot as swbfo focuses it (one sensor range, 15 m): the cells
// it values, of the box's, are in `valued`.
void BM_CutField(benchmark::State& state) {
  const double side = 1000.0;
  MemoryMap map({{0.0, 0.0}, {side, side}}, 0.25);
  for (double y = 6.0; y < side; y += 6.0) {
    for (double x = 0.0; x < side - 8.0; x += 0.25) {
      const auto [ix, iy] = map.cell_of({x, y});
      map.add(ix, iy, kMapSolid | kMapTight | kMapRoomy);
    }
  }
  GoalField field;
  const Vec2 robot{10.0, 10.0}, goal{990.0, 990.0};
  for (auto _ : state) {
    field.compute(map, goal, robot, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 30.0, 2.0, state.range(0) == 1,
                  state.range(0) == 2 ? 15.0 : GoalField::kInfinity);
    benchmark::DoNotOptimize(field.at(robot));
  }
  state.counters["cells"] = static_cast<double>(field.cells());
  state.counters["valued"] = static_cast<double>(field.valued_cells());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CutField)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace forage
