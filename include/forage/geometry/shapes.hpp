#pragma once
// Obstacle shapes and the queries every planner and the simulator rely on.
// Signed distance follows the usual convention: positive outside, zero on the surface,
// negative inside (Ericson, Real-Time Collision Detection, ch. 5).

#include <span>
#include <variant>
#include <vector>

#include "forage/geometry/grid.hpp"
#include "forage/geometry/vec2.hpp"

namespace forage {

struct Circle {
  Vec2 center;
  double radius = 0.0;  ///< [m], > 0
};

/// A wall: an open polyline swept by a disc, i.e. every point within thickness/2 of the
/// centre line. Ends are round.
struct Wall {
  std::vector<Vec2> points;  ///< centre line, >= 2 points [m]
  double thickness = 1.0;    ///< full width [m], > 0
};

/// A simple polygon (no self-intersection), either winding.
struct Polygon {
  std::vector<Vec2> points;  ///< vertices, >= 3 [m]
};

/// Grid (geometry/grid.hpp): an occupancy grid, the union of its blocked cells' squares.
using Shape = std::variant<Circle, Wall, Polygon, Grid>;

/// Axis-aligned box [min, max].
struct Aabb {
  Vec2 min;
  Vec2 max;
};

constexpr bool overlaps(const Aabb& a, const Aabb& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}
constexpr bool contains(const Aabb& box, Vec2 p) {
  return p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y;
}
constexpr Aabb inflated(const Aabb& box, double margin) {
  return {{box.min.x - margin, box.min.y - margin}, {box.max.x + margin, box.max.y + margin}};
}

/// The point on a surface closest to a query point, and the signed distance to it.
struct SurfacePoint {
  Vec2 point;
  double distance = 0.0;  ///< signed: < 0 inside the shape [m]
};

/// Closest point of segment [a, b] to p (Ericson 5.1.2).
Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b);
/// Distance from p to segment [a, b].
double segment_distance(Vec2 p, Vec2 a, Vec2 b);
/// Even-odd point-in-polygon test; points on the boundary may go either way.
bool inside_polygon(std::span<const Vec2> vertices, Vec2 p);

/// Distance between segments [a, b] and [c, d]: zero if they cross, else the least of the
/// four endpoint-to-segment distances (Ericson 5.1.9, the non-parallel case done by cases).
double segments_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

SurfacePoint closest_point(const Shape& shape, Vec2 p);
/// closest_point for a disc, to the bit, inline: for the loops that know they hold discs.
inline SurfacePoint closest_point_on_circle(Vec2 center, double radius, Vec2 p) {
  const Vec2 d = p - center;
  const double n = norm(d);
  // At the centre every surface point is equally close; +x is the documented choice.
  const Vec2 dir = n > 0.0 ? d / n : Vec2{1.0, 0.0};
  return {center + radius * dir, n - radius};
}
/// The least signed distance from the points of segment [a, b] to the shape: what a disc swept
/// from a to b keeps from it. Exact for circles, walls and polygons; for a grid a lower bound
/// within a quarter of a cell (samples a quarter cell apart, less the half spacing). Negative
/// when the segment enters the shape (then not the depth, only some negative value no larger
/// than signed_distance at a or b).
double swept_distance(const Shape& shape, Vec2 a, Vec2 b);
/// closest_point, but a shape whose surface is farther than max_distance from p may report
/// distance +inf instead; for a grid this keeps a query's cost within max_distance.
SurfacePoint closest_point_within(const Shape& shape, Vec2 p, double max_distance);

/// The closest point of the grid's blocked squares to p and its signed distance (< 0 inside a
/// blocked square: minus the distance to the nearest free square or to the outside of the
/// grid, searched up to kGridDepthSearch cells). When no blocked square lies within
/// max_distance of p, the distance is +inf and the point is p.
SurfacePoint closest_point_on_grid(const Grid& grid, Vec2 p, double max_distance);
/// A lower bound on the distance from p to the nearest blocked square, in O(1) [m]; <= 0 when
/// p may be in one.
double grid_distance_lower_bound(const Grid& grid, Vec2 p);
inline constexpr std::int32_t kGridDepthSearch = 64;
/// The first t in [0, range] at which o + t u (u a unit vector) comes within `inflation` of a
/// blocked square, +inf if none: sphere tracing over the exact distance, with the O(1) bound
/// while far from every cell, so the cost depends on range / resolution only. A hit is
/// reported once within 2% of a cell of the grown surface (a ray grazing along it at less
/// than that counts as a hit). From a start already that close, a ray heading away from the
/// nearest cell leaves it; one heading towards it hits at 0.
double ray_grid(const Grid& grid, Vec2 o, Vec2 u, double inflation, double range);
/// Signed distance from p to the shape: closest_point(shape, p).distance. A disc needs no
/// closest point, and the planners' and the guard's inner loops call this for every candidate
/// and sample, so its case is inline: the very expression closest_point_on_circle uses, so the
/// two never disagree by a rounding.
inline double signed_distance(const Shape& shape, Vec2 p) {
  if (const auto* c = std::get_if<Circle>(&shape)) return norm(p - c->center) - c->radius;
  return closest_point(shape, p).distance;
}

/// A circle of `radius` swept along the segment [a, b] (a == b: a circle): every shape but a
/// grid, grown by any radius, is a union of these (a polygon's edges with radius 0 are its
/// boundary).
struct Capsule {
  Vec2 a;
  Vec2 b;
  double radius = 0.0;  ///< [m]
};

/// Distance along the unit direction u from o to the capsule; infinity if the ray misses. From
/// inside the capsule a ray that heads deeper in (towards the core segment) is blocked at 0 and
/// one that heads out is free, so a robot that has come too close still sees the way out.
double ray_capsule(Vec2 o, Vec2 u, const Capsule& c);

/// The first t in [0, range] at which o + t u (u a unit vector) meets the shape, +inf if none:
/// what a range finder at o measures. From inside a circle, wall or polygon the ray is blocked
/// at 0; a grid hits within 2% of a cell before its surface (ray_grid).
double ray_shape(const Shape& shape, Vec2 o, Vec2 u, double range);
Aabb bounding_box(const Shape& shape);
/// The shape moved by offset.
Shape translated(const Shape& shape, Vec2 offset);

}  // namespace forage
