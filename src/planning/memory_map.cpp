#include "forage/planning/memory_map.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <numbers>
#include <queue>
#include <tuple>

#include "forage/geometry/grid_walk.hpp"

namespace forage {

MemoryMap::MemoryMap(const Aabb& bounds, double resolution)
    : bounds_(bounds),
      resolution_(resolution),
      nx_(std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil((bounds.max.x - bounds.min.x) / resolution)))),
      ny_(std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil((bounds.max.y - bounds.min.y) / resolution)))) {}

namespace {

/// The cells [x0, x1] x [y0, y1] of the box round a virtual obstacle: those its disc may mark
/// (GoalField::load_flags()), and so those a field must read again when it comes or goes.
struct CellBox {
  std::int32_t x0, y0, x1, y1;
};
CellBox cells_round(const MemoryMap& map, const VirtualObstacle& v) {
  const auto [x0, y0] = map.cell_of(v.center - Vec2{v.radius, v.radius});
  const auto [x1, y1] = map.cell_of(v.center + Vec2{v.radius, v.radius});
  return {x0, y0, x1, y1};
}

/// The length in cells of the shortest 8-connected way between two cells over free ground.
double octile_distance(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by) {
  const double dx = std::abs(ax - bx), dy = std::abs(ay - by);
  return std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
}

// The eight steps of the fields: four straight, then four diagonal.
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

std::int64_t tile_key(std::int32_t tx, std::int32_t ty) { return (static_cast<std::int64_t>(tx) << 32) | static_cast<std::uint32_t>(ty); }
/// The tile (tx, ty) of a tile_key().
std::pair<std::int32_t, std::int32_t> tile_of(std::int64_t key) {
  return {static_cast<std::int32_t>(key >> 32), static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xffffffff))};
}

/// The flags a field under rule may not cross.
std::uint8_t forbidden_flags(FieldRule rule) {
  return rule == FieldRule::Solid    ? kMapSolid
         : rule == FieldRule::Explore ? (kMapSolid | kMapClosed)
                                      : (kMapSolid | kMapTight | kMapClosed);
}

}  // namespace

std::uint8_t MemoryMap::flags(std::int32_t ix, std::int32_t iy) const {
  if (!inside(ix, iy)) return kMapSolid | kMapTight | kMapRoomy;  // beyond the arena's edges
  const std::uint8_t shared = overlay_ ? static_cast<std::uint8_t>(overlay_->flags(ix, iy) & overlay_mask_) : 0;
  const auto it = tiles_.find(tile_key(ix / kTile, iy / kTile));
  if (it == tiles_.end()) return shared;
  return shared | it->second.cells[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)];
}

bool MemoryMap::tile_changed(std::int32_t tx, std::int32_t ty, std::uint64_t own, std::uint64_t layer) const {
  const auto it = tiles_.find(tile_key(tx, ty));
  if (it != tiles_.end() && it->second.stamp > own) return true;
  const MapLayer::Tile* shared = overlay_ ? overlay_->tile(tx, ty) : nullptr;
  return shared != nullptr && std::max(shared->blocking_stamp, shared->seen_stamp) > layer;
}

void MemoryMap::forget_beyond(std::int32_t ix, std::int32_t iy, std::int32_t reach) {
  const std::size_t forgotten = std::erase_if(tiles_, [&](const auto& entry) {
    const auto [tx, ty] = tile_of(entry.first);
    const std::int32_t dx = std::max({0, tx * kTile - ix, ix - (tx * kTile + kTile - 1)});
    const std::int32_t dy = std::max({0, ty * kTile - iy, iy - (ty * kTile + kTile - 1)});
    return dx > reach || dy > reach;
  });
  if (forgotten > 0) wide_stamp_ = ++stamp_;
}

bool MemoryMap::add(std::int32_t ix, std::int32_t iy, std::uint8_t flags, std::vector<MapCell>* fresh) {
  if (!inside(ix, iy) || flags == 0) return false;
  Tile& tile = tiles_[tile_key(ix / kTile, iy / kTile)];
  std::uint8_t& cell = tile.cells[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)];
  if ((cell | flags) == cell) return false;
  cell |= flags;
  tile.stamp = ++stamp_;
  tile.blocks[block_of(ix, iy)] |= flags;
  min_x_ = std::min(min_x_, ix);
  min_y_ = std::min(min_y_, iy);
  max_x_ = std::max(max_x_, ix);
  max_y_ = std::max(max_y_, iy);
  if (fresh != nullptr) fresh->push_back({.ix = ix, .iy = iy, .flags = cell});
  return true;
}

std::size_t MemoryMap::memory_bytes() const {
  // A node of either table: the value, the hash and the next pointer.
  constexpr std::size_t kNode = 2 * sizeof(void*);
  static_assert(sizeof(Tile) == 1048, "a tile's bytes set when swbfo forgets: a new size changes its ways");
  return tiles_.size() * (sizeof(Tile) + sizeof(std::int64_t) + kNode) +
         tiles_.bucket_count() * sizeof(void*) + complete_.size() * (sizeof(std::uint64_t) + kNode) +
         complete_.bucket_count() * sizeof(void*);
}

void MemoryMap::clear_closed() {
  for (auto& [key, tile] : tiles_) {
    std::uint8_t had = 0;
    for (std::uint8_t& c : tile.cells) {
      had |= c;
      c &= static_cast<std::uint8_t>(~kMapClosed);
    }
    if (had & kMapClosed) tile.stamp = ++stamp_;
    for (std::uint8_t& b : tile.blocks) b &= static_cast<std::uint8_t>(~kMapClosed);
  }
}

std::vector<MapCell> MemoryMap::cells() const {
  std::vector<MapCell> out;
  for (const auto& [key, tile] : tiles_) {
    const auto [tx, ty] = tile_of(key);
    for (std::int32_t k = 0; k < kTile * kTile; ++k) {
      const std::uint8_t f = tile.cells[static_cast<std::size_t>(k)];
      if (f != 0) out.push_back({.ix = tx * kTile + k % kTile, .iy = ty * kTile + k / kTile, .flags = f});
    }
  }
  std::sort(out.begin(), out.end(), [](const MapCell& a, const MapCell& b) { return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix; });
  return out;
}

void MemoryMap::copy_flags(std::int32_t x0, std::int32_t y0, std::int32_t w, std::int32_t h,
                           std::vector<std::uint8_t>& out) const {
  out.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  copy_flags(x0, y0, w, h, out.data(), static_cast<std::size_t>(w));
}

void MemoryMap::copy_flags(std::int32_t x0, std::int32_t y0, std::int32_t w, std::int32_t h, std::uint8_t* out,
                           std::size_t stride) const {
  static_assert(MapLayer::kTile == kTile);
  // Tile by tile: one hash lookup per tile, not per cell; a row of the tile's part at a time,
  // as bytes: zeros, a copy, or an OR with the layer's.
  for (std::int32_t ty = y0 / kTile; ty <= (y0 + h - 1) / kTile; ++ty) {
    for (std::int32_t tx = x0 / kTile; tx <= (x0 + w - 1) / kTile; ++tx) {
      const auto it = tiles_.find(tile_key(tx, ty));
      const std::uint8_t* own_tile = it == tiles_.end() ? nullptr : it->second.cells.data();
      const MapLayer::Tile* shared = overlay_ ? overlay_->tile(tx, ty) : nullptr;
      const std::int32_t ya = std::max(y0, ty * kTile), yb = std::min(y0 + h, (ty + 1) * kTile);
      const std::int32_t xa = std::max(x0, tx * kTile), xb = std::min(x0 + w, (tx + 1) * kTile);
      const auto n = static_cast<std::size_t>(xb - xa);
      const std::uint8_t mask = overlay_mask_;
      for (std::int32_t y = ya; y < yb; ++y) {
        const auto k = static_cast<std::size_t>((y % kTile) * kTile + xa % kTile);
        std::uint8_t* to = out + static_cast<std::size_t>(y - y0) * stride + static_cast<std::size_t>(xa - x0);
        const std::uint8_t* own = own_tile == nullptr ? nullptr : own_tile + k;
        const std::uint8_t* layer = shared == nullptr ? nullptr : shared->cells.data() + k;
        if (layer == nullptr) {
          if (own == nullptr) std::memset(to, 0, n);
          else std::memcpy(to, own, n);
        } else if (own == nullptr) {
          for (std::size_t j = 0; j < n; ++j) to[j] = static_cast<std::uint8_t>(layer[j] & mask);
        } else {
          for (std::size_t j = 0; j < n; ++j) to[j] = static_cast<std::uint8_t>(own[j] | (layer[j] & mask));
        }
      }
    }
  }
}

void MemoryMap::block_flags(std::int32_t bx0, std::int32_t by0, std::int32_t bw, std::int32_t bh, int block_log2,
                            std::vector<std::uint8_t>& out) const {
  out.assign(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), 0);
  const int up = block_log2 - 3;  // 8 x 8 blocks to a block: 2^up a side
  // (sx, sy): an 8 x 8 block of the arena's grid.
  auto put = [&](std::int32_t sx, std::int32_t sy, std::uint8_t f) {
    const std::int32_t bx = (sx >> up) - bx0, by = (sy >> up) - by0;
    if (f == 0 || bx < 0 || by < 0 || bx >= bw || by >= bh) return;
    out[static_cast<std::size_t>(by * bw + bx)] |= f;
  };
  static_assert(kTile == 32 && MapLayer::kTile == kTile);
  for (const auto& [key, tile] : tiles_) {
    const auto [tx, ty] = tile_of(key);
    for (std::int32_t sy = 0; sy < 4; ++sy) {
      for (std::int32_t sx = 0; sx < 4; ++sx) {
        // Eight rows of eight flags, a word each.
        std::uint64_t any = 0;
        for (std::int32_t r = 0; r < 8; ++r) {
          std::uint64_t row;
          std::memcpy(&row, tile.cells.data() + (sy * 8 + r) * kTile + sx * 8, sizeof row);
          any |= row;
        }
        any |= any >> 32;
        any |= any >> 16;
        any |= any >> 8;
        put(tx * 4 + sx, ty * 4 + sy, static_cast<std::uint8_t>(any & 0xff));
      }
    }
  }
  if (overlay_ == nullptr) return;
  overlay_->for_each_tile([&](std::int32_t tx, std::int32_t ty, const MapLayer::Tile& tile) {
    for (std::int32_t b = 0; b < 16; ++b) {
      const std::uint8_t f = tile.blocks[static_cast<std::size_t>(b)];
      put(tx * 4 + b % 4, ty * 4 + b / 4, static_cast<std::uint8_t>(f & overlay_mask_));
    }
  });
}

bool MemoryMap::clear_line(Vec2 a, Vec2 b, std::uint8_t forbidden) const {
  // Only the part within the box of flagged cells can meet one: clip [a, b] to it (Liang and
  // Barsky), so that a far goal costs the known ground, not the way to it (issue 11.3).
  if (empty()) return true;
  const Vec2 lo{bounds_.min.x + (min_x() - 1) * resolution_, bounds_.min.y + (min_y() - 1) * resolution_};
  const Vec2 hi{bounds_.min.x + (max_x() + 2) * resolution_, bounds_.min.y + (max_y() + 2) * resolution_};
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
  const MapLayer::Tile* cached_shared = nullptr;
  const auto shared_forbidden = static_cast<std::uint8_t>(forbidden & overlay_mask_);
  // Sample k's cell is cell_of(a + (b - a) (k / n)), two divisions and two floors. A sum in
  // cell units, u0 + k du, gives it for less wherever the sum lies safely inside a cell: it
  // and cell_of()'s value each lie within a few rounding errors of the exact quotient, far less
  // than the margin. Near a cell's edge (and outside the grid, where cell_of() clamps) the
  // cell is cell_of()'s own, so every sample's cell is cell_of()'s to the bit.
  const Vec2 d = b - a;
  const double inv_res = 1.0 / resolution_;
  const double ux0 = (a.x - bounds_.min.x) * inv_res, uy0 = (a.y - bounds_.min.y) * inv_res;
  const double dux = d.x / n * inv_res, duy = d.y / n * inv_res;
  const double margin =
      1e-12 * (1.0 + (std::abs(a.x) + std::abs(a.y) + std::abs(d.x) + std::abs(d.y) + std::abs(bounds_.min.x) +
                      std::abs(bounds_.min.y)) * inv_res);
  auto fast_index = [margin](double u, std::int32_t cells, std::int32_t& i) {
    if (!(u >= 0.0 && u < cells)) return false;
    const auto t = static_cast<std::int32_t>(u);  // u >= 0: truncation is the floor
    const double f = u - t;
    if (!(f > margin && f < 1.0 - margin)) return false;
    i = t;
    return true;
  };
  auto cell = [&](int k, std::int32_t& ix, std::int32_t& iy) {
    if (!fast_index(ux0 + k * dux, nx_, ix) || !fast_index(uy0 + k * duy, ny_, iy)) {
      std::tie(ix, iy) = cell_of(a + d * (static_cast<double>(k) / n));
    }
  };
  // The last sample k' <= k1 whose cell, by the sum in cell units, still lies in the 8 x 8 block
  // (bx, by), less one for rounding: an estimate, which the caller checks.
  auto last_in_block = [&](std::int32_t bx, std::int32_t by) {
    auto along = [](double u0, double du, std::int32_t block) {
      if (du == 0.0) return std::numeric_limits<double>::infinity();
      const double edge = du > 0.0 ? 8.0 * (block + 1) : 8.0 * block;
      return std::floor((edge - u0) / du) - 1.0;
    };
    const double last = std::min({along(ux0, dux, bx), along(uy0, duy, by), static_cast<double>(k1)});
    return last >= 0.0 ? static_cast<int>(last) : -1;
  };
  // Samples are half a cell apart: most fall in the cell before, already found clear. A block of
  // 8 x 8 cells whose flags (the map's, the layer's) hold no forbidden one is passed at once:
  // each sample's cell is monotonic in k along each axis, so every sample between two whose
  // cells lie in the block lies in it too.
  std::int32_t last_x = -1, last_y = -1;
  for (int k = k0; k <= k1; ++k) {
    std::int32_t ix = 0, iy = 0;
    cell(k, ix, iy);
    if (ix == last_x && iy == last_y) continue;
    last_x = ix;
    last_y = iy;
    const std::int64_t key = tile_key(ix / kTile, iy / kTile);
    if (key != cached_key) {
      const auto it = tiles_.find(key);
      cached = it == tiles_.end() ? nullptr : &it->second;
      cached_shared = overlay_ ? overlay_->tile(ix / kTile, iy / kTile) : nullptr;
      cached_key = key;
    }
    const std::size_t block = block_of(ix, iy);
    if ((cached == nullptr || !(cached->blocks[block] & forbidden)) &&
        (cached_shared == nullptr || !(cached_shared->blocks[block] & shared_forbidden))) {
      const int skip = last_in_block(ix / 8, iy / 8);
      if (skip > k) {
        std::int32_t jx = 0, jy = 0;
        cell(skip, jx, jy);
        if (jx / 8 == ix / 8 && jy / 8 == iy / 8) {
          k = skip;
          last_x = jx;
          last_y = jy;
        }
      }
      continue;
    }
    const auto c = static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile);
    if (cached != nullptr && (cached->cells[c] & forbidden)) return false;
    if (cached_shared != nullptr && (cached_shared->cells[c] & shared_forbidden)) return false;
  }
  return true;
}

bool MemoryMap::assign_obstacle_flags(std::int32_t ix, std::int32_t iy, std::uint8_t flags,
                                      std::vector<MapCell>* fresh) {
  if (!inside(ix, iy)) return false;
  constexpr std::uint8_t kObstacle = kMapSolid | kMapTight | kMapRoomy;
  // The robot's own cell: flags() also ORs in the swarm's layer, whose cells this map does not
  // hold (and a cell flagged there only may have no tile here).
  const std::int64_t key = tile_key(ix / kTile, iy / kTile);
  const auto k = static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile);
  const auto it = tiles_.find(key);
  const std::uint8_t had = it == tiles_.end() ? 0 : it->second.cells[k];
  const auto want = static_cast<std::uint8_t>((had & ~kObstacle) | (flags & kObstacle));
  if (want == had) return false;
  // add() makes the tile and grows the box of flagged cells; a cell that only loses flags had a tile.
  if (want & ~had) add(ix, iy, static_cast<std::uint8_t>(want & ~had));
  Tile& tile = tiles_.at(key);
  tile.cells[k] = want;
  tile.stamp = ++stamp_;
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
  auto in_view = [&](std::int32_t ix, std::int32_t iy) { return distance2(center(ix, iy), p) <= range2; };
  const std::int32_t px = std::clamp(cell_of(p).first, x0, x1);
  for (std::int32_t iy = y0; iy <= y1; ++iy) {
    // A row's cells in view are one run: a centre's x grows with ix, and the test is monotonic in
    // |dx| under rounding, so it holds from the nearest cell out to each end of the run. The
    // nearest is p's column or one beside it (clamped to the box); the ends are found from an
    // estimate, then by the test itself, so the run is the per-cell test's to the bit.
    std::int32_t seed = px;
    if (!in_view(seed, iy)) {
      if (seed > x0 && in_view(seed - 1, iy)) --seed;
      else if (seed < x1 && in_view(seed + 1, iy)) ++seed;
      else continue;  // the nearest cell of the row is out of view: all are
    }
    const double dy = center(seed, iy).y - p.y;
    const double half = std::sqrt(std::max(0.0, range2 - dy * dy));
    std::int32_t xa = std::clamp(cell_of(Vec2{p.x - half, p.y}).first, x0, seed);
    std::int32_t xb = std::clamp(cell_of(Vec2{p.x + half, p.y}).first, seed, x1);
    if (in_view(xa, iy)) {
      while (xa > x0 && in_view(xa - 1, iy)) --xa;
    } else {
      while (!in_view(xa, iy)) ++xa;  // stops at seed at the latest
    }
    if (in_view(xb, iy)) {
      while (xb < x1 && in_view(xb + 1, iy)) ++xb;
    } else {
      while (!in_view(xb, iy)) --xb;
    }
    // Most of the view was seen before: a tile's part of the run is looked up once and read as
    // bytes; add() marks the cells not seen, in the same order as cell by cell.
    for (std::int32_t tx = xa / kTile; tx <= xb / kTile; ++tx) {
      const std::int32_t a = std::max(xa, tx * kTile), b = std::min(xb, tx * kTile + kTile - 1);
      const auto it = tiles_.find(tile_key(tx, iy / kTile));
      if (it != tiles_.end()) {
        const std::uint8_t* row = it->second.cells.data() + static_cast<std::size_t>((iy % kTile) * kTile);
        const std::int32_t first = a - tx * kTile, last = b - tx * kTile;
        bool all_seen = true;
        for (std::int32_t j = first; j <= last; ++j) all_seen &= (row[j] & kMapSeen) != 0;
        if (all_seen) continue;
        for (std::int32_t j = first; j <= last; ++j) {
          if (!(row[j] & kMapSeen)) add(tx * kTile + j, iy, kMapSeen, fresh);
        }
      } else {
        for (std::int32_t ix = a; ix <= b; ++ix) add(ix, iy, kMapSeen, fresh);
      }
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

// The costs of the field being computed or repaired, by flag byte, made by load_costs(): a
// cell's cost is its flags' (cost_at()), read from 256 entries rather than from an array of the
// box's cells made anew for every field and repair.
static thread_local std::array<double, 256> t_cost_of;
// The least and the most of the finite costs any cell may have under the rule: the least scales
// the focus's heuristic (compute()), and both size the buckets (propagate()), which give the same
// values whatever their width.
static thread_local double t_cost_least = 1.0, t_cost_most = 1.0;

void GoalField::compute(const MemoryMap& map, Vec2 goal, Vec2 robot, std::span<const VirtualObstacle> vos,
                        FieldRule rule, double vo_cost, double roomy_cost, double tight_cost, double window, double unknown_cost,
                        bool walls_beyond, double focus) {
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
      const auto [ax, ay, bx, by] = cells_round(map, v);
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
  // arena and however far the goal (issue 11.3). A side cut off may then be a source (which
  // ones: below), whose cells hold their octile distance to the goal's cell: the exact grid
  // distance over free ground of cost 1, so the least any way beyond could cost. When the box
  // must be cut anyway (a goal far off in a large arena), it is cut to the window's width round
  // the robot (issue 14.4): the field covers the robot's surroundings, grown while it holds no
  // way, not 768² cells of mostly unknown ground. A box round the robot alone in every case
  // forgot the known ground between robot and goal, and a robot at a long wall went back and
  // forth until timeout.
  const std::int32_t full_x0 = x0_, full_y0 = y0_, full_w = w_, full_h = h_;
  max_side_ = kMaxSide;
  if (std::isfinite(window) && (w_ > kMaxSide || h_ > kMaxSide)) {
    const double cells = 2.0 * (std::ceil(window / map.resolution()) + kBorder) + 1.0;
    max_side_ = static_cast<std::int32_t>(std::min(cells, static_cast<double>(kMaxSide)));
  }
  auto cut = [this](std::int32_t robot_cell, std::int32_t& lo, std::int32_t& size) {
    if (size <= max_side_) return;
    lo = std::clamp(robot_cell - max_side_ / 2, lo, lo + size - max_side_);
    size = max_side_;
  };
  cut(rx, x0_, w_);
  cut(ry, y0_, h_);
  cut_ = {x0_ > full_x0, y0_ > full_y0, x0_ + w_ < full_x0 + full_w, y0_ + h_ < full_y0 + full_h};
  // The sides that hold sources. A planned way leaves the box only through a side the goal lies
  // beyond: a side cut off beside or behind the robot would offer, at its octile bound, a way
  // out and round that ignores every wall it knows beyond the box, and a robot at a wall across
  // a far goal's way went back and forth along it until timeout, its field turning to whichever
  // way the box hid (FieldWindow.AWallAcrossAFarGoalsWayIsGoneRound). A planned way not seen is
  // found by a wider window, as when the box holds no way at all. The optimistic Solid test
  // keeps every cut side: what proves a goal cut off must not miss a way.
  const bool any_side = rule == FieldRule::Solid;
  source_ = {cut_[0] && (any_side || gx < x0_), cut_[1] && (any_side || gy < y0_),
             cut_[2] && (any_side || gx >= x0_ + w_), cut_[3] && (any_side || gy >= y0_ + h_)};
  gx_ = gx;
  gy_ = gy;
  rule_ = rule;
  vo_cost_ = vo_cost;
  roomy_cost_ = roomy_cost;
  tight_cost_ = tight_cost;
  unknown_cost_ = unknown_cost;
  for (std::vector<double>& e : rim_extra_) e.clear();
  if (walls_beyond) coarse_sources(map);
  load_flags(map, vos, flags_);
  note_read(map, vos);
  // The focus's heuristic counts each cell of octile distance at the least any cell may cost
  // under the rule, whatever the map: the map may change before update(), and a cell that
  // became cheaper than the heuristic counts would break the bound's soundness.
  fx_ = rx - x0_;
  fy_ = ry - y0_;
  focus_ = focus;
  widenings_ = 0;
  load_costs();
  focus_scale_ = std::isfinite(focus) ? t_cost_least * map.resolution() * (1.0 - kFocusSlack) : 0.0;
  solve();
}

inline double GoalField::heuristic(std::int32_t x, std::int32_t y) const {
  return octile_distance(x, y, fx_, fy_) * focus_scale_;
}

void GoalField::solve() const {
  value_.assign(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), kInfinity);
  bound_ = kInfinity;
  partial_ = false;
  // Dijkstra from the goal cell, which is a source whatever it holds (the goal is in free space;
  // its cell may still touch an obstacle's margin); or from the sides cut off.
  thread_local std::vector<Item> sources;
  sources.clear();
  auto source = [&](std::int32_t x, std::int32_t y) {
    const auto k = static_cast<std::uint32_t>(y * w_ + x);
    const double s = seed(x, y);
    if (s < value_[k]) {
      value_[k] = static_cast<float>(s);  // exact: seed() rounds
      sources.push_back({s, k});
    }
  };
  if (goal_inside()) {
    source(gx_ - x0_, gy_ - y0_);
  } else {
    for (std::int32_t y = 0; y < h_; ++y) {
      source(0, y);
      source(w_ - 1, y);
    }
    for (std::int32_t x = 0; x < w_; ++x) {
      source(x, 0);
      source(x, h_ - 1);
    }
  }
  propagate(sources, std::isfinite(focus_));
  // Values so large that a float's rounding of a step may pass the heuristic's slack: the bound
  // may have left out a cell the way needs, so every value, as the whole box gives them.
  if (partial_ && bound_ > most_focused_value()) refocus(kInfinity);
}

double GoalField::most_focused_value() const {
  // A float's rounding of v is within v 2^-24; a step lowers the heuristic by at most its
  // length at focus_scale_ / (1 - kFocusSlack) a metre, and raises the value by at least that
  // less the rounding. Half the limit, for the rounding of the sums themselves.
  return 0x1p23 * kFocusSlack * focus_scale_;
}

bool GoalField::goal_inside() const { return gx_ >= x0_ && gy_ >= y0_ && gx_ < x0_ + w_ && gy_ < y0_ + h_; }

double GoalField::seed(std::int32_t x, std::int32_t y) const {
  if (goal_inside()) return x0_ + x == gx_ && y0_ + y == gy_ ? 0.0 : kInfinity;
  // The least extra of the source sides (x, y) lies on (a corner lies on two, with one value).
  double extra = kInfinity;
  auto side = [&](int s, std::int32_t along) {
    const std::vector<double>& e = rim_extra_[static_cast<std::size_t>(s)];
    extra = std::min(extra, e.empty() ? 0.0 : e[static_cast<std::size_t>(along)]);
  };
  if (source_[0] && x == 0) side(0, y);
  if (source_[1] && y == 0) side(1, x);
  if (source_[2] && x == w_ - 1) side(2, y);
  if (source_[3] && y == h_ - 1) side(3, x);
  if (!std::isfinite(extra) || !std::isfinite(cost(flags_[static_cast<std::size_t>(y * w_ + x)]))) return kInfinity;
  return stored(octile_distance(x0_ + x, y0_ + y, gx_, gy_) * map_->resolution() + extra);
}

void GoalField::coarse_sources(const MemoryMap& map) {
  if (rule_ == FieldRule::Solid || !(source_[0] || source_[1] || source_[2] || source_[3]) || map.empty()) return;
  // The octile bound of a cut side's cell is the way to the goal over free ground: beyond the
  // box it ignores every wall the robot (or the swarm) knows there, and a robot at a long wall
  // across a far goal's way drove a detour hundreds of metres long, or went back and forth,
  // since its field turned to whichever way the box hid. A coarse field (Dijkstra over blocks
  // of cells, over the known ground and the box, a block barred when any of its cells is)
  // measures how much longer than its octile bound each block's way to the goal is, and the
  // cut sides' cells hold that much more. A coarse field with no blocked block beyond the box
  // adds nothing, and a box with nothing known beyond it keeps the octile bound, to the bit.
  std::int32_t lo_x = std::min(x0_, map.min_x()), lo_y = std::min(y0_, map.min_y());
  std::int32_t hi_x = std::max(x0_ + w_ - 1, map.max_x()), hi_y = std::max(y0_ + h_ - 1, map.max_y());
  lo_x = std::max(lo_x, 0);
  lo_y = std::max(lo_y, 0);
  hi_x = std::min(hi_x, map.width() - 1);
  hi_y = std::min(hi_y, map.height() - 1);
  int k = 3;
  while (((std::max(hi_x - lo_x, hi_y - lo_y) + 1) >> k) + 3 > kCoarseSide) ++k;
  // A block more round it, where the way round a wall's end runs.
  const std::int32_t bx0 = std::max(0, (lo_x >> k) - 1), by0 = std::max(0, (lo_y >> k) - 1);
  const std::int32_t bw = std::min((map.width() - 1) >> k, (hi_x >> k) + 1) - bx0 + 1;
  const std::int32_t bh = std::min((map.height() - 1) >> k, (hi_y >> k) + 1) - by0 + 1;
  thread_local std::vector<std::uint8_t> blocks;
  map.block_flags(bx0, by0, bw, bh, k, blocks);
  const std::uint8_t forbidden = forbidden_flags(rule_);
  auto barred = [&](std::int32_t x, std::int32_t y) { return (blocks[static_cast<std::size_t>(y * bw + x)] & forbidden) != 0; };
  auto inside_box = [&](std::int32_t x, std::int32_t y) {
    return ((bx0 + x) << k) >= x0_ && ((bx0 + x + 1) << k) <= x0_ + w_ && ((by0 + y) << k) >= y0_ &&
           ((by0 + y + 1) << k) <= y0_ + h_;
  };
  bool beyond = false;
  for (std::int32_t y = 0; y < bh && !beyond; ++y) {
    for (std::int32_t x = 0; x < bw && !beyond; ++x) beyond = barred(x, y) && !inside_box(x, y);
  }
  if (!beyond) return;
  // Dijkstra over the blocks, in blocks, from the goal's block (a source whatever it holds), or,
  // when it lies beyond the coarse box, from the box's sides the goal lies beyond, at their
  // octile bound: as for the fine box, a side beside or behind would offer a way out and round
  // that ignores the walls the coarse box holds.
  const std::int32_t gbx = (gx_ >> k) - bx0, gby = (gy_ >> k) - by0;
  thread_local std::vector<double> value;
  value.assign(blocks.size(), kInfinity);
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  auto reach = [&](std::int32_t x, std::int32_t y, double v) {
    const auto b = static_cast<std::uint32_t>(y * bw + x);
    if (v < value[b]) {
      value[b] = v;
      open.push({v, b});
    }
  };
  if (gbx >= 0 && gby >= 0 && gbx < bw && gby < bh) {
    reach(gbx, gby, 0.0);
  } else {
    for (std::int32_t y = 0; y < bh; ++y) {
      for (std::int32_t x = 0; x < bw; ++x) {
        const bool side =
            (gbx < 0 && x == 0) || (gby < 0 && y == 0) || (gbx >= bw && x == bw - 1) || (gby >= bh && y == bh - 1);
        if (side && !barred(x, y)) reach(x, y, octile_distance(x, y, gbx, gby));
      }
    }
  }
  while (!open.empty()) {
    const auto [v, b] = open.top();
    open.pop();
    if (v > value[b]) continue;
    const auto x = static_cast<std::int32_t>(b % static_cast<std::uint32_t>(bw));
    const auto y = static_cast<std::int32_t>(b / static_cast<std::uint32_t>(bw));
    for (int d = 0; d < 8; ++d) {
      const std::int32_t nx = x + kDx[d], ny = y + kDy[d];
      if (nx < 0 || ny < 0 || nx >= bw || ny >= bh || barred(nx, ny)) continue;
      if (d >= 4 && (barred(nx, y) || barred(x, ny))) continue;  // no corner cut
      reach(nx, ny, v + (d >= 4 ? std::numbers::sqrt2 : 1.0));
    }
  }
  // A cell's extra: its block's way (through the best block round it, when its own is barred)
  // less the block's octile bound, in metres; nothing where that is only rounding.
  const double block_metres = static_cast<double>(1 << k) * map.resolution();
  bool any = false;
  auto extra_at = [&](std::int32_t fx, std::int32_t fy) {
    const std::int32_t x = (fx >> k) - bx0, y = (fy >> k) - by0;
    double best = kInfinity;
    for (std::int32_t dy = -1; dy <= 1; ++dy) {
      for (std::int32_t dx = -1; dx <= 1; ++dx) {
        const std::int32_t nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= bw || ny >= bh) continue;
        const double v = value[static_cast<std::size_t>(ny * bw + nx)];
        if (std::isfinite(v)) best = std::min(best, v + octile_distance(nx, ny, x, y));
      }
    }
    if (!std::isfinite(best)) return kInfinity;
    any = true;
    const double bound = octile_distance(x, y, gbx, gby);
    return best - bound <= 1e-9 * (1.0 + bound) ? 0.0 : (best - bound) * block_metres;
  };
  for (int s = 0; s < 4; ++s) {
    if (!source_[static_cast<std::size_t>(s)]) continue;
    std::vector<double>& e = rim_extra_[static_cast<std::size_t>(s)];
    const bool along_x = s == 1 || s == 3;
    e.resize(static_cast<std::size_t>(along_x ? w_ : h_));
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(e.size()); ++i) {
      const std::int32_t fx = along_x ? x0_ + i : (s == 0 ? x0_ : x0_ + w_ - 1);
      const std::int32_t fy = along_x ? (s == 1 ? y0_ : y0_ + h_ - 1) : y0_ + i;
      e[static_cast<std::size_t>(i)] = extra_at(fx, fy);
    }
  }
  // A coarse field with no way from any of them knows too little (it bars a block for one
  // blocked cell): the octile bound, then.
  if (!any) {
    for (std::vector<double>& e : rim_extra_) e.clear();
  }
}

void GoalField::load_flags(const MemoryMap& map, std::span<const VirtualObstacle> vos,
                           std::vector<std::uint8_t>& out) const {
  out.resize(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_));
  load_flags(map, vos, out, x0_, y0_, x0_ + w_, y0_ + h_);
}

void GoalField::load_flags(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::vector<std::uint8_t>& out,
                           std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb) const {
  const auto stride = static_cast<std::size_t>(w_);
  map.copy_flags(xa, ya, xb - xa, yb - ya, out.data() + static_cast<std::size_t>(ya - y0_) * stride + (xa - x0_), stride);
  if (rule_ == FieldRule::Solid) return;
  const double res = map.resolution();
  for (const VirtualObstacle& v : vos) {
    const auto [ax, ay, bx, by] = cells_round(map, v);
    for (std::int32_t y = std::max(ay, ya); y <= std::min(by, yb - 1); ++y) {
      for (std::int32_t x = std::max(ax, xa); x <= std::min(bx, xb - 1); ++x) {
        if (distance(map.center(x, y), v.center) > v.radius + 0.5 * res) continue;
        out[static_cast<std::size_t>(y - y0_) * stride + static_cast<std::size_t>(x - x0_)] |= kInVirtualObstacle;
      }
    }
  }
}

void GoalField::note_read(const MemoryMap& map, std::span<const VirtualObstacle> vos) {
  read_stamp_ = map.stamp();
  read_layer_stamp_ = map.layer_stamp();
  read_vos_.assign(vos.begin(), vos.end());
}

void GoalField::changed_cells(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::vector<std::uint8_t>& fresh,
                              std::vector<std::uint32_t>& changed) const {
  changed.clear();
  const std::size_t cells = value_.size();
  // Cells changed where something was forgotten or the layer replaced: every one is read.
  if (map.wide_stamp() > read_stamp_) {
    load_flags(map, vos, fresh);
    // Eight cells at a time past the equal ones (most of them); the changed in increasing order.
    for (std::size_t from = 0; from < cells; from += 8) {
      const std::size_t to = std::min(from + 8, cells);
      if (to - from == 8 && std::memcmp(fresh.data() + from, flags_.data() + from, 8) == 0) continue;
      for (std::size_t k = from; k < to; ++k) {
        if (fresh[k] != flags_[k]) changed.push_back(static_cast<std::uint32_t>(k));
      }
    }
    return;
  }
  // Otherwise only the tiles whose stamps moved, and those a virtual obstacle added or gone
  // touches.
  constexpr std::int32_t kTile = MapLayer::kTile;
  const std::int32_t tx0 = x0_ / kTile, ty0 = y0_ / kTile;
  const std::int32_t ntx = (x0_ + w_ - 1) / kTile - tx0 + 1, nty = (y0_ + h_ - 1) / kTile - ty0 + 1;
  thread_local std::vector<std::uint8_t> dirty;
  dirty.assign(static_cast<std::size_t>(ntx) * static_cast<std::size_t>(nty), 0);
  bool any = false;
  for (std::int32_t j = 0; j < nty; ++j) {
    for (std::int32_t i = 0; i < ntx; ++i) {
      const bool d = map.tile_changed(tx0 + i, ty0 + j, read_stamp_, read_layer_stamp_);
      dirty[static_cast<std::size_t>(j * ntx + i)] = d ? 1 : 0;
      any = any || d;
    }
  }
  auto same = [](const VirtualObstacle& a, const VirtualObstacle& b) { return a.center == b.center && a.radius == b.radius; };
  if (rule_ != FieldRule::Solid && !std::equal(vos.begin(), vos.end(), read_vos_.begin(), read_vos_.end(), same)) {
    for (const std::span<const VirtualObstacle> list : {vos, std::span<const VirtualObstacle>(read_vos_)}) {
      for (const VirtualObstacle& v : list) {
        // The cells load_flags() may mark for it, by tile, within the box.
        const auto [ax, ay, bx, by] = cells_round(map, v);
        const std::int32_t ia = std::max(ax / kTile - tx0, 0), ib = std::min(bx / kTile - tx0, ntx - 1);
        const std::int32_t ja = std::max(ay / kTile - ty0, 0), jb = std::min(by / kTile - ty0, nty - 1);
        for (std::int32_t j = ja; j <= jb; ++j) {
          for (std::int32_t i = ia; i <= ib; ++i) {
            dirty[static_cast<std::size_t>(j * ntx + i)] = 1;
            any = true;
          }
        }
      }
    }
  }
  if (!any) return;
  fresh.resize(cells);
  // The part of tile (i, j) within the box.
  auto part = [&](std::int32_t i, std::int32_t j, std::int32_t& xa, std::int32_t& ya, std::int32_t& xb, std::int32_t& yb) {
    xa = std::max(x0_, (tx0 + i) * kTile);
    ya = std::max(y0_, (ty0 + j) * kTile);
    xb = std::min(x0_ + w_, (tx0 + i + 1) * kTile);
    yb = std::min(y0_ + h_, (ty0 + j + 1) * kTile);
  };
  for (std::int32_t j = 0; j < nty; ++j) {
    for (std::int32_t i = 0; i < ntx; ++i) {
      if (!dirty[static_cast<std::size_t>(j * ntx + i)]) continue;
      std::int32_t xa = 0, ya = 0, xb = 0, yb = 0;
      part(i, j, xa, ya, xb, yb);
      load_flags(map, vos, fresh, xa, ya, xb, yb);
    }
  }
  // Row by row across the tiles read, so that the changed come in increasing order as above.
  for (std::int32_t y = y0_; y < y0_ + h_; ++y) {
    const std::int32_t j = y / kTile - ty0;
    for (std::int32_t i = 0; i < ntx; ++i) {
      if (!dirty[static_cast<std::size_t>(j * ntx + i)]) continue;
      std::int32_t xa = 0, ya = 0, xb = 0, yb = 0;
      part(i, j, xa, ya, xb, yb);
      const std::size_t row = static_cast<std::size_t>(y - y0_) * static_cast<std::size_t>(w_);
      for (auto k = row + static_cast<std::size_t>(xa - x0_); k < row + static_cast<std::size_t>(xb - x0_); ++k) {
        if (fresh[k] != flags_[k]) changed.push_back(static_cast<std::uint32_t>(k));
      }
    }
  }
}

double GoalField::cost(std::uint8_t f) const {
  // Cost per metre of entering a cell; infinite where the rule forbids it.
  if (f & forbidden_flags(rule_)) return kInfinity;
  if (rule_ == FieldRule::Solid) return 1.0;
  double c = 1.0;
  if (f & kMapTight) c = tight_cost_;
  else if (f & kMapRoomy) c = roomy_cost_;
  else if (!(f & kMapSeen)) c = unknown_cost_;
  if (f & kInVirtualObstacle) c = std::max(c, vo_cost_);
  return c;
}

namespace {


/// f(d, nx, ny, nk) for each neighbour (nx, ny) = (x, y) + sign * delta_d inside the w x h box,
/// nk its index: sign +1 the cells (x, y) steps into along d, -1 those that step into (x, y).
template <class F>
void for_each_neighbour(std::int32_t x, std::int32_t y, std::int32_t w, std::int32_t h, int sign, F&& f) {
  for (int d = 0; d < 8; ++d) {
    const std::int32_t nx = x + sign * kDx[d], ny = y + sign * kDy[d];
    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
    f(d, nx, ny, static_cast<std::uint32_t>(ny * w + nx));
  }
}

}  // namespace

void GoalField::load_costs() const {
  t_cost_least = kInfinity;
  t_cost_most = 0.0;
  for (int f = 0; f < 256; ++f) {
    const double c = cost(static_cast<std::uint8_t>(f));
    t_cost_of[static_cast<std::size_t>(f)] = c;
    if (!std::isfinite(c)) continue;
    t_cost_least = std::min(t_cost_least, c);
    t_cost_most = std::max(t_cost_most, c);
  }
  if (!std::isfinite(t_cost_least)) t_cost_least = t_cost_most = 1.0;  // nothing to enter
}

[[gnu::always_inline]] inline double GoalField::cost_at(std::size_t k) const { return t_cost_of[flags_[k]]; }

inline double GoalField::step_value(std::int32_t x, std::int32_t y, int d) const {
  // From (x, y) into its neighbour d: infinite when the rule forbids the step. One expression
  // for compute() and update(), so that both give the same bits.
  const std::int32_t nx = x + kDx[d], ny = y + kDy[d];
  const double c = cost_at(static_cast<std::size_t>(ny * w_ + nx));
  if (c == kInfinity) return kInfinity;
  const bool diagonal = d >= 4;
  // A planned diagonal step may not cut the corner of a cell it may not enter; the optimistic
  // test lets it (the body may pass where two cells only touch).
  if (diagonal && rule_ != FieldRule::Solid &&
      (cost_at(static_cast<std::size_t>(y * w_ + nx)) == kInfinity ||
       cost_at(static_cast<std::size_t>(ny * w_ + x)) == kInfinity)) {
    return kInfinity;
  }
  return stored(value_[static_cast<std::size_t>(y * w_ + x)] + (diagonal ? std::numbers::sqrt2 : 1.0) * map_->resolution() * c);
}

// relax_from(), its steps and propagate()'s push are inlined by force: once propagate() had a
// focused twin, GCC 12 left them out of line, and a field took up to a fifth longer
// (BM_MemoryField/200).
template <class Lowered>
[[gnu::always_inline]] inline void GoalField::relax_from(std::uint32_t k, std::int32_t x, std::int32_t y,
                                                         Lowered&& lowered) const {
  if (x == 0 || y == 0 || x == w_ - 1 || y == h_ - 1) {
    for_each_neighbour(x, y, w_, h_, +1, [&](int d, std::int32_t nx, std::int32_t ny, std::uint32_t nk) {
      const double candidate = step_value(x, y, d);
      if (candidate < value_[nk]) {
        value_[nk] = static_cast<float>(candidate);  // exact: stored()
        lowered(candidate, nk, nx, ny);
      }
    });
    return;
  }
  // Inside the box's rim: step_value()'s arithmetic, with the four sides' costs loaded once for
  // the corner rule and no bounds to test.
  const double v = value_[k];
  const double straight = 1.0 * map_->resolution(), diagonal = std::numbers::sqrt2 * map_->resolution();
  const auto w = static_cast<std::uint32_t>(w_);
  const double east = cost_at(k + 1), west = cost_at(k - 1), north = cost_at(k + w), south = cost_at(k - w);
  auto enter = [&](std::uint32_t nk, double c, double length, std::int32_t dx,
                   std::int32_t dy) __attribute__((always_inline)) {
    if (c == kInfinity) return;
    const double candidate = stored(v + length * c);
    if (candidate < value_[nk]) {
      value_[nk] = static_cast<float>(candidate);
      lowered(candidate, nk, x + dx, y + dy);
    }
  };
  enter(k + 1, east, straight, 1, 0);
  enter(k - 1, west, straight, -1, 0);
  enter(k + w, north, straight, 0, 1);
  enter(k - w, south, straight, 0, -1);
  // A diagonal step may not cut the corner of a cell it may not enter (but under the Solid rule).
  const bool corners = rule_ != FieldRule::Solid;
  auto open = [&](double a, double b) { return !corners || (a != kInfinity && b != kInfinity); };
  if (open(east, north)) enter(k + w + 1, cost_at(k + w + 1), diagonal, 1, 1);
  if (open(east, south)) enter(k - w + 1, cost_at(k - w + 1), diagonal, 1, -1);
  if (open(west, north)) enter(k + w - 1, cost_at(k + w - 1), diagonal, -1, 1);
  if (open(west, south)) enter(k - w - 1, cost_at(k - w - 1), diagonal, -1, -1);
}

void GoalField::propagate(std::vector<Item>& sources, bool find_bound) const {
  if (std::isfinite(focus_)) {
    propagate_as<true>(sources, find_bound);
  } else {
    propagate_as<false>(sources, find_bound);
  }
}

template <bool kFocused>
void GoalField::propagate_as(std::vector<Item>& sources, bool find_bound) const {
  if (sources.empty()) return;
  // Dijkstra from the sources, which already hold their values, on Dial's buckets (Dial 1969)
  // rather than a binary heap, whose sifting was two thirds of a field's time (issue 14.4).
  // The values are the heap's to the bit, whatever the order cells are taken in: a cell's value
  // only falls, each fall queues it again, and the values come to the one solution of "a cell
  // holds the least of its seed and of its neighbours' values plus the step" (one, since every
  // step adds at least res * least cost). Taken by rising value, a cell is taken once; buckets
  // half the cheapest step wide keep that: no cell can lower another of its own bucket. A step
  // reaches at most `span` buckets ahead, so a ring of that many buckets holds them all. When
  // the costs' range asks for more than kMaxBuckets, or the values are too large to number
  // their buckets exactly, a binary heap instead.
  //
  // Focused (focus_ finite), cells are taken by value plus heuristic(), a lower bound on the
  // way on to the robot's cell that no step lowers (A*'s order, with the robot as its goal; a
  // step may then stay in its bucket, and a cell lowered within a bucket is taken again), and
  // every cell whose value plus heuristic() is at or above bound_ is left without a value:
  // the way from the robot, and every way within focus_ of it, runs through lower cells only,
  // so the cells below bound_ hold the values the whole box would (issue 14.4).
  constexpr bool focused = kFocused;
  const auto w = static_cast<std::uint32_t>(w_);
  auto key_of = [&](double v, std::int32_t x, std::int32_t y) { return focused ? v + heuristic(x, y) : v; };
  const auto focus_k = static_cast<std::uint32_t>(fy_ * w_ + fx_);
  // A cell left out by the bound holds no value: the cells below it do not depend on it.
  auto leave = [&](std::uint32_t k) {
    const auto x = static_cast<std::int32_t>(k % w), y = static_cast<std::int32_t>(k / w);
    if (std::isfinite(value_[k]) && value_[k] + heuristic(x, y) >= bound_) {
      value_[k] = kInfinity;
      partial_ = true;
    }
  };
  struct Keyed {
    double key, value;
    std::uint32_t k;
  };
  thread_local std::vector<Keyed> keyed;
  keyed.clear();
  for (const auto& [v, k] : sources) {
    keyed.push_back({key_of(v, static_cast<std::int32_t>(k % w), static_cast<std::int32_t>(k / w)), v, k});
  }
  sources.clear();
  const double least_step = map_->resolution() * t_cost_least;
  const double ratio = t_cost_most / t_cost_least + (focused ? focus_scale_ / least_step : 0.0);
  constexpr double kMaxBuckets = 4096.0;
  const double span = std::ceil(2.0 * std::numbers::sqrt2 * ratio) + 3.0;
  const double inv_width = 2.0 / least_step;
  double most = 0.0, least = kInfinity;
  for (const Keyed& s : keyed) {
    most = std::max(most, s.key);
    least = std::min(least, s.key);
  }
  // Values below 2^40 bucket widths: a step of at least two widths always moves at least one bucket on.
  const double most_value = most + static_cast<double>(value_.size()) * std::numbers::sqrt2 * map_->resolution() * t_cost_most +
                            (focused ? static_cast<double>(w_ + h_) * focus_scale_ : 0.0);
  if (!(least_step > 0.0) || !(span <= kMaxBuckets) || !(most_value * inv_width < 0x1p40)) {
    thread_local std::vector<Item> heap;
    heap.clear();
    for (const Keyed& s : keyed) heap.push_back({s.key, s.k});
    std::make_heap(heap.begin(), heap.end(), std::greater<>{});
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<>{});
      const auto [key, k] = heap.back();
      const auto x = static_cast<std::int32_t>(k % w), y = static_cast<std::int32_t>(k / w);
      if (key > key_of(value_[k], x, y)) {
        heap.pop_back();
        continue;
      }
      if (key >= bound_) break;  // and every key after it: the rest hold no value
      heap.pop_back();
      relax_from(k, x, y, [&](double lowered, std::uint32_t nk, std::int32_t nx, std::int32_t ny) {
        heap.push_back({key_of(lowered, nx, ny), nk});
        std::push_heap(heap.begin(), heap.end(), std::greater<>{});
      });
      if (focused && find_bound && k == focus_k) {
        bound_ = value_[k] + focus_;
        find_bound = false;
      }
    }
    for (const Item& item : heap) leave(item.second);
    return;
  }
  auto bucket_of = [inv_width](double key) { return static_cast<std::int64_t>(key * inv_width); };  // key >= 0
  // A ring that holds the sources' buckets as well takes them all at once; wider apart, they are
  // sorted and join the ring as it comes within reach of them.
  // The ring's length is a power of two, so that a bucket's slot is a mask, not a division.
  constexpr std::int64_t kMostSlots = 1 << 14;
  std::int64_t slots = static_cast<std::int64_t>(span);
  if (const std::int64_t all = bucket_of(most) - bucket_of(least) + slots; all <= kMostSlots) {
    slots = all;
  } else {
    std::sort(keyed.begin(), keyed.end(),
              [](const Keyed& a, const Keyed& b) { return a.key != b.key ? a.key < b.key : a.k < b.k; });
  }
  slots = static_cast<std::int64_t>(std::bit_ceil(static_cast<std::uint64_t>(slots)));
  const std::int64_t mask = slots - 1;
  // A bucket's items and how many of them are live: a push is then a store, which no inlining
  // decision can move out of the loop (a std::vector's push_back was, once propagate() had a
  // focused twin, and a field took a fifth longer).
  struct Bucket {
    std::vector<Item> items;
    std::size_t n = 0;
    [[gnu::always_inline]] void push(Item item) {
      if (n == items.size()) [[unlikely]] grow();
      items[n++] = item;
    }
    [[gnu::noinline]] void grow() { items.resize(std::max<std::size_t>(16, 2 * n)); }
  };
  thread_local std::vector<Bucket> buckets;
  if (buckets.size() < static_cast<std::size_t>(slots)) buckets.resize(static_cast<std::size_t>(slots));
  thread_local std::vector<std::uint32_t> beyond;  // taken at or above the bound
  beyond.clear();
  std::size_t next = 0, live = 0;
  std::int64_t at = bucket_of(least);
  for (;;) {
    // Past the bound (a bucket's keys may lie a rounding below its index): nothing more to take.
    if (focused && !find_bound && static_cast<double>(at - 1) >= bound_ * inv_width) break;
    // The sources within reach of the buckets join them.
    for (; next < keyed.size() && bucket_of(keyed[next].key) < at + slots; ++next) {
      buckets[static_cast<std::size_t>(bucket_of(keyed[next].key) & mask)].push({keyed[next].value, keyed[next].k});
      ++live;
    }
    if (live == 0) {
      if (next == keyed.size()) break;
      at = bucket_of(keyed[next].key);
      continue;
    }
    Bucket& bucket = buckets[static_cast<std::size_t>(at & mask)];
    bool focus_taken = false;
    for (std::size_t i = 0; i < bucket.n; ++i) {
      const auto [v, k] = bucket.items[i];
      if (v > value_[k]) continue;
      const auto x = static_cast<std::int32_t>(k % w), y = static_cast<std::int32_t>(k / w);
      if (focused && v + heuristic(x, y) >= bound_) {
        beyond.push_back(k);
        continue;
      }
      relax_from(k, x, y, [&](double lowered, std::uint32_t nk, std::int32_t nx,
                              std::int32_t ny) __attribute__((always_inline)) {
        // Below the bucket taken only by a float's rounding, in a field whose values lie beyond
        // most_focused_value(): taken in this one, and solve() takes the whole box after.
        const std::int64_t b = std::max(bucket_of(key_of(lowered, nx, ny)), at);
        assert(b < at + slots);
        buckets[static_cast<std::size_t>(b & mask)].push({lowered, nk});
        ++live;
      });
      focus_taken = focus_taken || (focused && find_bound && k == focus_k);
    }
    live -= bucket.n;
    bucket.n = 0;
    if (focus_taken) {
      // Every key taken so far lies below the bucket after this one.
      bound_ = std::max(value_[focus_k] + focus_, static_cast<double>(at + 2) / inv_width);
      find_bound = false;
    }
    ++at;
  }
  // What the bound left: the queued cells (and the sources not yet joined) hold no value.
  if (live > 0) {
    for (std::int64_t s = 0; s < slots; ++s) {
      Bucket& bucket = buckets[static_cast<std::size_t>(s)];
      for (std::size_t i = 0; i < bucket.n; ++i) leave(bucket.items[i].second);
      bucket.n = 0;
    }
  }
  for (; next < keyed.size(); ++next) leave(keyed[next].k);
  for (std::uint32_t k : beyond) leave(k);
}

template <class F>
void GoalField::for_each_step_into(std::uint32_t k, F&& f) const {
  const std::int32_t x = static_cast<std::int32_t>(k % static_cast<std::uint32_t>(w_));
  const std::int32_t y = static_cast<std::int32_t>(k / static_cast<std::uint32_t>(w_));
  bool stop = false;
  if (x == 0 || y == 0 || x == w_ - 1 || y == h_ - 1) {
    for_each_neighbour(x, y, w_, h_, -1, [&](int d, std::int32_t ux, std::int32_t uy, std::uint32_t uk) {
      if (!stop && std::isfinite(value_[uk])) stop = f(uk, step_value(ux, uy, d));
    });
    return;
  }
  // Inside the rim: step_value()'s arithmetic, with k's cost loaded once (a step into a cell
  // that may not be entered gives nothing) and no bounds to test.
  const double c = cost_at(k);
  if (c == kInfinity) return;
  const auto w = static_cast<std::int32_t>(w_);
  const double straight = 1.0 * map_->resolution(), diagonal = std::numbers::sqrt2 * map_->resolution();
  for (int d = 0; d < 8 && !stop; ++d) {
    const auto uk = static_cast<std::uint32_t>(static_cast<std::int32_t>(k) - kDy[d] * w - kDx[d]);
    if (!std::isfinite(value_[uk])) continue;
    if (d >= 4 && rule_ != FieldRule::Solid &&
        (cost_at(static_cast<std::size_t>(static_cast<std::int32_t>(k) - kDy[d] * w)) == kInfinity ||
         cost_at(static_cast<std::size_t>(static_cast<std::int32_t>(k) - kDx[d])) == kInfinity)) {
      continue;
    }
    stop = f(uk, stored(value_[uk] + (d >= 4 ? diagonal : straight) * c));
  }
}

double GoalField::best_from_neighbours(std::int32_t x, std::int32_t y) const {
  double best = seed(x, y);
  for_each_step_into(static_cast<std::uint32_t>(y * w_ + x), [&](std::uint32_t, double v) {
    best = std::min(best, v);
    return false;
  });
  return best;
}

bool GoalField::update(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::size_t max_changes) {
  if (map_ == nullptr || &map != map_ || w_ == 0) return false;
  thread_local std::vector<std::uint8_t> fresh;
  thread_local std::vector<std::uint32_t> changed;
  changed_cells(map, vos, fresh, changed);
  if (changed.size() > max_changes) return false;
  note_read(map, vos);
  if (changed.empty()) return true;
  // Dynamic Dijkstra (Ramalingam and Reps 1996, as LPA* and D* Lite repair a field): the cells
  // whose value no neighbour supports any more under the new costs lose it, with everything
  // that hung on them; they, and the cells whose cost fell, are then settled again from their
  // neighbours. The result is the field compute() would give on the new map.
  thread_local std::vector<std::uint32_t> check;
  // lost is all zeros between repairs, so a repair clears only the cells it marked, not the box.
  thread_local std::vector<std::uint8_t> lost;
  check.clear();
  if (lost.size() < value_.size()) lost.resize(value_.size(), 0);
  thread_local std::vector<std::uint32_t> cheaper;
  cheaper.clear();
  for (std::uint32_t k : changed) {
    const double before = cost(flags_[k]);
    flags_[k] = fresh[k];
    const double after = cost(flags_[k]);
    if (after > before) check.push_back(k);
    if (after < before) cheaper.push_back(k);
    // Its neighbours' diagonal steps round it may open or close.
    if (std::isfinite(after) != std::isfinite(before)) {
      const std::int32_t x = static_cast<std::int32_t>(k % static_cast<std::uint32_t>(w_));
      const std::int32_t y = static_cast<std::int32_t>(k / static_cast<std::uint32_t>(w_));
      for_each_neighbour(x, y, w_, h_, +1, [&](int, std::int32_t, std::int32_t, std::uint32_t nk) {
        (std::isfinite(after) ? cheaper : check).push_back(nk);
      });
    }
  }
  load_costs();
  thread_local std::vector<std::uint32_t> lost_cells;
  lost_cells.clear();
  while (!check.empty()) {
    const std::uint32_t k = check.back();
    check.pop_back();
    if (lost[k] || !std::isfinite(value_[k])) continue;
    const std::int32_t x = static_cast<std::int32_t>(k % static_cast<std::uint32_t>(w_));
    const std::int32_t y = static_cast<std::int32_t>(k / static_cast<std::uint32_t>(w_));
    // Supported: its value is its seed, or a neighbour still holding its value steps into it
    // for exactly that value.
    bool supported = seed(x, y) == value_[k];
    if (!supported) {
      for_each_step_into(k, [&](std::uint32_t uk, double v) {
        supported = !lost[uk] && v == value_[k];
        return supported;
      });
    }
    if (supported) continue;
    lost[k] = 1;
    lost_cells.push_back(k);
    // Each lost cell costs a look at its in-steps twice and its out-steps once: past a
    // share of the box, Dijkstra over the whole box anew costs less, for the same values (the
    // field is the one solution of its equations, whatever the order it is found in).
    if (lost_cells.size() > value_.size() / kLossForNewField) {
      for (std::uint32_t j : lost_cells) lost[j] = 0;
      solve();
      return true;
    }
    for_each_neighbour(x, y, w_, h_, +1, [&](int, std::int32_t, std::int32_t, std::uint32_t nk) {
      if (!lost[nk] && std::isfinite(value_[nk])) check.push_back(nk);
    });
  }
  for (std::uint32_t k : lost_cells) {
    value_[k] = kInfinity;
    lost[k] = 0;
  }
  thread_local std::vector<Item> settled;
  settled.clear();
  auto settle = [&](std::uint32_t k) {
    const std::int32_t x = static_cast<std::int32_t>(k % static_cast<std::uint32_t>(w_));
    const std::int32_t y = static_cast<std::int32_t>(k / static_cast<std::uint32_t>(w_));
    const double best = best_from_neighbours(x, y);
    if (best < value_[k]) {
      value_[k] = static_cast<float>(best);  // exact: every step and seed is stored()
      settled.push_back({best, k});
    }
  };
  for (std::uint32_t k : lost_cells) settle(k);
  for (std::uint32_t k : cheaper) settle(k);
  propagate(settled, false);
  return true;
}

std::size_t GoalField::memory_bytes() const {
  std::size_t rim = 0;
  for (const std::vector<double>& e : rim_extra_) rim += e.capacity() * sizeof(double);
  return value_.capacity() * sizeof(float) + flags_.capacity() + rim + read_vos_.capacity() * sizeof(VirtualObstacle);
}

bool GoalField::near_cut(Vec2 p) const {
  if (map_ == nullptr) return false;
  const auto [ix, iy] = map_->cell_of(p);
  const std::int32_t kNear = max_side_ / 4;
  return (cut_[0] && ix - x0_ < kNear) || (cut_[1] && iy - y0_ < kNear) || (cut_[2] && x0_ + w_ - 1 - ix < kNear) ||
         (cut_[3] && y0_ + h_ - 1 - iy < kNear);
}

bool GoalField::locate(Vec2 p, std::int32_t& ix, std::int32_t& iy, Vec2& c) const {
  if (map_ == nullptr) return false;
  std::tie(ix, iy) = map_->cell_of(p);
  c = map_->center(ix, iy);
  const double half = 0.5 * map_->resolution() + 1e-9;
  return std::abs(p.x - c.x) <= half && std::abs(p.y - c.y) <= half && ix >= x0_ && iy >= y0_ && ix < x0_ + w_ &&
         iy < y0_ + h_;
}

bool GoalField::covers(Vec2 p) const {
  std::int32_t ix = 0, iy = 0;
  Vec2 c;
  return locate(p, ix, iy, c);
}

std::vector<Vec2> GoalField::descent(Vec2 p, std::size_t max_cells) const {
  std::vector<Vec2> out;
  std::int32_t x = 0, y = 0;
  double v = kInfinity;
  if (!descent_start(p, x, y, v)) return out;
  while (out.size() < max_cells && step_down(x, y, v)) out.push_back(map_->center(x, y));
  return out;
}

bool GoalField::descent_start(Vec2 p, std::int32_t& x, std::int32_t& y, double& v) const {
  Vec2 c;
  if (!locate(p, x, y, c)) return false;
  v = cell_value(x, y);
  return true;
}

bool GoalField::step_down(std::int32_t& x, std::int32_t& y, double& v) const {
  if (!(std::isfinite(v) && v > 0.0)) return false;
  std::int32_t bx = x, by = y;
  double best = v;
  // Box cell (cx, cy), index k, at (dx, dy) from (x, y). A cell without a value in a focused
  // field lies at or above the bound, so its value is at least the bound less its heuristic:
  // when that is no lower than the best so far, it is no step down, and nothing need be
  // computed to know it (the neighbours of a way down through ground that costs 1e5 a metre).
  auto consider = [&](std::int32_t cx, std::int32_t cy, std::size_t k, int dx, int dy) {
    double n = value_[k];
    if (n == kInfinity && partial_ && bound_ - heuristic(cx, cy) < best) n = read_beyond(k);
    if (n < best) {
      best = n;
      bx = x + dx;
      by = y + dy;
    }
  };
  // Inside the box's rim, the nine cells without bounds tests; at the rim only those in the box.
  // The same values in the same order either way.
  const std::int32_t cx = x - x0_, cy = y - y0_;
  const bool inside = cx > 0 && cy > 0 && cx < w_ - 1 && cy < h_ - 1;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const std::int32_t nx = cx + dx, ny = cy + dy;
      if (!inside && (nx < 0 || ny < 0 || nx >= w_ || ny >= h_)) continue;
      consider(nx, ny, static_cast<std::size_t>(ny * w_ + nx), dx, dy);
    }
  }
  if (bx == x && by == y) return false;
  x = bx;
  y = by;
  v = best;
  return true;
}

double GoalField::cell_value(std::int32_t ix, std::int32_t iy) const {
  if (ix < x0_ || iy < y0_ || ix >= x0_ + w_ || iy >= y0_ + h_) return kInfinity;
  return read(static_cast<std::size_t>((iy - y0_) * w_ + (ix - x0_)));
}

double GoalField::read_beyond(std::size_t k) const {
  // A cell the rule lets the field enter, without a value in a focused field: it may lie beyond
  // the focus only. Most such reads lie just beyond it (the robot has moved off the way the
  // bound was found on, or a repair raised the robot's value): the focus is doubled and the box
  // solved again. Only when that still leaves the cell out, or the field has been widened
  // kMostWidenings times already, is every value computed. Below any bound the values are the
  // whole box's, so each gives the same reads. (A cell the rule forbids has none in the whole
  // box either, but for the goal's, which always has its value.)
  if ((flags_[k] & forbidden_flags(rule_)) == 0) {
    if (widenings_ < kMostWidenings) {
      ++widenings_;
      refocus(2.0 * focus_);
    }
    if (value_[k] == kInfinity) refocus(kInfinity);
  }
  return value_[k];
}

void GoalField::refocus(double focus) const {
  if (!partial_) return;
  focus_ = focus;  // and so for the field's repairs too
  load_costs();
  solve();
}

std::size_t GoalField::valued_cells() const {
  return static_cast<std::size_t>(std::count_if(value_.begin(), value_.end(), [](float v) { return std::isfinite(v); }));
}

double GoalField::at(Vec2 p) const {
  std::int32_t ix = 0, iy = 0;
  Vec2 c;
  if (!locate(p, ix, iy, c)) return kInfinity;
  return read(static_cast<std::size_t>((iy - y0_) * w_ + (ix - x0_))) + distance(p, c);
}

}  // namespace forage
