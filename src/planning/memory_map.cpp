#include "forage/planning/memory_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

#include "forage/geometry/grid_walk.hpp"

namespace forage {

MemoryMap::MemoryMap(const Aabb& bounds, double resolution)
    : bounds_(bounds),
      resolution_(resolution),
      nx_(std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil((bounds.max.x - bounds.min.x) / resolution)))),
      ny_(std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil((bounds.max.y - bounds.min.y) / resolution)))) {}

std::pair<std::int32_t, std::int32_t> MemoryMap::cell_of(Vec2 p) const {
  // Clamped in doubles, before the cast: a point far outside (p - range for a huge range)
  // would overflow an int (issue 11.2).
  auto index = [](double x, double lo, double res, std::int32_t n) {
    const double i = std::floor((x - lo) / res);
    return static_cast<std::int32_t>(std::clamp(i, 0.0, static_cast<double>(n - 1)));
  };
  return {index(p.x, bounds_.min.x, resolution_, nx_), index(p.y, bounds_.min.y, resolution_, ny_)};
}

Vec2 MemoryMap::center(std::int32_t ix, std::int32_t iy) const {
  return {bounds_.min.x + (ix + 0.5) * resolution_, bounds_.min.y + (iy + 0.5) * resolution_};
}

namespace {

std::int64_t tile_key(std::int32_t tx, std::int32_t ty) { return (static_cast<std::int64_t>(tx) << 32) | static_cast<std::uint32_t>(ty); }

}  // namespace

std::uint8_t MemoryMap::flags(std::int32_t ix, std::int32_t iy) const {
  if (!inside(ix, iy)) return kMapSolid | kMapTight | kMapRoomy;  // beyond the arena's edges
  const auto it = tiles_.find(tile_key(ix / kTile, iy / kTile));
  if (it == tiles_.end()) return 0;
  return it->second[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)];
}

bool MemoryMap::add(std::int32_t ix, std::int32_t iy, std::uint8_t flags, std::vector<MapCell>* fresh) {
  if (!inside(ix, iy) || flags == 0) return false;
  Tile& tile = tiles_[tile_key(ix / kTile, iy / kTile)];
  if (tile.empty()) tile.assign(kTile * kTile, 0);
  std::uint8_t& cell = tile[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)];
  if ((cell | flags) == cell) return false;
  cell |= flags;
  min_x_ = std::min(min_x_, ix);
  min_y_ = std::min(min_y_, iy);
  max_x_ = std::max(max_x_, ix);
  max_y_ = std::max(max_y_, iy);
  if (fresh != nullptr) fresh->push_back({.ix = ix, .iy = iy, .flags = cell});
  return true;
}

void MemoryMap::clear_closed() {
  for (auto& [key, tile] : tiles_) {
    for (std::uint8_t& c : tile) c &= static_cast<std::uint8_t>(~kMapClosed);
  }
}

std::vector<MapCell> MemoryMap::cells() const {
  std::vector<MapCell> out;
  for (const auto& [key, tile] : tiles_) {
    const auto tx = static_cast<std::int32_t>(key >> 32);
    const auto ty = static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xffffffff));
    for (std::int32_t k = 0; k < kTile * kTile; ++k) {
      const std::uint8_t f = tile[static_cast<std::size_t>(k)];
      if (f != 0) out.push_back({.ix = tx * kTile + k % kTile, .iy = ty * kTile + k / kTile, .flags = f});
    }
  }
  std::sort(out.begin(), out.end(), [](const MapCell& a, const MapCell& b) { return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix; });
  return out;
}

void MemoryMap::copy_flags(std::int32_t x0, std::int32_t y0, std::int32_t w, std::int32_t h,
                           std::vector<std::uint8_t>& out) const {
  out.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  // Tile by tile: one hash lookup per tile, not per cell.
  for (std::int32_t ty = y0 / kTile; ty <= (y0 + h - 1) / kTile; ++ty) {
    for (std::int32_t tx = x0 / kTile; tx <= (x0 + w - 1) / kTile; ++tx) {
      const auto it = tiles_.find(tile_key(tx, ty));
      if (it == tiles_.end()) continue;
      const std::int32_t ya = std::max(y0, ty * kTile), yb = std::min(y0 + h, (ty + 1) * kTile);
      const std::int32_t xa = std::max(x0, tx * kTile), xb = std::min(x0 + w, (tx + 1) * kTile);
      for (std::int32_t y = ya; y < yb; ++y) {
        for (std::int32_t x = xa; x < xb; ++x) {
          out[static_cast<std::size_t>((y - y0) * w + (x - x0))] =
              it->second[static_cast<std::size_t>((y % kTile) * kTile + x % kTile)];
        }
      }
    }
  }
}

bool MemoryMap::clear_line(Vec2 a, Vec2 b, std::uint8_t forbidden) const {
  // Only the part within the box of flagged cells can meet one: clip [a, b] to it (Liang and
  // Barsky), so that a far goal costs the known ground, not the way to it (issue 11.3).
  if (empty()) return true;
  const Vec2 lo{bounds_.min.x + (min_x_ - 1) * resolution_, bounds_.min.y + (min_y_ - 1) * resolution_};
  const Vec2 hi{bounds_.min.x + (max_x_ + 2) * resolution_, bounds_.min.y + (max_y_ + 2) * resolution_};
  double t0 = 0.0, t1 = 1.0;
  if (!clip_to_box(a, b - a, lo, hi, t0, t1)) return true;
  const double length = distance(a, b);
  const double samples = std::max(1.0, std::ceil(length / (0.5 * resolution_)));
  if (samples > 1e9) return true;  // beyond any arena: validate() bounds coordinates
  const int n = static_cast<int>(samples);
  // The same samples as along the whole segment, those within the box only.
  const int k0 = std::max(0, static_cast<int>(std::floor(t0 * n)));
  const int k1 = std::min(n, static_cast<int>(std::ceil(t1 * n)));
  // Consecutive samples mostly share a tile: look each tile up once.
  std::int64_t cached_key = -1;
  const Tile* cached = nullptr;
  for (int k = k0; k <= k1; ++k) {
    const auto [ix, iy] = cell_of(a + (b - a) * (static_cast<double>(k) / n));
    const std::int64_t key = tile_key(ix / kTile, iy / kTile);
    if (key != cached_key) {
      const auto it = tiles_.find(key);
      cached = it == tiles_.end() ? nullptr : &it->second;
      cached_key = key;
    }
    if (cached != nullptr && ((*cached)[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)] & forbidden)) {
      return false;
    }
  }
  return true;
}

bool MemoryMap::assign_obstacle_flags(std::int32_t ix, std::int32_t iy, std::uint8_t flags,
                                      std::vector<MapCell>* fresh) {
  if (!inside(ix, iy)) return false;
  constexpr std::uint8_t kObstacle = kMapSolid | kMapTight | kMapRoomy;
  const std::uint8_t had = this->flags(ix, iy);
  const auto want = static_cast<std::uint8_t>((had & ~kObstacle) | (flags & kObstacle));
  if (want == had) return false;
  // add() makes the tile and grows the box of flagged cells; a cell that only loses flags had a tile.
  if (want & ~had) add(ix, iy, static_cast<std::uint8_t>(want & ~had));
  tiles_[tile_key(ix / kTile, iy / kTile)][static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)] = want;
  if (fresh != nullptr) fresh->push_back({.ix = ix, .iy = iy, .flags = want});
  return true;
}

float MemoryMap::log_odds(std::int32_t ix, std::int32_t iy) const {
  if (!inside(ix, iy)) return 0.0f;
  const auto it = evidence_.find(tile_key(ix / kTile, iy / kTile));
  if (it == evidence_.end()) return 0.0f;
  return it->second.log_odds[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)];
}

void MemoryMap::integrate_scan(const Observation& obs, double keep, double noise_margin, std::vector<MapCell>* fresh) {
  const Vec2 p = obs.pose.position;
  const double h = resolution_;
  const double view = view_range(obs.scan.range_max);
  // Cells whose occupancy flipped, as (ix, iy).
  thread_local std::vector<std::pair<std::int32_t, std::int32_t>> flipped;
  flipped.clear();
  auto evidence = [&](std::int32_t ix, std::int32_t iy, float delta, const Vec2* point) {
    EvidenceTile& tile = evidence_[tile_key(ix / kTile, iy / kTile)];
    if (tile.log_odds.empty()) {
      tile.log_odds.assign(kTile * kTile, 0.0f);
      tile.point.assign(kTile * kTile, Vec2{});
    }
    const auto k = static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile);
    float& l = tile.log_odds[k];
    const bool was = l >= kLogOddsOccupied;
    l = std::clamp(l + delta, -kLogOddsMax, kLogOddsMax);
    const bool now = l >= kLogOddsOccupied;
    // The latest return stands for the cell: a point of the surface, not the cell's centre.
    if (point != nullptr && (now || !was)) {
      if (now && was && distance(tile.point[k], *point) > 1e-12) flipped.emplace_back(ix, iy);
      tile.point[k] = *point;
    }
    if (now != was) flipped.emplace_back(ix, iy);
  };
  std::size_t returned = 0;  // obstacles[returned] is the next finite return's point
  for (std::size_t k = 0; k < obs.scan.ranges.size(); ++k) {
    const double r = obs.scan.ranges[k];
    if (r == -std::numeric_limits<double>::infinity()) continue;  // too close: no evidence either way
    const bool finite = std::isfinite(r);
    const bool moving = finite && returned < obs.obstacles.size() && is_moving(obs.obstacles[returned]);
    if (finite) ++returned;
    const Vec2 u = from_angle(obs.pose.yaw + obs.scan.angle(k));
    const bool hit = finite && r <= view;
    const double end = std::min(finite ? r : obs.scan.range_max, view);
    const auto hit_cell = cell_of(p + u * end);
    walk_grid_cells(bounds_.min, h, nx_, ny_, p, u, 0.0, end, [&](std::int64_t cx, std::int64_t cy, double) {
      const auto ix = static_cast<std::int32_t>(cx), iy = static_cast<std::int32_t>(cy);
      if (hit && std::pair{ix, iy} == hit_cell) return false;
      evidence(ix, iy, kLogOddsMiss, nullptr);
      add(ix, iy, kMapSeen, fresh);
      return true;
    });
    if (hit && !moving) {
      const Vec2 point = p + u * r;
      evidence(hit_cell.first, hit_cell.second, kLogOddsHit, &point);
    }
  }
  if (flipped.empty()) return;
  // The flags within reach of a flipped cell follow from the occupied cells' returns within reach.
  const double solid = obs.robot_radius - h * 0.5 * std::numbers::sqrt2 - noise_margin;
  const double tight = obs.robot_radius + 0.5 * h;
  const double roomy = keep + 0.5 * h;
  const auto reach = static_cast<std::int32_t>(std::ceil(roomy / h)) + 1;
  std::int32_t x0 = nx_, y0 = ny_, x1 = -1, y1 = -1;
  for (const auto& [ix, iy] : flipped) {
    x0 = std::min(x0, ix - reach);
    y0 = std::min(y0, iy - reach);
    x1 = std::max(x1, ix + reach);
    y1 = std::max(y1, iy + reach);
  }
  const std::int32_t w = x1 - x0 + 1, hgt = y1 - y0 + 1;
  thread_local std::vector<std::uint8_t> marked;
  marked.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(hgt), 0);
  for (const auto& [ix, iy] : flipped) {
    for (std::int32_t y = iy - reach; y <= iy + reach; ++y) {
      for (std::int32_t x = ix - reach; x <= ix + reach; ++x) marked[static_cast<std::size_t>((y - y0) * w + (x - x0))] = 1;
    }
  }
  for (std::int32_t y = y0; y <= y1; ++y) {
    for (std::int32_t x = x0; x <= x1; ++x) {
      if (!marked[static_cast<std::size_t>((y - y0) * w + (x - x0))] || !inside(x, y)) continue;
      double d2 = std::numeric_limits<double>::infinity();
      const Vec2 c = center(x, y);
      for (std::int32_t oy = y - reach; oy <= y + reach; ++oy) {
        for (std::int32_t ox = x - reach; ox <= x + reach; ++ox) {
          if (!inside(ox, oy)) continue;
          const auto it = evidence_.find(tile_key(ox / kTile, oy / kTile));
          if (it == evidence_.end()) continue;
          const auto k = static_cast<std::size_t>((oy % kTile) * kTile + ox % kTile);
          if (it->second.log_odds[k] < kLogOddsOccupied) continue;
          d2 = std::min(d2, distance2(c, it->second.point[k]));
        }
      }
      const double d = std::sqrt(d2);
      std::uint8_t f = 0;
      if (d < roomy) f |= kMapRoomy;
      if (d < tight) f |= kMapTight;
      if (d <= solid) f |= kMapSolid;
      assign_obstacle_flags(x, y, f, fresh);
    }
  }
}

void MemoryMap::see(Vec2 p, double range, std::vector<MapCell>* fresh) {
  range = view_range(range);
  const auto [x0, y0] = cell_of(p - Vec2{range, range});
  const auto [x1, y1] = cell_of(p + Vec2{range, range});
  const double range2 = range * range;
  for (std::int32_t iy = y0; iy <= y1; ++iy) {
    for (std::int32_t ix = x0; ix <= x1; ++ix) {
      if (distance2(center(ix, iy), p) > range2) continue;
      add(ix, iy, kMapSeen, fresh);
    }
  }
}

void MemoryMap::sense(const Observation& obs, double keep, std::vector<MapCell>* fresh) {
  const Vec2 p = obs.pose.position;
  const double range = view_range(obs.sensor_range);
  const double h = resolution_;
  const double solid = obs.robot_radius - h * 0.5 * std::numbers::sqrt2;
  const double tight = obs.robot_radius + 0.5 * h;
  const double roomy = keep + 0.5 * h;
  for (const SensedObstacle& o : obs.obstacles) {
    if (o.kind == SensedKind::Robot || is_moving(o)) continue;
    const std::uint64_t key = (static_cast<std::uint64_t>(o.kind) << 32) | o.id;
    if (complete_.contains(key)) continue;
    Aabb box = bounding_box(*o.shape);
    box = {box.min + o.offset - Vec2{roomy, roomy}, box.max + o.offset + Vec2{roomy, roomy}};
    // Wholly within range (its farthest corner): this is the last time it needs mapping.
    const double far = std::max({distance(p, box.min), distance(p, box.max), distance(p, Vec2{box.min.x, box.max.y}),
                                 distance(p, Vec2{box.max.x, box.min.y})});
    const Aabb view{{std::max(box.min.x, p.x - range), std::max(box.min.y, p.y - range)},
                    {std::min(box.max.x, p.x + range), std::min(box.max.y, p.y + range)}};
    if (view.min.x > view.max.x || view.min.y > view.max.y) continue;
    const auto [x0, y0] = cell_of(view.min);
    const auto [x1, y1] = cell_of(view.max);
    const double range2 = range * range;
    for (std::int32_t iy = y0; iy <= y1; ++iy) {
      for (std::int32_t ix = x0; ix <= x1; ++ix) {
        const Vec2 c = center(ix, iy);
        if (distance2(c, p) > range2) continue;
        const double d = surface_distance(o, c);
        if (d >= roomy) continue;
        std::uint8_t f = kMapRoomy;
        if (d < tight) f |= kMapTight;
        if (d < solid) f |= kMapSolid;
        add(ix, iy, f, fresh);
      }
    }
    if (far <= range) complete_.insert(key);
  }
}

void GoalField::compute(const MemoryMap& map, Vec2 goal, Vec2 robot, std::span<const VirtualObstacle> vos,
                        FieldRule rule, double vo_cost, double roomy_cost, double tight_cost, double window, double unknown_cost) {
  map_ = &map;
  constexpr std::int32_t kBorder = 4;
  const auto [gx, gy] = map.cell_of(goal);
  const auto [rx, ry] = map.cell_of(robot);
  std::int32_t lo_x = std::min(gx, rx), lo_y = std::min(gy, ry), hi_x = std::max(gx, rx), hi_y = std::max(gy, ry);
  if (std::isfinite(window)) {
    // Never more than the map's width: the window is cut to the arena anyway.
    const auto grow = static_cast<std::int32_t>(
        std::min(std::ceil(window / map.resolution()), static_cast<double>(std::max(map.width(), map.height()))));
    lo_x -= grow;
    lo_y -= grow;
    hi_x += grow;
    hi_y += grow;
  } else {
    if (!map.empty()) {
      lo_x = std::min(lo_x, map.min_x());
      lo_y = std::min(lo_y, map.min_y());
      hi_x = std::max(hi_x, map.max_x());
      hi_y = std::max(hi_y, map.max_y());
    }
    // The way round a virtual obstacle may lie beyond every known cell.
    for (const VirtualObstacle& v : rule == FieldRule::Solid ? std::span<const VirtualObstacle>{} : vos) {
      const auto [ax, ay] = map.cell_of(v.center - Vec2{v.radius, v.radius});
      const auto [bx, by] = map.cell_of(v.center + Vec2{v.radius, v.radius});
      lo_x = std::min(lo_x, ax);
      lo_y = std::min(lo_y, ay);
      hi_x = std::max(hi_x, bx);
      hi_y = std::max(hi_y, by);
    }
  }
  x0_ = std::max(0, lo_x - kBorder);
  y0_ = std::max(0, lo_y - kBorder);
  w_ = std::min(map.width() - 1, hi_x + kBorder) - x0_ + 1;
  h_ = std::min(map.height() - 1, hi_y + kBorder) - y0_ + 1;
  // At most kMaxSide cells a side, round the robot: memory and work are bounded whatever the
  // arena and however far the goal (issue 11.3). A side cut off is then a source whose cells
  // hold their straight distance to the goal, the least any way beyond could cost.
  const std::int32_t full_x0 = x0_, full_y0 = y0_, full_w = w_, full_h = h_;
  auto cut = [](std::int32_t robot_cell, std::int32_t& lo, std::int32_t& size) {
    if (size <= kMaxSide) return;
    lo = std::clamp(robot_cell - kMaxSide / 2, lo, lo + size - kMaxSide);
    size = kMaxSide;
  };
  cut(rx, x0_, w_);
  cut(ry, y0_, h_);
  cut_ = {x0_ > full_x0, y0_ > full_y0, x0_ + w_ < full_x0 + full_w, y0_ + h_ < full_y0 + full_h};
  const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
  value_.assign(n, kInfinity);

  // Cost per metre of entering each cell; infinite where the rule forbids it.
  thread_local std::vector<double> cost;
  cost.assign(n, 1.0);
  const std::uint8_t forbidden = rule == FieldRule::Solid    ? kMapSolid
                                 : rule == FieldRule::Explore ? (kMapSolid | kMapClosed)
                                                              : (kMapSolid | kMapTight | kMapClosed);
  thread_local std::vector<std::uint8_t> flags;
  map.copy_flags(x0_, y0_, w_, h_, flags);
  for (std::int32_t y = 0; y < h_; ++y) {
    for (std::int32_t x = 0; x < w_; ++x) {
      const std::uint8_t f = flags[static_cast<std::size_t>(y * w_ + x)];
      double& c = cost[static_cast<std::size_t>(y * w_ + x)];
      if (f & forbidden) c = kInfinity;
      else if (rule == FieldRule::Solid) continue;
      else if (f & kMapTight) c = tight_cost;
      else if (f & kMapRoomy) c = roomy_cost;
      else if (!(f & kMapSeen)) c = unknown_cost;
    }
  }
  if (rule != FieldRule::Solid) {
    const double res = map.resolution();
    for (const VirtualObstacle& v : vos) {
      const auto [ax, ay] = map.cell_of(v.center - Vec2{v.radius, v.radius});
      const auto [bx, by] = map.cell_of(v.center + Vec2{v.radius, v.radius});
      for (std::int32_t y = std::max(ay, y0_); y <= std::min(by, y0_ + h_ - 1); ++y) {
        for (std::int32_t x = std::max(ax, x0_); x <= std::min(bx, x0_ + w_ - 1); ++x) {
          if (distance(map.center(x, y), v.center) > v.radius + 0.5 * res) continue;
          double& c = cost[static_cast<std::size_t>((y - y0_) * w_ + (x - x0_))];
          if (std::isfinite(c)) c = std::max(c, vo_cost);
        }
      }
    }
  }

  // Dijkstra from the goal cell, which is a source whatever it holds (the goal is in free space;
  // its cell may still touch an obstacle's margin).
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  if (gx >= x0_ && gy >= y0_ && gx < x0_ + w_ && gy < y0_ + h_) {
    const auto goal_index = static_cast<std::uint32_t>((gy - y0_) * w_ + (gx - x0_));
    value_[goal_index] = 0.0;
    open.push({0.0, goal_index});
  } else {
    auto source = [&](std::int32_t x, std::int32_t y) {
      const auto k = static_cast<std::uint32_t>(y * w_ + x);
      if (!std::isfinite(cost[k])) return;
      value_[k] = distance(map.center(x0_ + x, y0_ + y), goal);
      open.push({value_[k], k});
    };
    for (std::int32_t y = 0; y < h_; ++y) {
      if (cut_[0]) source(0, y);
      if (cut_[2]) source(w_ - 1, y);
    }
    for (std::int32_t x = 0; x < w_; ++x) {
      if (cut_[1]) source(x, 0);
      if (cut_[3]) source(x, h_ - 1);
    }
  }
  const double res = map.resolution();
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [v, k] = open.top();
    open.pop();
    if (v > value_[k]) continue;
    const std::int32_t x = static_cast<std::int32_t>(k % static_cast<std::uint32_t>(w_));
    const std::int32_t y = static_cast<std::int32_t>(k / static_cast<std::uint32_t>(w_));
    for (int d = 0; d < 8; ++d) {
      const std::int32_t nx = x + kDx[d], ny = y + kDy[d];
      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
      const auto nk = static_cast<std::size_t>(ny * w_ + nx);
      if (!std::isfinite(cost[nk])) continue;
      const bool diagonal = d >= 4;
      // A planned diagonal step may not cut the corner of a cell it may not enter; the
      // optimistic test lets it (the body may pass where two cells only touch).
      if (diagonal && rule != FieldRule::Solid &&
          (!std::isfinite(cost[static_cast<std::size_t>(y * w_ + nx)]) ||
           !std::isfinite(cost[static_cast<std::size_t>(ny * w_ + x)]))) {
        continue;
      }
      const double step = (diagonal ? std::numbers::sqrt2 : 1.0) * res * cost[nk];
      if (v + step < value_[nk]) {
        value_[nk] = v + step;
        open.push({value_[nk], static_cast<std::uint32_t>(nk)});
      }
    }
  }
}

bool GoalField::near_cut(Vec2 p) const {
  if (map_ == nullptr) return false;
  const auto [ix, iy] = map_->cell_of(p);
  constexpr std::int32_t kNear = kMaxSide / 4;
  return (cut_[0] && ix - x0_ < kNear) || (cut_[1] && iy - y0_ < kNear) || (cut_[2] && x0_ + w_ - 1 - ix < kNear) ||
         (cut_[3] && y0_ + h_ - 1 - iy < kNear);
}

bool GoalField::covers(Vec2 p) const {
  if (map_ == nullptr) return false;
  const auto [ix, iy] = map_->cell_of(p);
  const Vec2 c = map_->center(ix, iy);
  const double half = 0.5 * map_->resolution() + 1e-9;
  return std::abs(p.x - c.x) <= half && std::abs(p.y - c.y) <= half && ix >= x0_ && iy >= y0_ && ix < x0_ + w_ &&
         iy < y0_ + h_;
}

std::vector<Vec2> GoalField::descent(Vec2 p, std::size_t max_cells) const {
  std::vector<Vec2> out;
  if (!covers(p)) return out;
  auto [x, y] = map_->cell_of(p);
  double v = cell_value(x, y);
  while (out.size() < max_cells && std::isfinite(v) && v > 0.0) {
    std::int32_t bx = x, by = y;
    double best = v;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const double n = cell_value(x + dx, y + dy);
        if (n < best) {
          best = n;
          bx = x + dx;
          by = y + dy;
        }
      }
    }
    if (bx == x && by == y) break;
    x = bx;
    y = by;
    v = best;
    out.push_back(map_->center(x, y));
  }
  return out;
}

double GoalField::cell_value(std::int32_t ix, std::int32_t iy) const {
  if (ix < x0_ || iy < y0_ || ix >= x0_ + w_ || iy >= y0_ + h_) return kInfinity;
  return value_[static_cast<std::size_t>((iy - y0_) * w_ + (ix - x0_))];
}

double GoalField::at(Vec2 p) const {
  if (!covers(p)) return kInfinity;
  const auto [ix, iy] = map_->cell_of(p);
  return cell_value(ix, iy) + distance(p, map_->center(ix, iy));
}

}  // namespace forage
