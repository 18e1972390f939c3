#include "forage/world/spatial_index.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace forage {

namespace {

bool is_finite(const Aabb& b) { return is_finite(b.min) && is_finite(b.max); }

// Raw cell coordinate of x, before clamping to the grid. Binning, the query range and the
// de-duplication test all go through this one function: floor((x - origin) / size) is
// monotonic in x under IEEE rounding, which is what makes "report from the cell holding the
// lower-left corner of the overlap" count every item exactly once.
double raw_cell(double x, double origin, double size) { return std::floor((x - origin) / size); }

std::int64_t clamp_cell(double raw, std::int64_t n) {
  if (raw <= 0.0) return 0;
  if (raw >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<std::int64_t>(raw);
}

}  // namespace

GridIndex::GridIndex(std::span<const Aabb> boxes, double cell_size, int max_cells_per_item)
    : boxes_(boxes.begin(), boxes.end()), cell_size_(cell_size) {
  assert(cell_size > 0.0 && "GridIndex cell_size must be > 0");
  assert(boxes.size() < std::numeric_limits<std::uint32_t>::max());
  if (!(cell_size_ > 0.0)) cell_size_ = 1.0;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  Aabb extent{{kInf, kInf}, {-kInf, -kInf}};
  bool any = false;
  for (const Aabb& b : boxes_) {
    if (!is_finite(b)) continue;
    extent.min = {std::min(extent.min.x, b.min.x), std::min(extent.min.y, b.min.y)};
    extent.max = {std::max(extent.max.x, b.max.x), std::max(extent.max.y, b.max.y)};
    any = true;
  }
  if (!any) {
    // Nothing to bin; non-finite boxes (if any) go to the overflow list, where overlaps()
    // decides about them like about any other.
    for (std::uint32_t i = 0; i < boxes_.size(); ++i) overflow_.push_back(i);
    return;
  }
  origin_ = extent.min;

  // Keep the cell array proportional to the number of items: a few obstacles scattered
  // over a huge area with a small cell would otherwise ask for billions of empty cells.
  // The cell then grows; cell_size() reports the one in use.
  const double max_cells = std::max(1024.0, 4.0 * static_cast<double>(boxes_.size()));
  const double wx = extent.max.x - origin_.x;
  const double wy = extent.max.y - origin_.y;
  cell_size_ = std::max({cell_size_, std::sqrt(wx * wy / max_cells), wx / max_cells,
                         wy / max_cells});
  for (;;) {
    const double rx = raw_cell(extent.max.x, origin_.x, cell_size_) + 1.0;
    const double ry = raw_cell(extent.max.y, origin_.y, cell_size_) + 1.0;
    if (rx * ry <= max_cells) {
      nx_ = static_cast<std::int64_t>(rx);
      ny_ = static_cast<std::int64_t>(ry);
      break;
    }
    cell_size_ *= 1.25;
  }

  struct CellRange {
    std::int64_t x0, x1, y0, y1;
  };
  auto range_of = [this](const Aabb& b) {
    return CellRange{clamp_cell(raw_cell(b.min.x, origin_.x, cell_size_), nx_),
                     clamp_cell(raw_cell(b.max.x, origin_.x, cell_size_), nx_),
                     clamp_cell(raw_cell(b.min.y, origin_.y, cell_size_), ny_),
                     clamp_cell(raw_cell(b.max.y, origin_.y, cell_size_), ny_)};
  };

  // Counting sort into CSR: count per cell, prefix-sum, fill. Filling in item order leaves
  // each cell's list sorted.
  const std::size_t cells = static_cast<std::size_t>(nx_ * ny_);
  cell_start_.assign(cells + 1, 0);
  std::vector<bool> binned(boxes_.size(), false);
  std::vector<std::uint8_t> single_cell(boxes_.size(), 0);  // 1: item i is binned in one cell only
  for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
    const Aabb& b = boxes_[i];
    if (!is_finite(b)) {
      overflow_.push_back(i);
      continue;
    }
    const CellRange r = range_of(b);
    const std::int64_t span = (r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1);
    if (span > max_cells_per_item) {
      overflow_.push_back(i);
      continue;
    }
    binned[i] = true;
    single_cell[i] = span == 1;
    for (std::int64_t cy = r.y0; cy <= r.y1; ++cy)
      for (std::int64_t cx = r.x0; cx <= r.x1; ++cx) ++cell_start_[cell_key(cx, cy) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) {
    assert(cell_start_[c + 1] <= std::numeric_limits<std::uint32_t>::max() - cell_start_[c]);
    cell_start_[c + 1] += cell_start_[c];
  }
  cell_items_.resize(cell_start_[cells]);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
    if (!binned[i]) continue;
    const CellRange r = range_of(boxes_[i]);
    for (std::int64_t cy = r.y0; cy <= r.y1; ++cy)
      for (std::int64_t cx = r.x0; cx <= r.x1; ++cx) cell_items_[fill[cell_key(cx, cy)]++] = i;
  }
  // The boxes again, in cell order and by coordinate: a query reads its cells' entries
  // contiguously instead of through the index array into boxes_ (issue 14: that load was a
  // third of the query's time at 5,000 discs).
  const std::size_t entries = cell_items_.size();
  cell_lo_x_.resize(entries);
  cell_lo_y_.resize(entries);
  cell_hi_x_.resize(entries);
  cell_hi_y_.resize(entries);
  cell_single_.resize(entries);
  for (std::size_t k = 0; k < entries; ++k) {
    const std::uint32_t i = cell_items_[k];
    cell_lo_x_[k] = boxes_[i].min.x;
    cell_lo_y_[k] = boxes_[i].min.y;
    cell_hi_x_[k] = boxes_[i].max.x;
    cell_hi_y_[k] = boxes_[i].max.y;
    cell_single_[k] = single_cell[i];
  }
}

std::int64_t GridIndex::cell_key(std::int64_t cx, std::int64_t cy) const { return cy * nx_ + cx; }

void GridIndex::query(const Aabb& q, std::vector<std::uint32_t>& out) const {
  out.clear();
  // An inverted box (or a NaN) is empty; overlaps() alone would not say so.
  if (!(q.min.x <= q.max.x && q.min.y <= q.max.y)) return;
  if (nx_ > 0) {
    const double rx0 = raw_cell(q.min.x, origin_.x, cell_size_);
    const double rx1 = raw_cell(q.max.x, origin_.x, cell_size_);
    const double ry0 = raw_cell(q.min.y, origin_.y, cell_size_);
    const double ry1 = raw_cell(q.max.y, origin_.y, cell_size_);
    const bool touches_grid = rx1 >= 0.0 && ry1 >= 0.0 && rx0 <= static_cast<double>(nx_ - 1) &&
                              ry0 <= static_cast<double>(ny_ - 1);
    if (touches_grid) {
      const std::int64_t x0 = clamp_cell(rx0, nx_), x1 = clamp_cell(rx1, nx_);
      const std::int64_t y0 = clamp_cell(ry0, ny_), y1 = clamp_cell(ry1, ny_);
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        for (std::int64_t cx = x0; cx <= x1; ++cx) {
          const std::int64_t c = cell_key(cx, cy);
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            // overlaps(box, q), from the cell-ordered arrays: the four tests in one branch, not
            // four a random layout would mispredict.
            const bool overlap = (cell_lo_x_[k] <= q.max.x) & (q.min.x <= cell_hi_x_[k]) &
                                 (cell_lo_y_[k] <= q.max.y) & (q.min.y <= cell_hi_y_[k]);
            if (!overlap) continue;
            const std::uint32_t i = cell_items_[k];
            // An item in one cell only is met once; no need for the test below (a hot path).
            if (cell_single_[k]) {
              out.push_back(i);
              continue;
            }
            // Report only from the cell of the overlap's lower-left corner (see header).
            const double lx = std::max(cell_lo_x_[k], q.min.x);
            const double ly = std::max(cell_lo_y_[k], q.min.y);
            if (clamp_cell(raw_cell(lx, origin_.x, cell_size_), nx_) == cx &&
                clamp_cell(raw_cell(ly, origin_.y, cell_size_), ny_) == cy) {
              out.push_back(i);
            }
          }
        }
      }
    }
  }
  for (const std::uint32_t i : overflow_)
    if (overlaps(boxes_[i], q)) out.push_back(i);
  // One cell's items are in item order already: most small queries need no sort.
  if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
}

}  // namespace forage
