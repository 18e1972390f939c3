#pragma once
// Occupancy grids from files: the io side of geometry/grid.hpp. Two formats:
// - a ROS map_server YAML (image, resolution, origin, negate, occupied_thresh, free_thresh,
//   mode) with its image, binary or plain PGM (maxval up to 65535) or PNG (through cairo), read
//   as map_server reads it: a pixel's occupancy is p = (255 - v) / 255, or v / 255 with negate,
//   v the mean of its colour channels; p > occupied_thresh is occupied, p < free_thresh free,
//   anything between unknown; the image's first row is the top of the map and origin is the
//   pose of the lower-left pixel's corner;
// - a MovingAI .map (type octile, height, width, map, then the rows, top first): '.', 'G' and
//   'S' are passable, '@', 'O', 'T' and 'W' are not; cells of `resolution` m from `origin`.
// Every rejection is one ScenarioError naming the file, and the key or line where there is
// one. Sizes are checked against kMaxGridSide and kMaxGridCells before anything is allocated.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "forage/geometry/grid.hpp"
#include "forage/metrics/grid_path.hpp"

namespace forage::io {

struct GridReadOptions {
  bool unknown_occupied = true;     ///< whether unknown cells are obstacles (the scenario's `unknown`)
  std::optional<double> resolution; ///< .map only: cell side [m], default 1
  std::optional<Vec2> origin;       ///< .map only: lower-left corner of the map [m], default (0, 0)
};

/// Reads a grid file by its extension: .yaml/.yml (map_server) or .map (MovingAI). The grid's
/// GridData::source is the path as given.
Grid read_grid_file(const std::filesystem::path& path, const GridReadOptions& options = {});

/// One task of a MovingAI .scen file. Cells are as the file gives them: column x, row y from
/// the top.
struct ScenTask {
  int bucket = 0;
  std::string map;           ///< the map file, as written (relative to the .scen file)
  std::int32_t map_width = 0;
  std::int32_t map_height = 0;
  Cell start;
  Cell goal;
  double optimal_length = 0.0;  ///< the file's octile length [cells]
};

/// Reads a MovingAI .scen file ("version 1", then one tab-separated task a line).
std::vector<ScenTask> read_movingai_scen(const std::filesystem::path& path);

}  // namespace forage::io
