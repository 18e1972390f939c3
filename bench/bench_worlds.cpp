#include "bench_worlds.hpp"

#include <cmath>
#include <random>
#include <string>
#include <unordered_map>

#include "forage/validation/validate.hpp"
#include "forage/world/spatial_index.hpp"

namespace forage::bench {

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

std::vector<Obstacle> random_discs(std::size_t n, double side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Obstacle> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back({Circle{{uniform(rng, 0.0, side), uniform(rng, 0.0, side)}, uniform(rng, 1.0, 4.0)}, {}});
  }
  return out;
}

Scenario swarm_scenario(std::size_t robots, std::size_t discs, double side, std::uint64_t seed, double memory) {
  Scenario s;
  s.name = "swarm-bench";
  s.bounds = {{0.0, 0.0}, {side, side}};
  s.obstacles = random_discs(discs, side, seed);
  // The goal's Gaussian has a scale: its pull peaks at D = 1/sqrt(2 w_goal), 100 diameters with
  // the defaults, and vanishes beyond a few times that. Goals here are side/3 to side*sqrt(2)
  // away, so the Gaussian is widened with the world to peak at side/2 (500 m in the 1 km world),
  // and its depth h_goal grows with that width, which keeps h_goal * sqrt(w_goal), its pull at
  // the peak. So a robot's task looks the same in every world at constant density, and the cost
  // of a robot-step does not change with the side for that reason. (A fixed width, tuned to
  // 1 km, left the goals of the 3.2 km world out of reach: its robots retreated four times as
  // often.) memory 0 by default: the thesis's method, whose cost per tick BM_Swarm has
  // tracked; BM_SwarmMemory runs memory 1.
  s.planner = PlannerConfig{.name = "swbfo",
                            .params = {{"bacteria", 100},
                                       {"w_goal", 2.0 / (side * side)},
                                       {"h_goal", 0.05 * side},
                                       {"memory", memory}}};
  s.sim.max_time = 4e4;  // no run here ends by time; within validate()'s 1e6 ticks
  const World world = make_world(s);
  std::mt19937_64 rng(seed + 1);
  // Starts already taken, by 4 m cell, so that each new one is checked against its neighbours only.
  std::unordered_map<std::int64_t, std::vector<Vec2>> taken;
  auto cell_of = [](Vec2 p, int dx, int dy) {
    return (static_cast<std::int64_t>(std::floor(p.x / 4.0)) + dx) * 1000003 +
           static_cast<std::int64_t>(std::floor(p.y / 4.0)) + dy;
  };
  auto free_point = [&](double margin) {
    for (;;) {
      const Vec2 p{uniform(rng, 5.0, side - 5.0), uniform(rng, 5.0, side - 5.0)};
      if (world.clearance(p, margin, 0.0) >= margin) return p;
    }
  };
  for (std::size_t i = 0; i < robots; ++i) {
    Vec2 start;
    bool clear = false;
    while (!clear) {
      start = free_point(2.0);
      clear = true;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const auto it = taken.find(cell_of(start, dx, dy));
          if (it == taken.end()) continue;
          for (Vec2 q : it->second) clear = clear && distance(q, start) > 3.0;
        }
      }
    }
    taken[cell_of(start, 0, 0)].push_back(start);
    Vec2 goal = free_point(3.0);
    while (distance(goal, start) < side / 3.0) goal = free_point(3.0);
    s.robots.push_back({.name = "r" + std::to_string(i), .start = start, .goal = goal});
  }
  if (robots <= 1000) validate(s);
  return s;
}

}  // namespace forage::bench
