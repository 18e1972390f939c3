#pragma once
// A uniform grid over axis-aligned boxes. Each item is binned in every cell its box touches,
// so a query visits only the cells its own box touches: its cost depends on how many items
// are near, not on how many the grid holds. Items whose box spans more than max_cells_per_item
// cells go to an overflow list that every query visits, which keeps a few huge walls from
// flooding the grid. Queries are const and thread-safe: an item that lies in several cells is
// reported only from the cell holding the lower-left corner of its overlap with the query.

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
  GridIndex(std::span<const Aabb> boxes, double cell_size, int max_cells_per_item = 64);

  /// Appends to out the index of every item whose box overlaps query, each once, in
  /// increasing order. out is cleared first. An inverted query (min > max) is empty.
  void query(const Aabb& query, std::vector<std::uint32_t>& out) const;

  /// Walks the ray o + s u (u a unit vector), s in [0, length], through the grid (Amanatides &
  /// Woo, "A Fast Voxel Traversal Algorithm", 1987): visit(i) for every overflow item, then for
  /// the items of each cell the ray crosses, cell by cell along it. visit returns how far a hit
  /// may still matter (the nearest hit so far, or length); the walk ends at the first cell that
  /// begins beyond it. An item binned in several cells may be visited more than once. The cost
  /// is the cells crossed up to the nearest hit and their items, not the items of the grid.
  template <class Visit>
  void walk_ray(Vec2 o, Vec2 u, double length, Visit&& visit) const;

  std::size_t size() const { return boxes_.size(); }
  double cell_size() const { return cell_size_; }

 private:
  std::int64_t cell_key(std::int64_t cx, std::int64_t cy) const;

  std::vector<Aabb> boxes_;
  double cell_size_ = 1.0;
  Vec2 origin_;
  std::int64_t nx_ = 0;
  std::int64_t ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR layout: items of cell c are
  std::vector<std::uint32_t> cell_items_;  // cell_items_[cell_start_[c] .. cell_start_[c+1])
  // The binned boxes by coordinate, in cell_items_'s order (structure of arrays).
  std::vector<double> cell_lo_x_, cell_lo_y_, cell_hi_x_, cell_hi_y_;
  std::vector<std::uint8_t> cell_single_;  // 1: the entry's item is binned in one cell only
  std::vector<std::uint32_t> overflow_;
};

template <class Visit>
void GridIndex::walk_ray(Vec2 o, Vec2 u, double length, Visit&& visit) const {
  for (const std::uint32_t i : overflow_) length = std::min(length, visit(i));
  if (nx_ == 0) return;
  // Only the part within the grid's box can meet an item.
  double t0 = 0.0;
  double t1 = length;
  const Vec2 far{origin_.x + static_cast<double>(nx_) * cell_size_, origin_.y + static_cast<double>(ny_) * cell_size_};
  if (!clip_to_box(o, u, origin_, far, t0, t1)) return;
  // Items are binned by their boxes, so an item the ray meets at s lies in the cell the ray
  // crosses at s: once a cell begins beyond the nearest hit, no later one can hold a nearer.
  walk_grid_cells(origin_, cell_size_, nx_, ny_, o, u, t0, t1, [&](std::int64_t cx, std::int64_t cy, double exit) {
    const std::int64_t c = cy * nx_ + cx;
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) length = std::min(length, visit(cell_items_[k]));
    return exit <= length;
  });
}

}  // namespace forage
