#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "forage/geometry/grid.hpp"
#include "forage/geometry/shapes.hpp"

namespace forage {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// FH's "infinity" for a sample with no obstacle: finite, so the envelope's intersections stay
// finite, and far above any squared distance on a kMaxGridSide grid (2 * 16384^2 = 5.4e8).
constexpr double kFar = 1e20;

// 1-D squared distance transform of f over n samples (Felzenszwalb & Huttenlocher 2012,
// algorithm DT(f)): the lower envelope of the parabolas (q - k)^2 + f(k). v, z are scratch.
void transform_1d(const double* f, double* d, std::int32_t n, std::vector<std::int32_t>& v, std::vector<double>& z) {
  v.resize(static_cast<std::size_t>(n));
  z.resize(static_cast<std::size_t>(n) + 1);
  std::int32_t k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (std::int32_t q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      const std::int32_t r = v[static_cast<std::size_t>(k)];
      s = ((f[q] + double(q) * q) - (f[r] + double(r) * r)) / (2.0 * (q - r));
      if (s <= z[static_cast<std::size_t>(k)] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    if (s <= z[static_cast<std::size_t>(k)]) {  // k == 0: q's parabola is below from the start
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = kInf;
  }
  k = 0;
  for (std::int32_t q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(k) + 1] < q) ++k;
    const std::int32_t r = v[static_cast<std::size_t>(k)];
    d[q] = double(q - r) * (q - r) + f[r];
  }
}

// Distance from coordinate u to the unit interval [i, i + 1] (cell units).
inline double gap(double u, std::int32_t i) { return std::max({0.0, i - u, u - (i + 1.0)}); }

// p in cell units, relative to the grid's origin.
struct Local {
  double ux;
  double uy;
};

Local to_local(const Grid& g, Vec2 p) {
  const double h = g.data->resolution;
  return {(p.x - g.origin.x) / h, (p.y - g.origin.y) / h};
}

std::int32_t clamp_cell(double u, std::int32_t n) {
  if (!(u >= 0.0)) return 0;  // also NaN
  if (u >= n) return n - 1;
  return static_cast<std::int32_t>(u);
}

SurfacePoint to_world(const Grid& g, double cx, double cy, double d) {
  const double h = g.data->resolution;
  return {{g.origin.x + cx * h, g.origin.y + cy * h}, d * h};
}

// Inside a blocked square: the nearest point of a free square or of the outside of the grid.
SurfacePoint depth(const Grid& g, Vec2 p, Local u, std::int32_t ci, std::int32_t cj) {
  const GridData& d = *g.data;
  // The outside of the grid is free space.
  double best2 = kInf;
  double bx = u.ux, by = u.uy;
  const double to_edge[] = {u.ux, d.width - u.ux, u.uy, d.height - u.uy};
  const double edge = *std::min_element(std::begin(to_edge), std::end(to_edge));
  best2 = edge * edge;
  if (edge == to_edge[0]) bx = 0.0;
  else if (edge == to_edge[1]) bx = d.width;
  else if (edge == to_edge[2]) by = 0.0;
  else by = d.height;
  for (std::int32_t k = 1; k <= kGridDepthSearch; ++k) {
    const double lo = k - 1.0;  // every cell of ring k is at least this far
    if (lo * lo >= best2) break;
    for (std::int32_t j = cj - k; j <= cj + k; ++j) {
      if (j < 0 || j >= d.height) continue;
      const bool edge_row = j == cj - k || j == cj + k;
      for (std::int32_t i = ci - k; i <= ci + k; i += edge_row ? 1 : 2 * k) {
        if (i < 0 || i >= d.width || d.is_blocked(i, j)) continue;
        const double qx = std::clamp(u.ux, double(i), i + 1.0);
        const double qy = std::clamp(u.uy, double(j), j + 1.0);
        const double d2 = (qx - u.ux) * (qx - u.ux) + (qy - u.uy) * (qy - u.uy);
        if (d2 < best2) {
          best2 = d2;
          bx = qx;
          by = qy;
        }
      }
    }
  }
  if (!std::isfinite(best2)) return {p, -kGridDepthSearch * d.resolution};
  return to_world(g, bx, by, -std::sqrt(best2));
}

}  // namespace

std::vector<double> squared_distance_transform(std::int32_t width, std::int32_t height,
                                               const std::vector<std::uint8_t>& blocked) {
  assert(width > 0 && height > 0 && blocked.size() == std::size_t(width) * std::size_t(height));
  const std::size_t w = static_cast<std::size_t>(width);
  std::vector<double> out(blocked.size());
  std::vector<std::int32_t> v;
  std::vector<double> z;
  std::vector<double> f(static_cast<std::size_t>(std::max(width, height)));
  std::vector<double> d(f.size());
  // Columns first, then rows: the transform is separable (FH 2012, section 3).
  for (std::int32_t i = 0; i < width; ++i) {
    for (std::int32_t j = 0; j < height; ++j) f[j] = blocked[j * w + i] ? 0.0 : kFar;
    transform_1d(f.data(), d.data(), height, v, z);
    for (std::int32_t j = 0; j < height; ++j) out[j * w + i] = d[j];
  }
  for (std::int32_t j = 0; j < height; ++j) {
    transform_1d(&out[j * w], d.data(), width, v, z);
    std::copy(d.begin(), d.begin() + width, out.begin() + static_cast<std::ptrdiff_t>(j * w));
  }
  for (double& x : out) {
    if (x >= 0.5 * kFar) x = kInf;
  }
  return out;
}

std::shared_ptr<const GridData> make_grid_data(std::int32_t width, std::int32_t height, double resolution,
                                               std::vector<CellState> cells, bool unknown_occupied,
                                               std::string source) {
  assert(width > 0 && height > 0 && width <= kMaxGridSide && height <= kMaxGridSide);
  assert(std::int64_t{width} * height <= kMaxGridCells);
  assert(resolution > 0.0 && cells.size() == std::size_t(width) * std::size_t(height));
  auto g = std::make_shared<GridData>();
  g->resolution = resolution;
  g->width = width;
  g->height = height;
  g->unknown_occupied = unknown_occupied;
  g->source = std::move(source);
  g->state = std::move(cells);
  const std::size_t n = g->state.size();
  g->blocked.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const CellState s = g->state[k];
    const bool b = s == CellState::Occupied || (s == CellState::Unknown && unknown_occupied);
    g->blocked[k] = b ? 1 : 0;
    g->blocked_count += b ? 1 : 0;
  }
  g->down.resize(n);
  g->up.resize(n);
  const std::size_t w = static_cast<std::size_t>(width);
  for (std::int32_t i = 0; i < width; ++i) {
    std::uint16_t run = GridData::kNoCell;
    for (std::int32_t j = 0; j < height; ++j) {
      const std::size_t k = j * w + i;
      run = g->blocked[k] ? 0 : (run == GridData::kNoCell ? run : static_cast<std::uint16_t>(run + 1));
      g->down[k] = run;
    }
    run = GridData::kNoCell;
    for (std::int32_t j = height - 1; j >= 0; --j) {
      const std::size_t k = j * w + i;
      run = g->blocked[k] ? 0 : (run == GridData::kNoCell ? run : static_cast<std::uint16_t>(run + 1));
      g->up[k] = run;
    }
  }
  const std::vector<double> d2 = squared_distance_transform(width, height, g->blocked);
  g->edt.resize(n);
  for (std::size_t k = 0; k < n; ++k) g->edt[k] = static_cast<float>(std::sqrt(d2[k]));
  return g;
}

double grid_distance_lower_bound(const Grid& g, Vec2 p) {
  const GridData& d = *g.data;
  const Local u = to_local(g, p);
  const std::int32_t ci = clamp_cell(u.ux, d.width);
  const std::int32_t cj = clamp_cell(u.uy, d.height);
  const double e = d.edt[d.index(ci, cj)];
  if (!std::isfinite(e)) return kInf;
  // |p - c| >= |q - c| - |p - q| for the clamped cell's centre q, and a square reaches sqrt(2)/2
  // nearer than its centre; the float table is rounded, hence the small slack.
  const double off = std::sqrt((u.ux - (ci + 0.5)) * (u.ux - (ci + 0.5)) + (u.uy - (cj + 0.5)) * (u.uy - (cj + 0.5)));
  return (e * (1.0 - 1e-6) - 1e-6 - off - 0.5 * std::numbers::sqrt2) * d.resolution;
}

SurfacePoint closest_point_on_grid(const Grid& g, Vec2 p, double max_distance) {
  const GridData& d = *g.data;
  const Local u = to_local(g, p);
  const std::int32_t ci = clamp_cell(u.ux, d.width);
  const std::int32_t cj = clamp_cell(u.uy, d.height);
  if (u.ux >= 0.0 && u.ux < d.width && u.uy >= 0.0 && u.uy < d.height && d.is_blocked(ci, cj)) {
    // p is in a blocked square (or on its boundary, where the depth is 0).
    return depth(g, p, u, ci, cj);
  }
  const double e = d.edt[d.index(ci, cj)];
  if (!std::isfinite(e)) return {p, kInf};
  const double off = std::sqrt((u.ux - (ci + 0.5)) * (u.ux - (ci + 0.5)) + (u.uy - (cj + 0.5)) * (u.uy - (cj + 0.5)));
  // The nearest blocked centre is within off + e of p, and its square nearer still.
  double limit = off + e * (1.0 + 1e-6) + 1e-6;
  const double lower = e * (1.0 - 1e-6) - 1e-6 - off - 0.5 * std::numbers::sqrt2;
  const double max_cells = max_distance / d.resolution;
  if (lower > max_cells) return {p, kInf};
  limit = std::min(limit, max_cells + 1e-9);
  double best2 = limit * limit;
  bool found = false;
  double bx = 0.0, by = 0.0;
  auto column = [&](std::int32_t i) {
    const std::size_t k = d.index(i, cj);
    const std::uint16_t dn = d.down[k];
    const std::uint16_t upc = d.up[k];
    const double gx = gap(u.ux, i);
    // The blocked cell (i, j): the nearest so far if its square is.
    const auto consider = [&](std::int32_t j) {
      const double gy = gap(u.uy, j);
      const double d2 = gx * gx + gy * gy;
      if (d2 < best2 || (!found && d2 <= best2)) {
        best2 = d2;
        found = true;
        bx = std::clamp(u.ux, double(i), i + 1.0);
        by = std::clamp(u.uy, double(j), j + 1.0);
      }
    };
    if (dn != GridData::kNoCell) consider(cj - dn);
    if (upc != GridData::kNoCell && upc != 0) consider(cj + upc);
  };
  // Outwards from p's column; the columns' gaps only grow, so stop when both sides are past best.
  column(ci);
  for (std::int32_t k = 1;; ++k) {
    const std::int32_t l = ci - k, r = ci + k;
    const bool left = l >= 0 && gap(u.ux, l) * gap(u.ux, l) <= best2;
    const bool right = r < d.width && gap(u.ux, r) * gap(u.ux, r) <= best2;
    if (!left && !right) break;
    if (left) column(l);
    if (right) column(r);
  }
  if (!found) return {p, kInf};
  return to_world(g, bx, by, std::sqrt(best2));
}

double ray_grid(const Grid& g, Vec2 o, Vec2 u, double inflation, double range) {
  const double h = g.data->resolution;
  const double eps = 0.02 * h;
  const double near = inflation + 2.0 * h;
  double t = 0.0;
  bool leaving = false;
  double last = kInf;
  // A cap on the steps keeps a pathological graze bounded; it ends as a hit, the safe side.
  for (int step = 0; step < 4096 && t <= range; ++step) {
    const Vec2 p = o + u * t;
    // The O(1) bound while it is clearly clear; the exact distance only near the grown surface.
    const double lb = grid_distance_lower_bound(g, p) - inflation;
    if (lb > 0.25 * h) {
      t += lb;
      leaving = false;
      continue;
    }
    const SurfacePoint s = closest_point_on_grid(g, p, near);
    if (!std::isfinite(s.distance)) {
      t += 2.0 * h;
      leaving = false;
      continue;
    }
    const double d = s.distance - inflation;
    if (d <= eps) {
      if (t == 0.0) {
        leaving = dot(u, s.point - o) < 0.0;
      } else if (!leaving || d < last) {
        return t;  // a new contact, or no longer leaving the first one
      }
      if (!leaving) return 0.0;
      last = d;
      t += 0.25 * h;
      continue;
    }
    leaving = false;
    last = kInf;
    t += d;
  }
  return t <= range ? t : kInf;
}

}  // namespace forage
