// The swarm benchmark: 10 to 10,000 robots planning with swbfo (100 bacteria) in a 1 km x 1 km
// world of 5,000 random discs, on every core. It reports robot-steps per second: one robot
// advanced by one tick (sense, plan, track, integrate, collide), samples not recorded.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>

#include "forage/generators/generators.hpp"
#include "forage/io/parallel_executor.hpp"
#include "forage/sim/simulation.hpp"

namespace forage {
namespace {

/// The process's peak resident memory so far [bytes] (Linux reports kilobytes).
double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);
}

/// Steps sim 20 ticks untimed (past the start, when every robot plans at once), then one tick an
/// iteration; returns the robot-steps timed.
std::size_t time_ticks(benchmark::State& state, Simulation& sim, std::size_t robots) {
  for (int k = 0; k < 20; ++k) sim.step();
  std::size_t steps = 0;
  for (auto _ : state) {
    sim.step();
    steps += robots;
  }
  return steps;
}

void BM_Swarm(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  const auto discs = static_cast<std::size_t>(state.range(1));
  // 5,000 discs to the km^2: BM_Swarm/100000/50000 has ten times the robots and the discs on
  // ten times the area of BM_Swarm/10000/5000.
  const double side = 1000.0 * std::sqrt(static_cast<double>(discs) / 5000.0);
  const auto executor = io::make_parallel_executor(0);
  Simulation sim(swarm_world(5, robots, discs, side), nullptr,
                 {.executor = executor.get(), .record_every = 0});
  const std::size_t steps = time_ticks(state, sim, robots);
  state.counters["robot_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["robots"] = static_cast<double>(robots);
  state.counters["peak_rss_MB"] = peak_rss_bytes() / 1e6;
}
BENCHMARK(BM_Swarm)
    ->Args({10, 5000})
    ->Args({100, 5000})
    ->Args({1000, 5000})
    ->Args({10000, 5000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// A 100,000-robot swarm at the same density (3.2 km a side): a handful of ticks, each about a
// second on two cores. Its peak memory is the process's, with every benchmark before it.
BENCHMARK(BM_Swarm)->Args({100000, 50000})->Iterations(10)->Unit(benchmark::kMillisecond)->UseRealTime();

// BM_Swarm with swbfo's default, memory 1: every robot maps what it senses, takes in what the
// swarm maps, and descends its distance-to-goal field (docs/algorithms/swbfo.md, "Memory").
// Same world, robots, goals and tick as BM_Swarm/N/5000. bytes_per_robot: what the planners
// hold (map tiles and fields, a shared field counted once per holder), averaged, after the run.
// BM_Swarm/1000/5000 runs beside it so that the ratio is measured under the same load.
void BM_SwarmMemory(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  const auto executor = io::make_parallel_executor(0);
  Simulation sim(swarm_world(5, robots, 5000, 1000.0, 1.0), nullptr,
                 {.executor = executor.get(), .record_every = 0});
  const std::size_t steps = time_ticks(state, sim, robots);
  state.counters["robot_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["robots"] = static_cast<double>(robots);
  state.counters["bytes_per_robot"] = static_cast<double>(sim.planner_memory_bytes()) / static_cast<double>(robots);
}
// A fixed number of ticks: fields are repaired or made anew every few seconds, not every tick,
// so a few ticks would not show their cost. The first 100 after the 20 are the start, when every
// robot's first field meets the swarm's first views and most refreshes are new fields; in 600
// (30 s), from the 10th second on, repairs outnumber new fields three to one, as on a long run.
BENCHMARK(BM_SwarmMemory)->Arg(1000)->Iterations(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SwarmMemory)->Arg(1000)->Iterations(600)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SwarmMemory)->Arg(10000)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same at constant density: the world's side grows with sqrt(robots), so that each robot
// senses as many robots and discs whatever the swarm size. Scaling here is the implementation's;
// in BM_Swarm more robots in the same square also means more robots to sense and avoid.
void BM_SwarmConstantDensity(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  const double side = 1000.0 * std::sqrt(static_cast<double>(robots) / 1000.0);
  const auto discs = static_cast<std::size_t>(5000.0 * (side / 1000.0) * (side / 1000.0));
  const auto executor = io::make_parallel_executor(0);
  Simulation sim(swarm_world(5, robots, discs, side), nullptr, {.executor = executor.get(), .record_every = 0});
  const std::size_t steps = time_ticks(state, sim, robots);
  state.counters["robot_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["side_m"] = side;
}
BENCHMARK(BM_SwarmConstantDensity)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SwarmConstantDensity)->Arg(100000)->Iterations(10)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same on one thread, timed by CPU time: the cost per robot-step of the implementation,
// which a shared machine's load disturbs far less than wall-clock time on every core. The
// cost exponent (time per tick against robots, at constant density) is read from these.
// 10,000 robots at 5,000 discs a km^2, as BM_Swarm/10000/5000: `forage generate swarm --seed 5
// --size N`'s world (generate_swarm). Every size times the same ten
// ticks, the 21st to the 30th: a tick costs more as a run goes on (at 10,000 robots, ticks 21-50
// cost 6% more a robot-step than ticks 21-25), so different stretches would not compare.
void BM_SwarmSerialConstantDensity(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  Simulation sim(generate_swarm(5, static_cast<int>(robots)), nullptr, {.executor = nullptr, .record_every = 0});
  const std::size_t steps = time_ticks(state, sim, robots);
  state.counters["cpu_us_per_robot_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["side_m"] = sim.scenario().bounds.max.x;
}
BENCHMARK(BM_SwarmSerialConstantDensity)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace forage
