#pragma once
// A uniform grid over axis-aligned boxes. Each item is binned in every cell its box touches,
// so a query visits only the cells its own box touches: its cost depends on how many items
// are near, not on how many the grid holds. Items whose box spans more than max_cells_per_item
// cells go to an overflow list that every query visits, which keeps a few huge walls from
// flooding the grid. Queries are const and thread-safe: an item that lies in several cells is
// reported only from the cell holding the lower-left corner of its overlap with the query.
// Each binned entry carries whether its cell is the item's first column and first row, so that
// test is two integer compares, not a division: the corner's cell is the later of the item's
// first cell and the query's, because finding a cell is monotonic in the coordinate.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "forage/geometry/grid_walk.hpp"
#include "forage/geometry/shapes.hpp"

namespace forage {

class GridIndex {
 public:
  GridIndex() = default;
  /// Builds the index; cell_size [m] > 0. Item i is boxes[i]. If the boxes are so spread out
  /// that the grid would need more than max(1024, 4 * boxes.size()) cells, the cell grows
  /// until it does not; cell_size() reports the one in use.
  /// Queries report item i as labels[i] (labels strictly increasing, one per box), or as i
  /// when labels is empty.
  GridIndex(std::span<const Aabb> boxes, double cell_size, int max_cells_per_item = 64,
            std::span<const std::uint32_t> labels = {});
  /// Rebuilds the index in place, as the constructor would build it, keeping its arrays'
  /// memory: for an index rebuilt every tick (the robots').
  void assign(std::span<const Aabb> boxes, double cell_size, int max_cells_per_item = 64,
              std::span<const std::uint32_t> labels = {});

  /// Appends to out the label of every item whose box overlaps query, each once, in
  /// increasing order. out is cleared first. An inverted query (min > max) is empty.
  void query(const Aabb& query, std::vector<std::uint32_t>& out) const;
  /// Appends to out the label of every item whose box comes within r of p (the box's point
  /// nearest p, at distance <= r), each once, in increasing order: query() of the square
  /// round the disc, less the corners' items, in one pass over the cells. out is cleared
  /// first. A NaN p or r, or r < 0, is empty.
  void query_disc(Vec2 p, double r, std::vector<std::uint32_t>& out) const;

  /// Walks the ray o + s u (u a unit vector), s in [0, length], through the grid (Amanatides &
  /// Woo, "A Fast Voxel Traversal Algorithm", 1987): visit(label) for every overflow item, then
  /// for the items of each cell the ray crosses, cell by cell along it. visit returns how far a
  /// hit may still matter (the nearest hit so far, or length); the walk ends at the first cell
  /// that begins beyond it. An item binned in several cells may be visited more than once. The cost
  /// is the cells crossed up to the nearest hit and their items, not the items of the grid.
  template <class Visit>
  void walk_ray(Vec2 o, Vec2 u, double length, Visit&& visit) const;

  std::size_t size() const { return size_; }
  double cell_size() const { return cell_size_; }

 private:
  std::int64_t cell_key(std::int64_t cx, std::int64_t cy) const { return cy * nx_ + cx; }
  /// The cells [x0, x1] x [y0, y1] a query box visits; false when it misses the grid.
  bool cell_range(const Aabb& q, std::int64_t& x0, std::int64_t& x1, std::int64_t& y0, std::int64_t& y1) const;
  /// Appends to out, for each item binned in q's cells, its label once if keep(entry) holds.
  template <class Keep>
  void visit_cells(const Aabb& q, std::vector<std::uint32_t>& out, Keep&& keep) const;

  std::size_t size_ = 0;  // items, binned or not
  double cell_size_ = 1.0;
  Vec2 origin_;
  std::int64_t nx_ = 0;
  std::int64_t ny_ = 0;
  // One item binned in one cell: its box, its label, and whether that cell is its first
  // column (bit 0 of first) and first row (bit 1).
  struct Entry {
    double lo_x, lo_y, hi_x, hi_y;
    std::uint32_t label;
    std::uint8_t first;
  };
  std::vector<std::uint32_t> cell_start_;  // CSR layout: cell c's entries are
  std::vector<Entry> entries_;             // entries_[cell_start_[c] .. cell_start_[c+1])
  // An item too big (or not finite) to bin, visited by every query.
  struct Overflow {
    Aabb box;
    std::uint32_t label;
  };
  std::vector<Overflow> overflow_;
};

template <class Visit>
void GridIndex::walk_ray(Vec2 o, Vec2 u, double length, Visit&& visit) const {
  for (const Overflow& item : overflow_) length = std::min(length, visit(item.label));
  if (nx_ == 0) return;
  // Only the part within the grid's box can meet an item.
  double t0 = 0.0;
  double t1 = length;
  const Vec2 far{origin_.x + static_cast<double>(nx_) * cell_size_, origin_.y + static_cast<double>(ny_) * cell_size_};
  if (!clip_to_box(o, u, origin_, far, t0, t1)) return;
  // Items are binned by their boxes, so an item the ray meets at s lies in the cell the ray
  // crosses at s: once a cell begins beyond the nearest hit, no later one can hold a nearer.
  walk_grid_cells(origin_, cell_size_, nx_, ny_, o, u, t0, t1, [&](std::int64_t cx, std::int64_t cy, double exit) {
    const std::int64_t c = cell_key(cx, cy);
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) length = std::min(length, visit(entries_[k].label));
    return exit <= length;
  });
}

}  // namespace forage
