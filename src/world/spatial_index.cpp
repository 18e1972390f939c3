#include "forage/world/spatial_index.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>

#include "huge_pages.hpp"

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

GridIndex::GridIndex(std::span<const Aabb> boxes, double cell_size, int max_cells_per_item,
                     std::span<const std::uint32_t> labels) {
  assign(boxes, cell_size, max_cells_per_item, labels);
}

void GridIndex::assign(std::span<const Aabb> boxes, double cell_size, int max_cells_per_item,
                       std::span<const std::uint32_t> labels) {
  assert(cell_size > 0.0 && "GridIndex cell_size must be > 0");
  assert(boxes.size() < std::numeric_limits<std::uint32_t>::max());
  assert((labels.empty() || labels.size() == boxes.size()) && "GridIndex: one label per box");
  assert(std::adjacent_find(labels.begin(), labels.end(), std::greater_equal<>()) == labels.end() &&
         "GridIndex labels must increase");
  size_ = boxes.size();
  cell_size_ = cell_size > 0.0 ? cell_size : 1.0;
  origin_ = {};
  nx_ = 0;
  ny_ = 0;
  cell_start_.clear();
  entries_.clear();
  overflow_.clear();
  // Item i is reported as label(i). Only the overflow list keeps boxes and labels of its own:
  // binned items carry theirs in their entries.
  auto label = [&](std::uint32_t i) { return labels.empty() ? i : labels[i]; };
  auto to_overflow = [&](std::uint32_t i) { overflow_.push_back({boxes[i], label(i)}); };

  constexpr double kInf = std::numeric_limits<double>::infinity();
  Aabb extent{{kInf, kInf}, {-kInf, -kInf}};
  bool any = false;
  for (const Aabb& b : boxes) {
    if (!is_finite(b)) continue;
    extent.min = {std::min(extent.min.x, b.min.x), std::min(extent.min.y, b.min.y)};
    extent.max = {std::max(extent.max.x, b.max.x), std::max(extent.max.y, b.max.y)};
    any = true;
  }
  if (!any) {
    // Nothing to bin; non-finite boxes (if any) go to the overflow list, where overlaps()
    // decides about them like about any other.
    for (std::uint32_t i = 0; i < boxes.size(); ++i) to_overflow(i);
    return;
  }
  origin_ = extent.min;

  // Keep the cell array proportional to the number of items: a few obstacles scattered
  // over a huge area with a small cell would otherwise ask for billions of empty cells.
  // The cell then grows; cell_size() reports the one in use.
  const double max_cells = std::max(1024.0, 4.0 * static_cast<double>(boxes.size()));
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
  // The cells an item is binned in; false when it goes to the overflow list instead.
  auto range_of = [&](const Aabb& b, CellRange& r) {
    if (!is_finite(b)) return false;
    r = {clamp_cell(raw_cell(b.min.x, origin_.x, cell_size_), nx_),
         clamp_cell(raw_cell(b.max.x, origin_.x, cell_size_), nx_),
         clamp_cell(raw_cell(b.min.y, origin_.y, cell_size_), ny_),
         clamp_cell(raw_cell(b.max.y, origin_.y, cell_size_), ny_)};
    return (r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1) <= max_cells_per_item;
  };

  // Counting sort into CSR: cell_start_[c] counts cell c's entries, the running sum makes it
  // the end of c's, and filling from the last item down makes it the start of c's, with each
  // cell's list in item order. (Rebuilt in place, the arrays keep their memory.)
  const std::size_t cells = static_cast<std::size_t>(nx_ * ny_);
  detail::reserve_huge(cell_start_, cells + 1);
  cell_start_.assign(cells + 1, 0);
  CellRange r{};
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    if (!range_of(boxes[i], r)) {
      to_overflow(i);
      continue;
    }
    for (std::int64_t cy = r.y0; cy <= r.y1; ++cy)
      for (std::int64_t cx = r.x0; cx <= r.x1; ++cx) ++cell_start_[cell_key(cx, cy)];
  }
  for (std::size_t c = 1; c < cells; ++c) {
    assert(cell_start_[c] <= std::numeric_limits<std::uint32_t>::max() - cell_start_[c - 1]);
    cell_start_[c] += cell_start_[c - 1];
  }
  const std::uint32_t total = cell_start_[cells - 1];
  cell_start_[cells] = total;
  detail::reserve_huge(entries_, total);
  entries_.resize(total);
  for (std::uint32_t i = static_cast<std::uint32_t>(boxes.size()); i-- > 0;) {
    const Aabb& b = boxes[i];
    if (!range_of(b, r)) continue;
    // The box again in each of its cells, by coordinate: a query reads its cells' entries
    // contiguously instead of through an index array into the boxes (issue 14: that load was a
    // third of the query's time at 5,000 discs).
    for (std::int64_t cy = r.y0; cy <= r.y1; ++cy) {
      for (std::int64_t cx = r.x0; cx <= r.x1; ++cx) {
        const auto first = static_cast<std::uint8_t>((cx == r.x0 ? 1 : 0) | (cy == r.y0 ? 2 : 0));
        entries_[--cell_start_[cell_key(cx, cy)]] = {b.min.x, b.min.y, b.max.x, b.max.y, label(i), first};
      }
    }
  }
}

bool GridIndex::cell_range(const Aabb& q, std::int64_t& x0, std::int64_t& x1, std::int64_t& y0,
                           std::int64_t& y1) const {
  if (nx_ == 0) return false;
  const double rx0 = raw_cell(q.min.x, origin_.x, cell_size_);
  const double rx1 = raw_cell(q.max.x, origin_.x, cell_size_);
  const double ry0 = raw_cell(q.min.y, origin_.y, cell_size_);
  const double ry1 = raw_cell(q.max.y, origin_.y, cell_size_);
  if (!(rx1 >= 0.0 && ry1 >= 0.0 && rx0 <= static_cast<double>(nx_ - 1) && ry0 <= static_cast<double>(ny_ - 1)))
    return false;
  x0 = clamp_cell(rx0, nx_);
  x1 = clamp_cell(rx1, nx_);
  y0 = clamp_cell(ry0, ny_);
  y1 = clamp_cell(ry1, ny_);
  return true;
}

// Both queries visit the cells of their box and report an item from one cell only: the cell
// of the lower-left corner of the item's overlap with the box (see the header). That corner
// is (max(item.min.x, q.min.x), max(item.min.y, q.min.y)), and finding a cell is monotonic, so
// its cell is (max(item's first column, x0), max(item's first row, y0)): in cell (cx, cy), with
// cx >= x0 and the item binned there, the first of those holds if cx is the item's first
// column or cx == x0, and likewise for rows. `need` holds the bits that the entry's
// `first` must have: none in the box's first column and row.
template <class Keep>
void GridIndex::visit_cells(const Aabb& q, std::vector<std::uint32_t>& out, Keep&& keep) const {
  std::int64_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  if (!cell_range(q, x0, x1, y0, y1)) return;
  // A query far from the last one finds its cells in no cache: first the rows' bounds, each an
  // independent load, and a prefetch of each row's first entries as soon as its bounds are
  // known, so that the rows' misses overlap instead of coming one after another. (A sensing
  // query has a handful of rows of a few entries; a huge one reads its entries in order anyway.
  // More than the first line a row measured slower where the entries were in cache.)
  constexpr std::size_t kPrefetchRows = 64;
  std::size_t prefetched = 0;
  std::size_t room = 0;
  for (std::int64_t cy = y0; cy <= y1; ++cy) {
    const std::uint32_t first = cell_start_[cell_key(x0, cy)];
    const std::uint32_t last = cell_start_[cell_key(x1, cy) + 1];
    room += last - first;
    if (first < last && prefetched++ < kPrefetchRows) __builtin_prefetch(entries_.data() + first);
  }
  // Room for every entry met, so that each is written without a branch and kept or not by
  // the count alone.
  std::size_t n = out.size();
  out.resize(n + room);
  for (std::int64_t cy = y0; cy <= y1; ++cy) {
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      const std::int64_t c = cell_key(cx, cy);
      const unsigned need = (cx != x0 ? 1u : 0u) | (cy != y0 ? 2u : 0u);
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const Entry& e = entries_[k];
        out[n] = e.label;
        n += static_cast<std::size_t>(keep(e) & ((e.first & need) == need));
      }
    }
  }
  out.resize(n);
}

void GridIndex::query(const Aabb& q, std::vector<std::uint32_t>& out) const {
  out.clear();
  // An inverted box (or a NaN) is empty; overlaps() alone would not say so.
  if (!(q.min.x <= q.max.x && q.min.y <= q.max.y)) return;
  // overlaps(box, q), from the cell-ordered arrays.
  visit_cells(q, out, [&](const Entry& e) {
    return (e.lo_x <= q.max.x) & (q.min.x <= e.hi_x) & (e.lo_y <= q.max.y) & (q.min.y <= e.hi_y);
  });
  for (const Overflow& o : overflow_)
    if (overlaps(o.box, q)) out.push_back(o.label);
  // One cell's items are in item order already: most small queries need no sort.
  if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
}

namespace {

// The squared distance from p to the box [lo, hi], as World's sensing has always taken it.
double box_distance2(Vec2 p, double lo_x, double lo_y, double hi_x, double hi_y) {
  const double dx = std::max({lo_x - p.x, 0.0, p.x - hi_x});
  const double dy = std::max({lo_y - p.y, 0.0, p.y - hi_y});
  return dx * dx + dy * dy;
}

}  // namespace

void GridIndex::query_disc(Vec2 p, double r, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (!(r >= 0.0) || !is_finite(p)) return;
  const double r2 = r * r;
  // An item within r of p lies in a cell of the square round the disc, so every such item is
  // met; one that is met but lies beyond r is dropped by the distance alone.
  visit_cells({{p.x - r, p.y - r}, {p.x + r, p.y + r}}, out,
              [&](const Entry& e) { return box_distance2(p, e.lo_x, e.lo_y, e.hi_x, e.hi_y) <= r2; });
  for (const Overflow& o : overflow_) {
    const Aabb& b = o.box;
    if (box_distance2(p, b.min.x, b.min.y, b.max.x, b.max.y) <= r2) out.push_back(o.label);
  }
  if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
}

}  // namespace forage
