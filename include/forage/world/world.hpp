#pragma once
// The true world: bounds and obstacles, each a shape moving at constant velocity. Only the
// simulator and sensing see it; planners see an Observation (sensing/observation.hpp).

#include <cstdint>
#include <span>
#include <vector>

#include "forage/geometry/shapes.hpp"
#include "forage/world/spatial_index.hpp"

namespace forage {

struct Obstacle {
  Shape shape;      ///< the shape at t = 0
  Vec2 velocity;    ///< constant [m/s]
  bool is_moving() const { return velocity.x != 0.0 || velocity.y != 0.0; }
};

/// An obstacle near a query point, with its surface relation to that point.
struct ObstacleHit {
  std::uint32_t index = 0;  ///< index into World::obstacles()
  SurfacePoint surface;     ///< closest point at the query time, and signed distance to it
};

/// What a ray met first.
struct RayHit {
  double distance = 0.0;    ///< along the ray [m]; +inf: nothing within the range
  std::uint32_t index = 0;  ///< index into World::obstacles(), when distance is finite
};

class World {
 public:
  World() = default;
  /// cell_size [m] of the static index; 0 picks one from the obstacle sizes.
  World(Aabb bounds, std::vector<Obstacle> obstacles, double cell_size = 0.0);

  const Aabb& bounds() const { return bounds_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  /// Offset of obstacle i at time t [s]: its shape at t is shape translated by this.
  Vec2 offset(std::uint32_t i, double t) const { return obstacles_[i].velocity * t; }
  /// Signed distance from p to obstacle i at time t.
  double signed_distance(std::uint32_t i, Vec2 p, double t) const;
  SurfacePoint closest_point(std::uint32_t i, Vec2 p, double t) const;

  /// Every obstacle whose surface at time t lies within range of p (signed distance <= range),
  /// in increasing index order. out is cleared first. Static obstacles go through the grid;
  /// moving ones are checked one by one (they are few in every scenario we know of).
  void query(Vec2 p, double range, double t, std::vector<ObstacleHit>& out) const;

  /// The static obstacles whose box lies within reach of p, in increasing index order: what
  /// query(q, range, t) can return of them for any q within reach - range of p. A neighbour
  /// list: sense from it until the robot has moved more than its skin (reach - range).
  void static_near(Vec2 p, double reach, std::vector<std::uint32_t>& out) const;
  /// query(p, range, t) with the static obstacles taken from `statics`, a static_near() list
  /// whose reach covers p's range; the same hits, in the same order.
  void query_among(Vec2 p, double range, double t, std::span<const std::uint32_t> statics,
                   std::vector<ObstacleHit>& out) const;
  /// The first obstacle the ray p + s u (u a unit vector) meets at time t, s in [0, range]:
  /// static obstacles through the grid's cells along the ray, moving ones one by one. Its cost
  /// is the cells crossed up to the hit and the obstacles in them.
  RayHit ray_cast(Vec2 p, Vec2 u, double range, double t) const;

  /// The smallest signed distance from p to any obstacle at time t, looking no further than
  /// range; returns range when nothing is closer.
  double clearance(Vec2 p, double range, double t) const;
  /// clearance(p, range, t) with the static obstacles taken from `statics`, a static_near()
  /// list taken with a reach that covers the disc of range round p: the same value.
  double clearance_among(Vec2 p, double range, double t, std::span<const std::uint32_t> statics) const;

 private:
  Aabb bounds_;
  std::vector<Obstacle> obstacles_;
  std::vector<std::uint32_t> moving_ids_;
  GridIndex static_index_;  // the static obstacles, labelled with their indices
};

}  // namespace forage
