#include "forage/geometry/shapes.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <type_traits>

namespace forage {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The closest point of a chain of segments to p: of the segments (pts[i], pts[i+1]) for
// i in [0, count), where index count wraps to 0 for a closed chain. The first segment wins
// ties, so the answer does not depend on the order of floating-point rounding elsewhere.
struct ChainClosest {
  Vec2 point;
  double distance2 = kInf;
  std::size_t segment = 0;
};

ChainClosest closest_on_chain(std::span<const Vec2> pts, Vec2 p, bool closed) {
  ChainClosest best;
  const std::size_t n = pts.size();
  if (n == 0) return best;
  if (n == 1) return {pts[0], distance2(p, pts[0]), 0};
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 q = closest_point_on_segment(p, pts[i], pts[(i + 1) % n]);
    const double d2 = distance2(p, q);
    if (d2 < best.distance2) best = {q, d2, i};
  }
  return best;
}

SurfacePoint closest_on_circle(const Circle& c, Vec2 p) { return closest_point_on_circle(c.center, c.radius, p); }

SurfacePoint closest_on_wall(const Wall& w, Vec2 p) {
  assert(!w.points.empty() && "a wall needs at least one point");
  if (w.points.empty()) return {p, kInf};
  const ChainClosest c = closest_on_chain(w.points, p, /*closed=*/false);
  const double half = 0.5 * w.thickness;
  const double d = distance(p, c.point);
  Vec2 dir;
  if (d > 0.0) {
    dir = (p - c.point) / d;
  } else {
    // On the centre line: step off along the segment's left normal; a zero-length
    // segment has no normal, so fall back to +x as a circle does.
    const Vec2 a = w.points[c.segment];
    const Vec2 b = w.points.size() > 1 ? w.points[c.segment + 1] : a;
    dir = normalized(perp(b - a));
    if (dir == Vec2{}) dir = {1.0, 0.0};
  }
  return {c.point + half * dir, d - half};
}

SurfacePoint closest_on_polygon(const Polygon& poly, Vec2 p) {
  assert(poly.points.size() >= 3 && "a polygon needs at least three vertices");
  if (poly.points.empty()) return {p, kInf};
  const ChainClosest c = closest_on_chain(poly.points, p, /*closed=*/true);
  const double d = distance(p, c.point);
  // On the boundary d is 0 and stays +0 whatever the even-odd test says.
  return {c.point, d > 0.0 && inside_polygon(poly.points, p) ? -d : d};
}

Aabb box_of_points(std::span<const Vec2> pts) {
  Aabb box{{kInf, kInf}, {-kInf, -kInf}};
  for (const Vec2 q : pts) {
    box.min = {std::min(box.min.x, q.x), std::min(box.min.y, q.y)};
    box.max = {std::max(box.max.x, q.x), std::max(box.max.y, q.y)};
  }
  return box;
}

}  // namespace

Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  // Ericson 5.1.2: project p on the line through a and b, clamp the parameter to [0, 1].
  // The clamped ends return a or b exactly rather than a + 1.0 * (b - a).
  const Vec2 ab = b - a;
  const double t = dot(p - a, ab);
  if (t <= 0.0) return a;  // also catches a == b
  const double len2 = norm2(ab);
  if (t >= len2) return b;
  return a + (t / len2) * ab;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  return distance(p, closest_point_on_segment(p, a, b));
}

bool inside_polygon(std::span<const Vec2> v, Vec2 p) {
  // Crossing-number test (Franklin's PNPOLY; Ericson 5.4.1): count the edges that a ray
  // from p towards +x crosses. The half-open rule (vi.y > p.y) != (vj.y > p.y) counts a
  // vertex on the ray exactly once.
  bool inside = false;
  const std::size_t n = v.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y)) {
      const double x_cross = v[i].x + (p.y - v[i].y) * (v[j].x - v[i].x) / (v[j].y - v[i].y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double segments_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return 0.0;
  }
  return std::min({segment_distance(a, c, d), segment_distance(b, c, d), segment_distance(c, a, b),
                   segment_distance(d, a, b)});
}

double swept_distance(const Shape& shape, Vec2 a, Vec2 b) {
  if (const auto* c = std::get_if<Circle>(&shape)) return segment_distance(c->center, a, b) - c->radius;
  if (const auto* w = std::get_if<Wall>(&shape)) {
    double d = kInf;
    for (std::size_t i = 0; i + 1 < w->points.size(); ++i) {
      d = std::min(d, segments_distance(a, b, w->points[i], w->points[i + 1]));
    }
    return d - 0.5 * w->thickness;
  }
  if (const auto* g = std::get_if<Grid>(&shape)) {
    // Samples a quarter cell apart: a point between two lies within an eighth of a cell of one,
    // so the least sample less that is a lower bound. Beyond 16 cells and the segment's length the
    // distance is +inf: further than any margin asks.
    const double h = g->data->resolution;
    const double length = distance(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(length / (0.25 * h))));
    const double spacing = length / n;
    double d = kInf;
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = a + (b - a) * (static_cast<double>(k) / n);
      d = std::min(d, closest_point_on_grid(*g, q, length + 16.0 * h).distance);
    }
    return d - 0.5 * spacing;
  }
  const auto& poly = std::get<Polygon>(shape);
  // Inside at an end: that end's (negative) distance. Outside at both: the segment enters the
  // polygon only through an edge, so the least distance to the edges is the answer, 0 if it
  // crosses one.
  const double da = signed_distance(shape, a), db = signed_distance(shape, b);
  if (da <= 0.0 || db <= 0.0) return std::min(da, db);
  double d = kInf;
  const std::size_t n = poly.points.size();
  for (std::size_t i = 0; i < n; ++i) d = std::min(d, segments_distance(a, b, poly.points[i], poly.points[(i + 1) % n]));
  return d;
}

SurfacePoint closest_point(const Shape& shape, Vec2 p) {
  return std::visit(
      [p](const auto& s) -> SurfacePoint {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Circle>) {
          return closest_on_circle(s, p);
        } else if constexpr (std::is_same_v<T, Wall>) {
          return closest_on_wall(s, p);
        } else if constexpr (std::is_same_v<T, Grid>) {
          return closest_point_on_grid(s, p, kInf);
        } else {
          return closest_on_polygon(s, p);
        }
      },
      shape);
}

SurfacePoint closest_point_within(const Shape& shape, Vec2 p, double max_distance) {
  if (const auto* g = std::get_if<Grid>(&shape)) return closest_point_on_grid(*g, p, max_distance);
  return closest_point(shape, p);
}

namespace {

/// The first t >= 0 with |o + t u - c| <= r for o outside the circle; infinity if none.
double ray_circle(Vec2 o, Vec2 u, Vec2 c, double r) {
  const Vec2 m = o - c;
  const double b = dot(u, m);
  const double disc = b * b - (norm2(m) - r * r);
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

}  // namespace

double ray_capsule(Vec2 o, Vec2 u, const Capsule& c) {
  const Vec2 d = o - closest_point_on_segment(o, c.a, c.b);
  if (norm2(d) <= c.radius * c.radius) return dot(u, d) <= 0.0 ? 0.0 : kInf;
  // Outside: the first entry is the nearest crossing of an end circle or of a side of the slab
  // between them (every such crossing is a point of the capsule).
  double t = std::min(ray_circle(o, u, c.a, c.radius), ray_circle(o, u, c.b, c.radius));
  const Vec2 ab = c.b - c.a;
  const double len = norm(ab);
  if (len > 0.0) {
    const Vec2 e = ab / len;
    const double den = cross(e, u);
    if (std::abs(den) > 1e-12) {
      const double off = cross(e, o - c.a);
      for (const double side : {-c.radius, c.radius}) {
        const double s = (side - off) / den;  // cross(e, o + s u - a) = side
        if (s < 0.0 || s >= t) continue;
        const double along = dot(e, o + u * s - c.a);
        if (along >= 0.0 && along <= len) t = s;
      }
    }
  }
  return t;
}

double ray_shape(const Shape& shape, Vec2 o, Vec2 u, double range) {
  double t = kInf;
  if (const auto* c = std::get_if<Circle>(&shape)) {
    t = ray_capsule(o, u, {c->center, c->center, c->radius});
  } else if (const auto* w = std::get_if<Wall>(&shape)) {
    for (std::size_t i = 0; i + 1 < w->points.size(); ++i) {
      t = std::min(t, ray_capsule(o, u, {w->points[i], w->points[i + 1], 0.5 * w->thickness}));
    }
  } else if (const auto* g = std::get_if<Polygon>(&shape)) {
    if (inside_polygon(g->points, o)) return 0.0;
    const std::size_t n = g->points.size();
    for (std::size_t i = 0; i < n; ++i) t = std::min(t, ray_capsule(o, u, {g->points[i], g->points[(i + 1) % n], 0.0}));
  } else if (const auto* grid = std::get_if<Grid>(&shape)) {
    return ray_grid(*grid, o, u, 0.0, range);
  }
  return t <= range ? t : kInf;
}

Aabb bounding_box(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Aabb {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Circle>) {
          return inflated({s.center, s.center}, s.radius);
        } else if constexpr (std::is_same_v<T, Wall>) {
          return inflated(box_of_points(s.points), 0.5 * s.thickness);
        } else if constexpr (std::is_same_v<T, Grid>) {
          return {s.origin, s.origin + s.extent()};
        } else {
          return box_of_points(s.points);
        }
      },
      shape);
}

Shape translated(const Shape& shape, Vec2 offset) {
  Shape out = shape;
  std::visit(
      [offset](auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Circle>) {
          s.center += offset;
        } else if constexpr (std::is_same_v<T, Grid>) {
          s.origin += offset;  // the cells are shared, only the place moves
        } else {
          for (Vec2& q : s.points) q += offset;
        }
      },
      out);
  return out;
}

}  // namespace forage
