#pragma once
// Shortest paths on a lattice of cells: the octile metric of grid benchmarks (MovingAI), and the
// optimal path of a disc among obstacles that include occupancy grids, where the visibility
// graph of optimal_path.hpp would need a corner per cell.

#include <cstdint>
#include <optional>
#include <span>

#include "forage/geometry/grid.hpp"
#include "forage/geometry/shapes.hpp"
#include "forage/world/world.hpp"

namespace forage {

struct Cell {
  std::int32_t x = 0;  ///< column
  std::int32_t y = 0;  ///< row, 0 at the bottom (GridData's rows)
};

/// Octile distance between the centres of two free cells [cells]: moves to the 8 neighbours,
/// 1 straight and sqrt(2) diagonal, a diagonal move only when both cells it passes beside are
/// free (no corner cutting), as MovingAI's .scen files compute it (Sturtevant 2012). none when
/// either cell is blocked or outside the grid, or the goal cannot be reached.
std::optional<double> octile_distance(const GridData& grid, Cell start, Cell goal);

struct OptimalPath;

/// The shortest path of a disc whose centre keeps `clearance` from every static obstacle,
/// inside bounds, found on a lattice of cells of side `cell` aligned with `anchor`: A* over
/// the cell centres whose clearance holds (octile moves, no corner cutting), then the corners
/// pulled tight where a straight segment keeps the clearance (sphere tracing, so a segment may
/// graze an obstacle by at most cell / 1000). An upper
/// bound on the true shortest length, within a few percent of it for cells small beside the
/// gaps. none when no path is found.
std::optional<OptimalPath> lattice_shortest_path(const Aabb& bounds, std::span<const Obstacle> obstacles, Vec2 start,
                                                 Vec2 goal, double clearance, double cell, Vec2 anchor);

}  // namespace forage
