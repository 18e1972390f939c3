#pragma once
// Random scenarios, so that suites of any size can be made. Each generator is a pure function of
// its seed and size: it owns its generator (std::mt19937_64, whose output the standard fixes,
// with our own conversions to ranges), so the same seed and size give the same scenario on every
// platform. Coordinates are rounded to the centimetre. Every scenario it returns passes
// validate() and is solvable: its robot has a shortest path to its goal (optimal_path.hpp). A
// draw that is not is discarded and the next draw, from a seed derived from (seed, attempt),
// is taken; the number of draws is bounded.
//
// One robot, r1, with the default body, sensor and simulation; no planner section, so the
// default planner (or a bench's) applies. The exception is swarm, the swarm benchmark's world,
// which has many robots and a planner section, keeps its coordinates unrounded and is not
// checked for solvability (see generate_swarm).

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "forage/world/scenario.hpp"

namespace forage {

enum class GeneratorKind : std::uint8_t { Forest, Traps, Maze, Rooms, Swarm };

/// "forest", "traps", "maze", "rooms", "swarm".
std::string_view to_string(GeneratorKind kind);
std::optional<GeneratorKind> generator_from_string(std::string_view name);

/// forest: size = number of discs, 1 to 400 (default 40). Radii 1 to 4 m, at least 2 m of gap
/// between any two discs (twice the default body), on a square map whose side grows as
/// 16 m * sqrt(size) (at least 40 m); start near the bottom edge, goal near the top.
inline constexpr int kDefaultForestSize = 40;
Scenario generate_forest(std::uint64_t seed, int size = kDefaultForestSize);

/// traps: size = number of pockets, 1 to 20 (default 3). Each pocket is an L, a U or a comb
/// (a U with 1 to 3 inner teeth at least 5 m apart) of 1 m walls, 15 to 40 m wide and 10 to
/// 25 m deep, lying across the straight line from start to goal with its opening facing the
/// robot, as the thesis's s2-u-shape; one pocket per 50 m along a 100 m wide map.
inline constexpr int kDefaultTrapsSize = 3;
Scenario generate_traps(std::uint64_t seed, int size = kDefaultTrapsSize);

/// maze: size = cells per side, 2 to 30 (default 8). A perfect maze (randomised depth-first
/// search) of 6 m cells with 1 m walls, a tenth of its inner walls then removed so that it has
/// loops; start in the bottom-left cell, goal in the top-right one.
inline constexpr int kDefaultMazeSize = 8;
Scenario generate_maze(std::uint64_t seed, int size = kDefaultMazeSize);

/// rooms: a 10 S x 8 S room (S = scale, 0.01 to 100, default 1) split by a partition wall
/// 0.1 S thick with one door 2.5 to 4 body diameters wide, and 3 to 6 square boxes of side 0.4 S
/// to 1.2 S; a start in one half, the goal in the other. Everything scales with S, the robot
/// too: radius 0.2 S, wheel base 0.32 S, 1 S m/s, 2 S m/s^2, a 5 S sensor, max_time 120 s; no
/// planner section and no goal_tolerance, so every default is the one derived from that robot.
/// Named rooms-s<S>-<seed> ("rooms-s1-7"), so each scale is a suite of its own.
inline constexpr double kDefaultRoomsScale = 1.0;
Scenario generate_rooms(std::uint64_t seed, double scale = kDefaultRoomsScale);

/// n discs of radius uniform in [1, 4] m, their centres uniform in [0, side]^2, drawn in order
/// (x, y, radius) from std::mt19937_64(seed): overlapping as they fall. The sensing benchmarks'
/// worlds, and the swarm's.
std::vector<Obstacle> random_discs(std::size_t n, double side, std::uint64_t seed);

/// The swarm benchmark's world (bench/swarm_bench.cpp; docs/PERFORMANCE.md, "the workload"):
/// a side x side square [m] (side >= 20) of `discs` random_discs(discs, side, seed) and `robots`
/// robots with the default body and sensor. Each start is at least 3 m from every other and 2 m
/// clear of every disc; each goal 3 m clear of every disc and at least side/3 from its start; all
/// drawn uniformly, 5 m or more inside the bounds, from std::mt19937_64(seed + 1). The planner is
/// swbfo with 100 bacteria, `memory` as given, and the goal's Gaussian widened with the world to
/// peak at side/2 (w_goal = 2 / side^2), its depth h_goal = side / 20 keeping its pull at the
/// peak, which goes as h_goal * sqrt(w_goal), at the defaults' for this body. sim.max_time
/// is the time to drive three times the longest start-to-goal line at top speed. Throws
/// InputError when side < 20 or either count exceeds kMaxSwarmRobots, and std::runtime_error
/// when no free point turns up in 10^6 draws (a world so dense it cannot hold the robots).
/// Not checked for solvability: discs fall where they fall, so a pocket enclosed by overlapping
/// discs may hold a start or a goal (about 11% of the ground is covered at the benchmark's
/// density). Coordinates are not rounded, so the file `forage generate swarm` writes reads back
/// as exactly this world.
inline constexpr std::size_t kMaxSwarmRobots = 100000;
Scenario swarm_world(std::uint64_t seed, std::size_t robots, std::size_t discs, double side, double memory = 0.0);

/// swarm: size = robots, 100 to 100,000 (default 10,000), at the swarm benchmark's constant
/// density: swarm_world with size / 2 discs in a square of side 1 km * sqrt(size / 10,000)
/// (10,000 robots and 5,000 discs per km^2), memory 0. Seed 5 is the benchmark's:
/// `forage generate swarm --seed 5` is BM_Swarm/10000/5000's world and robots, and size 100,000
/// is BM_Swarm/100000/50000's.
inline constexpr int kDefaultSwarmSize = 10000;
Scenario generate_swarm(std::uint64_t seed, int size = kDefaultSwarmSize);

/// The generator of kind, with its default size when size is none. Throws InputError (field
/// "size") when size is out of its range.
Scenario generate(GeneratorKind kind, std::uint64_t seed, std::optional<int> size = std::nullopt);

}  // namespace forage
