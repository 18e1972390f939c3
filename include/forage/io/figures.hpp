#pragma once
// The figures of a run, as the thesis explains itself: the map, robots' trajectories among the
// obstacles with the virtual obstacles drawn (its figs. 5.1, 5.3-5.8, 5.10-5.12); the heading
// against time (fig. 5.2); the distance to the goal against time (fig. 5.9).
//
// One drawing code over a cairo surface gives both the SVG and the PNG, with no display. Figures
// take plain data, a scenario and a trace, so `forage run` draws from memory and `forage plot`
// from a run directory read back (run_reader.hpp). Every number is first rounded as the run's
// files store it (trajectory.csv's 6 decimals, summary.json's), so both draw the same bytes.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "forage/io/run_writers.hpp"
#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

enum class Figure : std::uint8_t { Map, Heading, Distance };

inline constexpr std::array<Figure, 3> kAllFigures = {Figure::Map, Figure::Heading, Figure::Distance};

/// "map", "heading", "distance": the figure's file stem and its name on the command line.
std::string_view to_string(Figure figure);
std::optional<Figure> figure_from_string(std::string_view name);

enum class ImageFormat : std::uint8_t { Svg, Png };

struct FigureOptions {
  /// Image width [px], 400 to 8000. The map's height follows the bounds' aspect (equal axis
  /// scales), within 600 px and twice the width; the time plots are 0.6 x width high. Lines and
  /// text scale with the width, so a wider image is the same figure, sharper.
  int width = 1200;
  /// The map also shows this robot's last recorded lidar scan (RobotTrace::scans) from the pose
  /// it was cast at: a ray to each return, a dot at it, and the rays without one faint to the
  /// range. "" (the default) shows none. A robot of the run with scans, or InputError.
  std::string scan_robot;

  /// Throws InputError (field "width") when out of range.
  void validate() const;
};

/// The figure as the bytes of an SVG or PNG file. Same inputs, same bytes.
/// Throws std::runtime_error if cairo fails (out of memory).
std::string render_figure(Figure figure, ImageFormat format, const Scenario& scenario, const Trace& trace,
                          const FigureOptions& options = {});

/// Writes <figure>.svg and <figure>.png into dir (which must exist) for each figure, each file
/// whole (a temporary, then a rename), several at once on executor (nullptr: one after another).
void write_figures(const std::filesystem::path& dir, std::span<const Figure> figures, const Scenario& scenario,
                   const Trace& trace, const FigureOptions& options = {}, Executor* executor = nullptr);
/// The files write_figures() writes, as jobs for write_files(): each draws one file when run.
/// The jobs hold what they draw from, but for scenario and trace, which must outlive them.
std::vector<FileJob> figure_files(const std::filesystem::path& dir, std::span<const Figure> figures,
                                  const Scenario& scenario, const Trace& trace, const FigureOptions& options = {});

/// The memory figure: what robot `robot` (an index into trace.robots) believed when its run ended,
/// its memory map (runs, as memory.csv has them) drawn over the arena by what each cell is to it
/// (seen free, roomy, tight, solid, closed; under the lidar, occupied evidence), the true
/// obstacles outlined over it, and its trajectory. Same inputs, same bytes.
std::string render_memory_figure(ImageFormat format, const Scenario& scenario, const Trace& trace, std::size_t robot,
                                 std::span<const MemoryRun> runs, const FigureOptions& options = {});
/// Writes memory-<robot's name as a path component>.svg and .png into dir, each whole; returns
/// the file stem.
std::string write_memory_figure(const std::filesystem::path& dir, const Scenario& scenario, const Trace& trace,
                                std::size_t robot, std::span<const MemoryRun> runs, const FigureOptions& options = {});

/// Colour of robot i in every figure and in the viewer, "#rrggbb", from a qualitative palette
/// that avoids the blue of virtual obstacles, the green of goals and the red of failure markers.
std::string_view robot_colour(std::size_t i);

/// The angles without 2*pi jumps: each one moved by a whole number of turns to lie within pi of
/// the one before it. The first is kept as given.
std::vector<double> unwrap_angles(std::span<const double> angles);

/// The spread of a swarm at one time: the values at the 10th, 25th, 50th, 75th and 90th
/// percentiles of values (nearest rank: the least value with at least that share of values at
/// or below it). values is reordered; empty gives NaNs.
std::array<double, 5> swarm_percentiles(std::vector<double>& values);

/// Tick values at a round step (1, 2 or 5 x 10^k) covering [lo, hi], the step chosen so that
/// there are at most about `target` of them. Returns {lo} when hi <= lo.
std::vector<double> nice_ticks(double lo, double hi, int target);

/// How many times fall in each bin of a round width over [lo, hi]: the width of nice_ticks()'s
/// step for at most about `target` bins, the bins from a whole multiple of it at or below lo to
/// one at or above hi. Bin k is [start + k width, start + (k + 1) width); a time at the last
/// bin's end (hi on a multiple) counts in the last bin. Times outside [lo, hi], and NaNs, are not
/// counted. hi <= lo gives one bin of width 1 from lo, holding the times equal to lo.
struct TimeHistogram {
  double start = 0.0;
  double width = 1.0;
  std::vector<std::size_t> counts;
};
TimeHistogram time_histogram(std::span<const double> times, double lo, double hi, int target);

}  // namespace forage::io
