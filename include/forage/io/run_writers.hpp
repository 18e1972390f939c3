#pragma once
// Writers of a run's files, over streams so tests compare strings, and the one function that
// writes files whole (a temporary beside the target, then rename).

#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "forage/io/provenance.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/sim/executor.hpp"
#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

/// Header `robot,t,x,y,yaw,v_left,v_right,mode`, one row per active robot per tick, in tick
/// order and, within a tick, robot order. Fixed 6 decimals: byte-identical across runs.
void write_trajectory_csv(std::ostream& out, const Trace& trace);

/// The summary, then where the run came from: forage's version, the command line, every
/// parameter of the planner resolved for the scenario's robot and their planner_params_hash(),
/// and the sensor as run: its model (`omni`: every obstacle, robot and bound within
/// sensor.range, no occlusion; `lidar`: the scan), range, the lidar's keys, and its spec as a
/// bench's runs.csv records it (sensor_spec()).
void write_summary_json(std::ostream& out, const RunSummary& summary, const Scenario& scenario,
                        const Provenance& provenance = {});

/// Header `robot,t,x,y,yaw,ranges`: one row per recorded lidar scan (RobotTrace::scans), in robot
/// order then time; x, y, yaw the pose it was cast from (6 decimals); ranges the rays' returns
/// in ray order, separated by spaces, 3 decimals, `inf` for none and `-inf` for one nearer than
/// range_min. The rays' angles are the scenario's sensor's (lidar_geometry()).
void write_scans_csv(std::ostream& out, const Trace& trace);

/// A robot's memory as runs of cells along a row that believe the same: each from the corner
/// (lower-left) of its first cell, `cells` cells of side `cell` along +x.
struct MemoryRun {
  Vec2 corner;             ///< [m]
  double cell = 0.0;       ///< [m]
  std::uint32_t cells = 1;
  std::uint8_t flags = 0;  ///< MapFlag bits
  double log_odds = 0.0;   ///< the lidar's evidence of occupancy, 2 decimals (0 with omni)
};
/// The runs of a memory, row by row from the lowest; the log-odds rounded as the file has them.
std::vector<MemoryRun> memory_runs(const RobotMemory& memory);
/// Header `robot,x,y,cell,cells,flags,log_odds`: each robot's memory_runs(), in robot order;
/// flags the names of the MapFlag bits joined by '|' (seen, roomy, tight, solid, closed).
void write_memory_csv(std::ostream& out, std::span<const RobotMemory> memories);

/// Writes content to path whole: a temporary in the same directory, then rename over path.
/// Throws std::runtime_error naming the path when it cannot.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// A file to write: where, and what makes its bytes.
struct FileJob {
  std::filesystem::path path;
  std::function<std::string()> bytes;
};
/// Makes each job's bytes and writes them whole (write_file_atomic()), the jobs spread over
/// executor's threads (nullptr: one after another, in order). Each file's bytes are the same
/// either way. When jobs throw, the rest still run, and the error of the first in order of
/// those that threw is thrown again.
void write_files(std::span<const FileJob> jobs, Executor* executor = nullptr);

/// A run directory while it is written. The files go to a fresh `.NAME.tmp.PID` beside the
/// final place; commit() renames it into place (swapping it with an earlier run's directory,
/// which is then removed), so a reader finds either a complete run directory or none, never a
/// mix of two runs. A RunDirectory never committed removes its temporary, and the directories it
/// made for it, on destruction. Temporaries left by killed runs (their PID gone) are removed
/// when the next RunDirectory beside them is made.
class RunDirectory {
 public:
  /// Checks, before any run, that dir can be made or replaced, and makes the temporary. Throws
  /// InputError (field "--out") when dir is "", exists and is not a directory, holds files that
  /// are not a run's (it is never replaced then), or cannot be written.
  explicit RunDirectory(std::filesystem::path dir);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  /// Where the files go until commit().
  const std::filesystem::path& staging() const { return staging_; }
  /// Renames the temporary into place. Throws std::runtime_error when it cannot.
  void commit();

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> made_;  // parents made for it, deepest last
  bool committed_ = false;
};

/// What a run directory gets besides the trace: the robots' memories at the end (memory.csv),
/// the map figure's options (FigureOptions::scan_robot), and the threads its files are made on.
struct RunExtras {
  std::span<const RobotMemory> memories;
  std::string scan_robot;  ///< "" = none
  /// The files are made and written on it, several at once (write_files()); nullptr: one after
  /// another. The same bytes either way.
  Executor* executor = nullptr;
};

/// Writes the files of a run (as below) into run.staging(), then commits it.
void write_run_directory(RunDirectory& run, std::string_view scenario_text, const Scenario& scenario,
                         const Trace& trace, const RunSummary& summary, const Provenance& provenance = {},
                         const RunExtras& extras = {});

/// Makes dir if needed and checks that a file can be written in it; throws InputError (field
/// "--out") naming it when not. For outputs that are resumed or merged in place (bench).
void require_writable_directory(const std::filesystem::path& dir);

/// Checks that the file path can be written whole (its directory exists and takes a temporary),
/// without touching path; throws InputError (field "--out") naming it when not.
void require_writable_file(const std::filesystem::path& path);

/// Removes from a run directory the temporaries of its files (`map.svg.tmp.PID`, ...) whose
/// process has ended (left by a killed writer); nothing else.
void remove_stale_temporaries(const std::filesystem::path& dir);

/// A scenario name made safe as one path component: every byte but A-Z, a-z, 0-9, '-', '_'
/// and '.' becomes '_', a leading '.' too (no "..", no hidden file), at most 100 bytes; "run"
/// when nothing is left.
std::string path_component(std::string_view name);

/// Everything a run leaves in dir: trajectory.csv; the figures map, heading and distance, each
/// as .svg and .png (figures.hpp); viewer.html (viewer.hpp); scenario.yaml, the scenario as it
/// ran (resolved_scenario(): overrides applied, derived defaults written out); scenario.given.yaml
/// (scenario_text, the file as given, its grid paths made absolute); scans.csv when the trace
/// has lidar scans; memory.csv when extras has memories; and last summary.json, so
/// that its presence means the directory is complete. Creates dir if needed; written whole,
/// through a RunDirectory.
void write_run_directory(const std::filesystem::path& dir, std::string_view scenario_text, const Scenario& scenario,
                         const Trace& trace, const RunSummary& summary, const Provenance& provenance = {});

}  // namespace forage::io
