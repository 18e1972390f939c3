#pragma once
// The swarm's map as one layer of flags (issue 14.4): when every robot knows everything the swarm
// maps (sharing on, no range, no latency), the board ORs every shared map cell into one layer,
// and each robot reads it beside its own map instead of copying it. The swarm's knowledge is then
// held once, not once per robot, and taking it in costs nothing per cell.
//
// Flags by cell index on the arena's grid (MapCell's ix, iy; planning/memory_map.hpp gives the
// geometry), in 32 x 32 tiles made on first write. Each tile carries stamps of its last change,
// so that a robot finds in a few lookups whether the ground its field relies on has changed.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "forage/sensing/observation.hpp"

namespace forage {

class MapLayer {
 public:
  static constexpr std::int32_t kTile = 32;
  static constexpr std::uint8_t kSeenFlag = 16;  // planning/memory_map.hpp's kMapSeen

  struct Tile {
    std::vector<std::uint8_t> cells = std::vector<std::uint8_t>(kTile * kTile, 0);
    std::uint64_t blocking_stamp = 0;  ///< stamp() when a flag other than seen was last added
    std::uint64_t seen_stamp = 0;      ///< stamp() when a cell was last newly seen
    /// The OR of the flags of each 8 x 8 block of cells, row by row: what a coarse view of the
    /// map reads instead of the cells (planning/memory_map.hpp, MemoryMap::block_flags).
    std::array<std::uint8_t, 16> blocks{};
  };

  /// ORs the cell's flags in; true when that added a flag.
  bool add(const MapCell& c) {
    if (c.ix < 0 || c.iy < 0 || c.flags == 0) return false;
    Tile& tile = tiles_[key(c.ix / kTile, c.iy / kTile)];
    std::uint8_t& cell = tile.cells[static_cast<std::size_t>((c.iy % kTile) * kTile + c.ix % kTile)];
    const auto added = static_cast<std::uint8_t>(c.flags & ~cell);
    if (added == 0) return false;
    cell |= added;
    tile.blocks[static_cast<std::size_t>((c.iy % kTile) / 8 * 4 + (c.ix % kTile) / 8)] |= added;
    ++stamp_;
    min_x_ = std::min(min_x_, c.ix);
    min_y_ = std::min(min_y_, c.iy);
    max_x_ = std::max(max_x_, c.ix);
    max_y_ = std::max(max_y_, c.iy);
    if (added & ~kSeenFlag) tile.blocking_stamp = stamp_;
    else tile.seen_stamp = stamp_;
    return true;
  }

  std::uint8_t flags(std::int32_t ix, std::int32_t iy) const {
    const Tile* t = tile(ix / kTile, iy / kTile);
    return t == nullptr ? 0 : t->cells[static_cast<std::size_t>((iy % kTile) * kTile + ix % kTile)];
  }
  /// The tile (tx, ty), or none when nothing was mapped in it. tx, ty >= 0.
  const Tile* tile(std::int32_t tx, std::int32_t ty) const {
    const auto it = tiles_.find(key(tx, ty));
    return it == tiles_.end() ? nullptr : &it->second;
  }
  /// f(tx, ty, tile) for every tile, in no particular order.
  template <class F>
  void for_each_tile(F&& f) const {
    for (const auto& [k, t] : tiles_) {
      f(static_cast<std::int32_t>(k >> 32), static_cast<std::int32_t>(static_cast<std::uint32_t>(k & 0xffffffff)), t);
    }
  }
  /// The box of cells that have any flag (min > max when none).
  std::int32_t min_x() const { return min_x_; }
  std::int32_t min_y() const { return min_y_; }
  std::int32_t max_x() const { return max_x_; }
  std::int32_t max_y() const { return max_y_; }
  /// Grows with every flag added: a layer whose stamp has not moved has not changed.
  std::uint64_t stamp() const { return stamp_; }
  std::size_t memory_bytes() const {
    constexpr std::size_t kNode = 2 * sizeof(void*) + sizeof(std::int64_t);
    return tiles_.size() * (sizeof(Tile) + kNode + kTile * kTile) + tiles_.bucket_count() * sizeof(void*);
  }

 private:
  static std::int64_t key(std::int32_t tx, std::int32_t ty) {
    return (static_cast<std::int64_t>(tx) << 32) | static_cast<std::uint32_t>(ty);
  }
  std::unordered_map<std::int64_t, Tile> tiles_;
  std::uint64_t stamp_ = 0;
  std::int32_t min_x_ = std::numeric_limits<std::int32_t>::max(), min_y_ = std::numeric_limits<std::int32_t>::max();
  std::int32_t max_x_ = std::numeric_limits<std::int32_t>::min(), max_y_ = std::numeric_limits<std::int32_t>::min();
};

}  // namespace forage
