#include "forage/metrics/optimal_path.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "forage/error.hpp"
#include "forage/metrics/grid_path.hpp"

namespace forage {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoRing = std::numeric_limits<std::uint32_t>::max();

// Every point within `radius` of segment [a, b] (a == b: a disc): an obstacle inflated by the
// body, or one piece of it.
struct Capsule {
  Vec2 a;
  Vec2 b;
  double radius = 0.0;
  Aabb box;
};

// A corner a path may bend at: a vertex of one capsule's circumscribing polygon, with its two
// neighbours on that polygon (counter-clockwise), or the start or goal (no neighbours).
struct Corner {
  Vec2 p;
  Vec2 prev;
  Vec2 next;
  bool on_ring = false;
};

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

// Distance between segments [p, q] and [a, b]: zero when they cross properly, else the
// smallest of the four endpoint-to-segment distances (Ericson 5.1.9).
double segment_segment_distance(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  if (a == b) return segment_distance(a, p, q);
  if (p == q) return segment_distance(p, a, b);
  const double o1 = orient(p, q, a);
  const double o2 = orient(p, q, b);
  const double o3 = orient(a, b, p);
  const double o4 = orient(a, b, q);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))) {
    return 0.0;
  }
  return std::min({segment_distance(p, a, b), segment_distance(q, a, b), segment_distance(a, p, q),
                   segment_distance(b, p, q)});
}

Aabb box_of(Vec2 p, Vec2 q) {
  return {{std::min(p.x, q.x), std::min(p.y, q.y)}, {std::max(p.x, q.x), std::max(p.y, q.y)}};
}

class VisibilityGraph {
 public:
  VisibilityGraph(const Aabb& bounds, std::span<const Obstacle> obstacles, double inflation, int arc_segments)
      : bounds_(bounds) {
    double scale = 1.0;
    for (double v : {bounds.min.x, bounds.min.y, bounds.max.x, bounds.max.y}) scale = std::max(scale, std::abs(v));
    eps_ = 1e-9 * scale;
    for (const Obstacle& o : obstacles) {
      if (o.is_moving()) continue;
      add_obstacle(o.shape, inflation);
    }
    for (const Capsule& c : capsules_) add_ring(c, arc_segments);
  }

  std::optional<OptimalPath> solve(Vec2 start, Vec2 goal) const {
    if (!point_free(start) || !point_free(goal)) return std::nullopt;
    if (segment_free(start, goal)) return OptimalPath{distance(start, goal), {start, goal}};

    std::vector<Corner> nodes;
    nodes.reserve(corners_.size() + 2);
    nodes.push_back({start, start, start, false});
    nodes.push_back({goal, goal, goal, false});
    nodes.insert(nodes.end(), corners_.begin(), corners_.end());

    // Lazy A*: a node's edges are evaluated when it is expanded, and the (costly) exact edge
    // test only runs when the edge would improve its far end. The straight-line heuristic is
    // consistent, so an expanded node is final.
    const std::size_t n = nodes.size();
    std::vector<double> g(n, kInf);
    std::vector<std::uint32_t> parent(n, kNoRing);
    std::vector<bool> closed(n, false);
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    g[0] = 0.0;
    open.push({distance(start, goal), 0});
    while (!open.empty()) {
      const auto [f, u] = open.top();
      open.pop();
      if (closed[u]) continue;
      closed[u] = true;
      if (u == 1) break;
      const Corner& cu = nodes[u];
      for (std::uint32_t w = 0; w < n; ++w) {
        if (closed[w]) continue;
        const Corner& cw = nodes[w];
        const double d = g[u] + distance(cu.p, cw.p);
        if (!(d < g[w])) continue;
        if (!tangent(cu, cw.p) || !tangent(cw, cu.p)) continue;
        if (!segment_free(cu.p, cw.p)) continue;
        g[w] = d;
        parent[w] = u;
        open.push({d + distance(cw.p, goal), w});
      }
    }
    if (!closed[1]) return std::nullopt;
    OptimalPath path;
    path.length = g[1];
    for (std::uint32_t v = 1; v != kNoRing; v = parent[v]) path.points.push_back(nodes[v].p);
    std::reverse(path.points.begin(), path.points.end());
    return path;
  }

 private:
  void add_capsule(Vec2 a, Vec2 b, double radius) {
    capsules_.push_back({a, b, radius, inflated(box_of(a, b), radius)});
  }

  void add_obstacle(const Shape& shape, double inflation) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, Circle>) {
            add_capsule(s.center, s.center, s.radius + inflation);
          } else if constexpr (std::is_same_v<T, Grid>) {
            // shortest_path sends worlds with grids to the lattice search.
          } else if constexpr (std::is_same_v<T, Wall>) {
            const double r = 0.5 * s.thickness + inflation;
            if (s.points.size() == 1) add_capsule(s.points[0], s.points[0], r);
            for (std::size_t i = 0; i + 1 < s.points.size(); ++i) add_capsule(s.points[i], s.points[i + 1], r);
          } else {
            // P inflated = P itself and every point within `inflation` of its boundary.
            const std::size_t k = s.points.size();
            for (std::size_t i = 0; i < k; ++i) add_capsule(s.points[i], s.points[(i + 1) % k], inflation);
            polygons_.push_back(&s);
            polygon_boxes_.push_back(bounding_box(s));
          }
        },
        shape);
  }

  // The polygon circumscribing a capsule: each round end split into arcs of 2*pi/n, the vertex
  // of each arc where the tangents at its two ends meet, at radius R / cos(pi/n). The straight
  // sides are the tangents shared by the two ends, so they need no vertex of their own.
  void add_ring(const Capsule& c, int n) {
    const double step = 2.0 * kPi / n;
    const double far = c.radius / std::cos(0.5 * step);
    std::vector<Vec2> ring;
    if (distance(c.a, c.b) <= eps_) {
      for (int k = 0; k < n; ++k) ring.push_back(c.a + far * from_angle((k + 0.5) * step));
    } else {
      const double theta = angle_of(c.b - c.a);
      const int m = n / 2;
      for (int k = 0; k < m; ++k) ring.push_back(c.b + far * from_angle(theta - 0.5 * kPi + (k + 0.5) * step));
      for (int k = 0; k < m; ++k) ring.push_back(c.a + far * from_angle(theta + 0.5 * kPi + (k + 0.5) * step));
    }
    const std::size_t count = ring.size();
    for (std::size_t i = 0; i < count; ++i) {
      if (!point_free(ring[i])) continue;
      corners_.push_back({ring[i], ring[(i + count - 1) % count], ring[(i + 1) % count], true});
    }
  }

  bool point_free(Vec2 p) const {
    if (!contains(inflated(bounds_, eps_), p)) return false;
    for (const Capsule& c : capsules_) {
      if (!contains(c.box, p)) continue;
      if (segment_distance(p, c.a, c.b) < c.radius - eps_) return false;
    }
    for (std::size_t i = 0; i < polygons_.size(); ++i) {
      if (contains(polygon_boxes_[i], p) && inside_polygon(polygons_[i]->points, p)) return false;
    }
    return true;
  }

  // Both ends are free, so a segment meets a polygon's interior only by crossing an edge,
  // which its capsules catch; and it stays in the (convex) bounds.
  bool segment_free(Vec2 p, Vec2 q) const {
    const Aabb box = box_of(p, q);
    for (const Capsule& c : capsules_) {
      if (!overlaps(c.box, box)) continue;
      if (segment_segment_distance(p, q, c.a, c.b) < c.radius - eps_) return false;
    }
    return true;
  }

  // Whether the line from corner c to w supports c's polygon at c: both neighbours on one
  // (closed) side. A shortest path bends around a convex corner, so only such edges can be on
  // it (the reduced visibility graph).
  static bool tangent(const Corner& c, Vec2 w) {
    if (!c.on_ring) return true;
    const Vec2 d = w - c.p;
    const double c1 = cross(d, c.prev - c.p);
    const double c2 = cross(d, c.next - c.p);
    const double tol = 1e-9 * norm(d) * std::max(norm(c.prev - c.p), norm(c.next - c.p));
    return !((c1 > tol && c2 < -tol) || (c1 < -tol && c2 > tol));
  }

  Aabb bounds_;
  double eps_ = 0.0;  // tolerance of the free tests [m], relative to the map's coordinates
  std::vector<Capsule> capsules_;
  std::vector<const Polygon*> polygons_;
  std::vector<Aabb> polygon_boxes_;
  std::vector<Corner> corners_;
};

}  // namespace

void OptimalPathParams::validate() const {
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    throw InputError("margin", "must be a finite number >= 0, got " + std::to_string(margin));
  }
  // Each round end of a capsule takes half the edges, so the count must be even.
  if (arc_segments < 8 || arc_segments % 2 != 0) {
    throw InputError("arc_segments", "must be an even number >= 8, got " + std::to_string(arc_segments));
  }
}

std::optional<OptimalPath> shortest_path(const Aabb& bounds, std::span<const Obstacle> obstacles, Vec2 start,
                                         Vec2 goal, double radius, const OptimalPathParams& params) {
  assert(radius > 0.0 && params.margin >= 0.0 && params.arc_segments >= 8 && params.arc_segments % 2 == 0);
  // A grid would give the visibility graph a corner per cell: search its lattice instead, at
  // the finest grid's resolution.
  const Grid* finest = nullptr;
  for (const Obstacle& o : obstacles) {
    const auto* g = std::get_if<Grid>(&o.shape);
    if (g != nullptr && (finest == nullptr || g->data->resolution < finest->data->resolution)) finest = g;
  }
  if (finest != nullptr) {
    return lattice_shortest_path(bounds, obstacles, start, goal, radius + params.margin, finest->data->resolution,
                                 finest->origin);
  }
  const VisibilityGraph graph(bounds, obstacles, radius + params.margin, params.arc_segments);
  return graph.solve(start, goal);
}

double length_to_goal_disc(const OptimalPath& path, double tolerance) {
  if (path.points.empty()) return 0.0;
  const Vec2 goal = path.points.back();
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < path.points.size(); ++k) {
    const Vec2 p = path.points[k];
    const Vec2 d = path.points[k + 1] - p;
    // Smallest t in [0, 1] with |p + t d - goal| <= tolerance: the first root of a quadratic.
    const Vec2 f = p - goal;
    const double a = dot(d, d);
    const double b = 2.0 * dot(f, d);
    const double c = dot(f, f) - tolerance * tolerance;
    if (c <= 0.0) return length;
    const double disc = b * b - 4.0 * a * c;
    if (a > 0.0 && disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);
      if (t >= 0.0 && t <= 1.0) return length + t * std::sqrt(a);
    }
    length += std::sqrt(a);
  }
  return length;
}

std::optional<double> optimal_length(const Scenario& scenario, std::size_t robot, const OptimalPathParams& params) {
  const auto path = shortest_path(scenario.bounds, scenario.obstacles, scenario.robots[robot].start,
                                  scenario.goal_of(robot), scenario.robot.radius, params);
  if (!path) return std::nullopt;
  return length_to_goal_disc(*path, scenario.goal_tolerance());
}

}  // namespace forage
