#include "forage/metrics/grid_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>
#include <vector>

#include "forage/metrics/optimal_path.hpp"

namespace forage {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = std::numbers::sqrt2;

// The 8 moves; a diagonal one (dx and dy both nonzero) needs both orthogonal cells free.
constexpr std::int32_t kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr std::int32_t kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// A* over a free mask of w x h cells, octile moves without corner cutting. sources: cells with a
// starting cost; cost_to_goal(k) the cost of ending at cell k (+inf if not an end);
// heuristic(k) admissible and consistent. Returns the best end and the parents.
struct Search {
  std::vector<double> g;
  std::vector<std::uint32_t> parent;
  std::uint32_t end = std::numeric_limits<std::uint32_t>::max();
  double total = kInf;
};

template <class Free, class EndCost, class Heuristic>
Search astar(std::int32_t w, std::int32_t h, const Free& free, std::span<const std::pair<std::uint32_t, double>> sources,
             const EndCost& end_cost, const Heuristic& heuristic) {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  Search s;
  s.g.assign(n, kInf);
  s.parent.assign(n, kNone);
  std::vector<std::uint8_t> closed(n, 0);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (const auto& [k, c] : sources) {
    if (c < s.g[k]) {
      s.g[k] = c;
      open.push({c + heuristic(k), k});
    }
  }
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    if (f >= s.total) break;
    closed[u] = 1;
    const double e = end_cost(u);
    if (s.g[u] + e < s.total) {
      s.total = s.g[u] + e;
      s.end = u;
    }
    const std::int32_t x = static_cast<std::int32_t>(u % static_cast<std::uint32_t>(w));
    const std::int32_t y = static_cast<std::int32_t>(u / static_cast<std::uint32_t>(w));
    for (int m = 0; m < 8; ++m) {
      const std::int32_t nx = x + kDx[m], ny = y + kDy[m];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const std::uint32_t v = static_cast<std::uint32_t>(ny * w + nx);
      if (closed[v] || !free(v)) continue;
      if (m >= 4 && (!free(static_cast<std::uint32_t>(y * w + nx)) || !free(static_cast<std::uint32_t>(ny * w + x)))) {
        continue;
      }
      const double d = s.g[u] + (m >= 4 ? kSqrt2 : 1.0);
      if (d < s.g[v]) {
        s.g[v] = d;
        s.parent[v] = u;
        open.push({d + heuristic(v), v});
      }
    }
  }
  return s;
}

}  // namespace

std::optional<double> octile_distance(const GridData& grid, Cell start, Cell goal) {
  const std::int32_t w = grid.width, h = grid.height;
  auto inside = [&](Cell c) { return c.x >= 0 && c.y >= 0 && c.x < w && c.y < h; };
  if (!inside(start) || !inside(goal) || grid.is_blocked(start.x, start.y) || grid.is_blocked(goal.x, goal.y)) {
    return std::nullopt;
  }
  auto free = [&](std::uint32_t k) { return grid.blocked[k] == 0; };
  const std::uint32_t target = static_cast<std::uint32_t>(grid.index(goal.x, goal.y));
  const std::pair<std::uint32_t, double> source{static_cast<std::uint32_t>(grid.index(start.x, start.y)), 0.0};
  // The octile distance ignoring walls: a consistent heuristic for octile moves.
  auto heuristic = [&](std::uint32_t k) {
    const double dx = std::abs(std::int32_t(k % std::uint32_t(w)) - goal.x);
    const double dy = std::abs(std::int32_t(k / std::uint32_t(w)) - goal.y);
    return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
  };
  const Search s = astar(w, h, free, std::span(&source, 1),
                         [&](std::uint32_t k) { return k == target ? 0.0 : kInf; }, heuristic);
  if (!std::isfinite(s.total)) return std::nullopt;
  return s.total;
}

std::optional<OptimalPath> lattice_shortest_path(const Aabb& bounds, std::span<const Obstacle> obstacles, Vec2 start,
                                                 Vec2 goal, double clearance, double cell, Vec2 anchor) {
  std::vector<Obstacle> fixed;
  for (const Obstacle& o : obstacles) {
    if (!o.is_moving()) fixed.push_back(o);
  }
  const World world(bounds, std::move(fixed));
  auto point_free = [&](Vec2 p) { return contains(bounds, p) && world.clearance(p, clearance, 0.0) >= clearance; };
  if (!point_free(start) || !point_free(goal)) return std::nullopt;
  // Sphere tracing along the segment: the clearance is 1-Lipschitz, so a step of (c - clearance)
  // skips no contact; steps of at least a thousandth of a cell bound the work, and so any
  // overlap missed to that much.
  const double look = clearance + cell;
  const double min_step = 1e-3 * cell;
  auto segment_free = [&](Vec2 a, Vec2 b) {
    const double len = distance(a, b);
    if (len == 0.0) return point_free(a);
    const Vec2 u = (b - a) / len;
    for (double t = 0.0;;) {
      const Vec2 p = t < len ? a + u * t : b;
      if (!contains(bounds, p)) return false;
      const double c = world.clearance(p, look, 0.0);
      if (c < clearance) return false;
      if (t >= len) return true;
      t = std::min(len, t + std::max(c - clearance, min_step));
    }
  };
  if (segment_free(start, goal)) return OptimalPath{distance(start, goal), {start, goal}};

  // The lattice: whole cells from the anchor's alignment, covering the bounds.
  const double x0 = anchor.x + cell * std::floor((bounds.min.x - anchor.x) / cell);
  const double y0 = anchor.y + cell * std::floor((bounds.min.y - anchor.y) / cell);
  const auto w = static_cast<std::int32_t>(std::ceil((bounds.max.x - x0) / cell));
  const auto h = static_cast<std::int32_t>(std::ceil((bounds.max.y - y0) / cell));
  if (w <= 0 || h <= 0 || std::int64_t{w} * h > kMaxGridCells) return std::nullopt;
  auto center = [&](std::uint32_t k) {
    return Vec2{x0 + (k % std::uint32_t(w) + 0.5) * cell, y0 + (k / std::uint32_t(w) + 0.5) * cell};
  };
  // Whether a centre keeps the clearance, found when the search first asks (most of a big map
  // it never does): 0 unknown, 1 free, 2 not.
  std::vector<std::uint8_t> state(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  auto free = [&](std::uint32_t k) {
    if (state[k] == 0) state[k] = point_free(center(k)) ? 1 : 2;
    return state[k] == 1;
  };

  // Start and goal join the lattice through the free centres around them that they see.
  auto cell_of = [&](Vec2 p) {
    return std::pair{static_cast<std::int32_t>(std::floor((p.x - x0) / cell)),
                     static_cast<std::int32_t>(std::floor((p.y - y0) / cell))};
  };
  auto around = [&](Vec2 p) {
    std::vector<std::pair<std::uint32_t, double>> out;
    const auto [cx, cy] = cell_of(p);
    for (std::int32_t y = cy - 1; y <= cy + 1; ++y) {
      for (std::int32_t x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const auto k = static_cast<std::uint32_t>(y * w + x);
        if (free(k) && segment_free(p, center(k))) out.push_back({k, distance(p, center(k)) / cell});
      }
    }
    return out;
  };
  const auto sources = around(start);
  const auto ends = around(goal);
  if (sources.empty() || ends.empty()) return std::nullopt;
  auto end_cost = [&](std::uint32_t k) {
    for (const auto& [e, c] : ends) {
      if (e == k) return c;
    }
    return kInf;
  };
  auto heuristic = [&](std::uint32_t k) { return std::max(0.0, distance(center(k), goal) / cell - 1.5 * kSqrt2); };
  const Search s = astar(w, h, free, sources, end_cost, heuristic);
  if (!std::isfinite(s.total)) return std::nullopt;

  std::vector<Vec2> raw{goal};
  for (std::uint32_t k = s.end; k != std::numeric_limits<std::uint32_t>::max(); k = s.parent[k]) {
    raw.push_back(center(k));
  }
  raw.push_back(start);
  std::reverse(raw.begin(), raw.end());
  // Pull the string: from each kept point, on along the path while the straight way stays free.
  std::vector<Vec2> pts{raw.front()};
  std::size_t a = 0;
  while (a + 1 < raw.size()) {
    std::size_t b = a + 1;
    while (b + 1 < raw.size() && segment_free(raw[a], raw[b + 1])) ++b;
    pts.push_back(raw[b]);
    a = b;
  }
  // The corners still sit on cell centres, up to half a cell off the taut path: slide each
  // towards the chord of its neighbours as far as both its segments stay free (bisection), a
  // few sweeps, and drop the corners that become unnecessary.
  for (int sweep = 0; sweep < 8; ++sweep) {
    for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
      const Vec2 p = pts[k - 1], q = pts[k + 1], v = pts[k];
      if (segment_free(p, q)) {
        pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(k));
        --k;
        continue;
      }
      const Vec2 target = closest_point_on_segment(v, p, q);
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 12; ++it) {
        const double mid = 0.5 * (lo + hi);
        const Vec2 pulled = v + (target - v) * mid;
        if (point_free(pulled) && segment_free(p, pulled) && segment_free(pulled, q)) lo = mid;
        else hi = mid;
      }
      pts[k] = v + (target - v) * lo;
    }
  }
  OptimalPath path;
  path.points = pts;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) path.length += distance(pts[k], pts[k + 1]);
  return path;
}

}  // namespace forage
