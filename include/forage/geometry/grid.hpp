#pragma once
// An occupancy grid as an obstacle: every blocked cell is a solid square of side `resolution`,
// and the obstacle is their union. The grid is immutable once built and shared by every copy of
// the shape (a Scenario, its World, a run's figures), so the data sits behind a shared_ptr.
//
// Queries are exact and cost no more on a 16k x 16k grid than on a small one:
// - an exact Euclidean distance transform over the cell centres (Felzenszwalb & Huttenlocher,
//   "Distance Transforms of Sampled Functions", Theory of Computing 8, 2012: two passes of the
//   1-D lower envelope of parabolas, linear time) bounds how far the nearest blocked cell can be
//   from any point, so a query far from every wall, or beyond a sensing range, is one lookup;
// - per cell, how many rows down and up the nearest blocked cell of its own column lies. For a
//   query point in row r the nearest blocked square of column i is the nearest blocked cell at
//   or below r or at or above r, so the exact distance is a minimum over the columns within the
//   bound, O(distance / resolution) and never O(grid size).
// Departure from the usual feature transform: the nearest cell *centre* is not always the
// nearest *square*, so instead of correcting a feature we scan the columns within the bound,
// which is exact by construction.
//
// Coordinates: cell (i, j) is column i from the left and row j from the *bottom* (smallest y),
// covering [origin.x + i h, origin.x + (i+1) h] x [origin.y + j h, origin.y + (j+1) h]. Image
// formats whose first row is the top (map_server, MovingAI) flip the rows when they are read.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "forage/geometry/vec2.hpp"

namespace forage {

enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

/// Largest grid side and cell count accepted [cells]. A cell costs 9 bytes of tables, so the
/// largest grid takes about 600 MB.
inline constexpr std::int32_t kMaxGridSide = 16384;
inline constexpr std::int64_t kMaxGridCells = std::int64_t{1} << 26;

struct GridData {
  double resolution = 1.0;   ///< side of a cell [m], > 0
  std::int32_t width = 0;    ///< columns
  std::int32_t height = 0;   ///< rows
  bool unknown_occupied = true;      ///< whether Unknown cells are obstacles
  std::vector<CellState> state;      ///< row-major, row 0 at the bottom
  std::vector<std::uint8_t> blocked; ///< 1: an obstacle (Occupied, or Unknown when unknown_occupied)
  std::vector<std::uint16_t> down;   ///< rows from a cell to the nearest blocked one at or below it, kNoCell if none
  std::vector<std::uint16_t> up;     ///< the same upwards
  std::vector<float> edt;            ///< distance from a cell's centre to the nearest blocked centre [cells], inf if none
  std::int64_t blocked_count = 0;
  std::string source;  ///< where the cells were read from (a path, as the reader resolved it); "" if built in code

  static constexpr std::uint16_t kNoCell = 0xFFFF;

  std::size_t index(std::int32_t i, std::int32_t j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
  }
  bool is_blocked(std::int32_t i, std::int32_t j) const { return blocked[index(i, j)] != 0; }
};

/// The shape: shared cells at a place. A grid never moves.
struct Grid {
  std::shared_ptr<const GridData> data;
  Vec2 origin;  ///< lower-left corner of cell (0, 0) [m]

  Vec2 extent() const { return {data->width * data->resolution, data->height * data->resolution}; }
  /// Centre of cell (i, j) [m].
  Vec2 cell_center(std::int32_t i, std::int32_t j) const {
    return {origin.x + (i + 0.5) * data->resolution, origin.y + (j + 0.5) * data->resolution};
  }
};

/// Builds the tables of a grid. cells is row-major with row 0 at the bottom, width * height
/// long; 0 < width, height <= kMaxGridSide, width * height <= kMaxGridCells, resolution > 0
/// (asserted: readers check them and name the file). source: GridData::source.
std::shared_ptr<const GridData> make_grid_data(std::int32_t width, std::int32_t height, double resolution,
                                               std::vector<CellState> cells, bool unknown_occupied,
                                               std::string source = {});

/// Squared Euclidean distance transform of a row-major grid (Felzenszwalb & Huttenlocher 2012):
/// out[k] = min over blocked cells c of |cell k - c|^2 [cells^2], or +inf when none is blocked.
std::vector<double> squared_distance_transform(std::int32_t width, std::int32_t height,
                                               const std::vector<std::uint8_t>& blocked);

}  // namespace forage
