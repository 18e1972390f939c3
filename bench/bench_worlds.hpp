#pragma once
// Seeded random worlds for the benchmarks: discs at constant density, and swarms among them.

#include <cstdint>

#include "forage/world/scenario.hpp"

namespace forage::bench {

/// n discs of radius 1-4 m, uniformly in a square of side sqrt(n / density) [m].
std::vector<Obstacle> random_discs(std::size_t n, double side, std::uint64_t seed);

/// The swarm benchmark's world: a side x side square with `discs` random discs and `robots`
/// robots at random free starts, each with a random free goal at least side/3 away, planner swbfo.
/// Valid by construction (starts clear of discs and of each other). memory: swbfo's `memory`.
Scenario swarm_scenario(std::size_t robots, std::size_t discs, double side, std::uint64_t seed, double memory = 0.0);

}  // namespace forage::bench
