#pragma once
// The cells of a uniform grid that a ray crosses, in order (Amanatides & Woo, "A Fast Voxel
// Traversal Algorithm for Ray Tracing", Eurographics 1987): one step per cell, so a ray costs the
// cells it crosses. Shared by the world's spatial index (ray casts) and a robot's occupancy
// memory (marking the cells along each lidar ray).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "forage/geometry/vec2.hpp"

namespace forage {

/// Cuts [t0, t1] down to the part of the line o + t d inside the box [lo, hi] (Liang & Barsky
/// 1984); false when none of it is.
inline bool clip_to_box(Vec2 o, Vec2 d, Vec2 lo, Vec2 hi, double& t0, double& t1) {
  const double from[2] = {o.x, o.y};
  const double delta[2] = {d.x, d.y};
  const double low[2] = {lo.x, lo.y};
  const double high[2] = {hi.x, hi.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (delta[axis] == 0.0) {
      if (from[axis] < low[axis] || from[axis] > high[axis]) return false;
      continue;
    }
    double ta = (low[axis] - from[axis]) / delta[axis];
    double tb = (high[axis] - from[axis]) / delta[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return t0 <= t1;
}

/// Visits the cells (cx, cy) of the grid with cells of side `cell` from `origin`, nx x ny of
/// them, that the ray o + s u (u a unit vector) crosses for s in [s0, s1], in order, starting
/// with the cell holding o + s0 u (clamped to the grid). visit(cx, cy, exit) gets the s at which
/// the ray leaves the cell and returns false to stop. Ends on leaving the grid or passing s1.
template <class Visit>
void walk_grid_cells(Vec2 origin, double cell, std::int64_t nx, std::int64_t ny, Vec2 o, Vec2 u, double s0, double s1,
                     Visit&& visit) {
  if (nx <= 0 || ny <= 0 || !(s0 <= s1)) return;
  const Vec2 entry = o + u * s0;
  auto index = [cell](double x, double lo, std::int64_t n) {
    const double raw = std::floor((x - lo) / cell);
    return raw <= 0.0 ? std::int64_t{0} : raw >= static_cast<double>(n - 1) ? n - 1 : static_cast<std::int64_t>(raw);
  };
  std::int64_t cx = index(entry.x, origin.x, nx);
  std::int64_t cy = index(entry.y, origin.y, ny);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::int64_t step_x = u.x > 0.0 ? 1 : -1;
  const std::int64_t step_y = u.y > 0.0 ? 1 : -1;
  // The ray's s where it crosses the next vertical and horizontal cell lines.
  double next_x = u.x == 0.0 ? kInf : (origin.x + static_cast<double>(cx + (u.x > 0.0 ? 1 : 0)) * cell - o.x) / u.x;
  double next_y = u.y == 0.0 ? kInf : (origin.y + static_cast<double>(cy + (u.y > 0.0 ? 1 : 0)) * cell - o.y) / u.y;
  const double delta_x = u.x == 0.0 ? kInf : cell / std::abs(u.x);
  const double delta_y = u.y == 0.0 ? kInf : cell / std::abs(u.y);
  for (;;) {
    const double exit = std::min(next_x, next_y);
    if (!visit(cx, cy, exit) || exit > s1) return;
    if (next_x < next_y) {
      cx += step_x;
      next_x += delta_x;
      if (cx < 0 || cx >= nx) return;
    } else {
      cy += step_y;
      next_y += delta_y;
      if (cy < 0 || cy >= ny) return;
    }
  }
}

}  // namespace forage
