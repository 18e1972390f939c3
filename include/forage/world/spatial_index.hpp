#pragma once
// A uniform grid over axis-aligned boxes. Each item is binned in every cell its box touches,
// so a query visits only the cells its own box touches: its cost depends on how many items
// are near, not on how many the grid holds. Items whose box spans more than max_cells_per_item
// cells go to an overflow list that every query visits, which keeps a few huge walls from
// flooding the grid. Queries are const and thread-safe: an item that lies in several cells is
// reported only from the cell holding the lower-left corner of its overlap with the query.

#include <cstdint>
#include <span>
#include <vector>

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

}  // namespace forage
