#include "forage/world/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <variant>

namespace forage {

namespace {

// A sensor-like query range [m] (SensorParams::range defaults to 15 m). The automatic cell is
// never much smaller than a quarter of it, so a sensing query visits a handful of cells
// rather than hundreds.
constexpr double kTypicalRange = 15.0;
constexpr double kMinAutoCell = 1.0;   // [m]
constexpr double kMaxAutoCell = 50.0;  // [m]

// Twice the median obstacle size keeps most obstacles in one to four cells; the median, not
// the mean, so a few long walls (which the grid sends to its overflow list) do not inflate it.
double auto_cell_size(std::span<const Aabb> boxes) {
  if (boxes.empty()) return kMinAutoCell;
  std::vector<double> sizes;
  sizes.reserve(boxes.size());
  for (const Aabb& b : boxes) sizes.push_back(std::max(b.max.x - b.min.x, b.max.y - b.min.y));
  const auto mid = sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2);
  std::nth_element(sizes.begin(), mid, sizes.end());
  const double cell = std::max(2.0 * *mid, 0.25 * kTypicalRange);
  return std::clamp(cell, kMinAutoCell, kMaxAutoCell);
}

// Grid ids of one query. One buffer per thread keeps query() const, thread-safe and free of
// allocation once warm.
std::vector<std::uint32_t>& grid_scratch() {
  thread_local std::vector<std::uint32_t> ids;
  return ids;
}

}  // namespace

World::World(Aabb bounds, std::vector<Obstacle> obstacles, double cell_size)
    : bounds_(bounds), obstacles_(std::move(obstacles)) {
  assert(cell_size >= 0.0 && "World cell_size must be >= 0 (0 = automatic)");
  std::vector<Aabb> boxes;
  std::vector<std::uint32_t> static_ids;  // the grid reports the static obstacles' indices
  for (std::uint32_t i = 0; i < obstacles_.size(); ++i) {
    if (obstacles_[i].is_moving()) {
      moving_ids_.push_back(i);
    } else {
      static_ids.push_back(i);
      boxes.push_back(bounding_box(obstacles_[i].shape));
    }
  }
  static_index_ = GridIndex(boxes, cell_size > 0.0 ? cell_size : auto_cell_size(boxes), 64, static_ids);
}

SurfacePoint World::closest_point(std::uint32_t i, Vec2 p, double t) const {
  const Obstacle& o = obstacles_[i];
  // Static obstacles skip the offset so that p is used exactly as given.
  if (!o.is_moving()) return forage::closest_point(o.shape, p);
  const Vec2 off = offset(i, t);
  SurfacePoint s = forage::closest_point(o.shape, p - off);
  s.point += off;
  return s;
}

double World::signed_distance(std::uint32_t i, Vec2 p, double t) const {
  const Obstacle& o = obstacles_[i];
  if (!o.is_moving()) return forage::signed_distance(o.shape, p);
  return forage::signed_distance(o.shape, p - offset(i, t));
}

namespace {

// How far from p the grid looks for "signed distance <= range". A surface point within range
// of p lies in the obstacle's box, so that box comes within range of p; a negative range (p
// deep inside) still needs p itself in the box. The small margin absorbs the rounding of a
// surface point computed a last bit outside its own bounding box.
double grid_reach(Vec2 p, double range) {
  const double r = std::max(range, 0.0);
  return r + 1e-9 * (1.0 + std::abs(p.x) + std::abs(p.y) + r);
}

}  // namespace

void World::query(Vec2 p, double range, double t, std::vector<ObstacleHit>& out) const {
  thread_local std::vector<std::uint32_t> statics;
  static_near(p, range, statics);
  // A query from no neighbour list is likely cold: ask for every candidate's shape at once, so
  // that their misses overlap rather than follow one another through the shapes' dispatch.
  for (const std::uint32_t i : statics) __builtin_prefetch(&obstacles_[i]);
  query_among(p, range, t, statics, out);
}

void World::static_near(Vec2 p, double reach, std::vector<std::uint32_t>& out) const {
  // The disc, not its square: a third of the square's items are in its corners. The grid
  // reports obstacle indices, in order.
  static_index_.query_disc(p, grid_reach(p, reach), out);
}

void World::query_among(Vec2 p, double range, double t, std::span<const std::uint32_t> statics,
                        std::vector<ObstacleHit>& out) const {
  out.clear();
  // Merge the (sorted) static candidates with the (sorted) moving ones, so the hits come out in
  // increasing obstacle index without a sort.
  std::size_t a = 0;
  std::size_t b = 0;
  while (a < statics.size() || b < moving_ids_.size()) {
    std::uint32_t i = 0;
    if (b == moving_ids_.size() || (a < statics.size() && statics[a] < moving_ids_[b])) {
      i = statics[a++];
    } else {
      i = moving_ids_[b++];
    }
    const Obstacle& o = obstacles_[i];
    // A grid may be huge: look no further than the range. (A scenario's grids are static; one
    // moved in code goes the general way.)
    const SurfacePoint s = std::holds_alternative<Grid>(o.shape) && !o.is_moving()
                               ? closest_point_within(o.shape, p, range)
                               : closest_point(i, p, t);
    if (s.distance <= range) out.push_back({i, s});
  }
}

RayHit World::ray_cast(Vec2 p, Vec2 u, double range, double t) const {
  RayHit best{std::numeric_limits<double>::infinity(), 0};
  auto consider = [&](std::uint32_t i, Vec2 origin) {
    // Looking no further than the nearest hit so far also bounds a grid's sphere tracing.
    const double s = ray_shape(obstacles_[i].shape, origin, u, std::min(range, best.distance));
    if (s < best.distance || (s == best.distance && i < best.index)) best = {s, i};
  };
  static_index_.walk_ray(p, u, range, [&](std::uint32_t i) {
    consider(i, p);
    return best.distance;
  });
  for (const std::uint32_t i : moving_ids_) consider(i, p - offset(i, t));
  return best;
}

double World::clearance(Vec2 p, double range, double t) const {
  std::vector<std::uint32_t>& ids = grid_scratch();
  static_index_.query_disc(p, grid_reach(p, range), ids);
  return clearance_among(p, range, t, ids);
}

double World::clearance_among(Vec2 p, double range, double t, std::span<const std::uint32_t> statics) const {
  // Statics beyond range change nothing: the least starts at range (and a grid is searched no
  // further than the least so far).
  double best = range;
  for (const std::uint32_t i : statics) {
    const Shape& shape = obstacles_[i].shape;
    const double d = std::holds_alternative<Grid>(shape) ? closest_point_within(shape, p, best).distance
                                                         : signed_distance(i, p, t);
    best = std::min(best, d);
  }
  for (const std::uint32_t i : moving_ids_) best = std::min(best, signed_distance(i, p, t));
  return best;
}

}  // namespace forage
