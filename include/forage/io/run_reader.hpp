#pragma once
// Reads a run directory back, as `forage run` wrote it (run_writers.hpp): summary.json, the copy
// of the scenario and trajectory.csv, into the run's scenario, trace and summary, so that its
// figures can be redrawn from files (`forage plot`). A missing or malformed file is one
// ScenarioError naming it, with the line where there is one.

#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <string_view>

#include "forage/io/scenario_loader.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

struct RunRecord {
  Scenario scenario;  ///< scenario.yaml, with the planner name and seed the run used (summary.json)
  Trace trace;        ///< samples from trajectory.csv; outcomes and virtual obstacles from summary.json
  RunSummary summary;
  /// Storage of the samples' modes (Sample::mode is a view). Hence a record moves but does not copy.
  std::set<std::string, std::less<>> modes;

  RunRecord() = default;
  RunRecord(RunRecord&&) = default;
  RunRecord& operator=(RunRecord&&) = default;
  RunRecord(const RunRecord&) = delete;
  RunRecord& operator=(const RunRecord&) = delete;
};

/// Reads dir/summary.json, dir/scenario.yaml and dir/trajectory.csv, and dir/scans.csv when
/// there is one (a lidar run's), through parse_run_files.
RunRecord read_run_directory(const std::filesystem::path& dir);

/// The three files of a run directory as text, and their names for messages.
struct RunFiles {
  std::string_view summary_json;
  std::string_view scenario_yaml;
  std::string_view trajectory_csv;
  std::string_view scans_csv;  ///< "" when the run has none
  std::string summary_file = "summary.json";
  std::string scenario_file = "scenario.yaml";
  std::string csv_file = "trajectory.csv";
  std::string scans_file = "scans.csv";
};

/// What read_run_directory makes of the files' text: each parsed and checked against the others.
RunRecord parse_run_files(const RunFiles& files);

/// summary.json's text (write_summary_json); file is used only in messages.
RunSummary parse_summary_json(std::string_view text, const std::string& file);

/// scans.csv's text (write_scans_csv) into the scans of run.trace.robots, which must already be
/// named; every row must have as many ranges as the run's sensor has rays.
void parse_scans_csv(std::string_view text, const std::string& file, RunRecord& run);

/// One robot's memory as memory.csv has it (write_memory_csv).
struct MemoryRecord {
  std::string robot;
  std::vector<MemoryRun> runs;
};
/// memory.csv's text, each robot's runs in file order. A bad row is a ScenarioError naming the
/// file, line and column.
std::vector<MemoryRecord> parse_memory_csv(std::string_view text, const std::string& file);

/// trajectory.csv's text (write_trajectory_csv; columns after the first eight are ignored) into
/// the samples of run.trace.robots, which must already be named; run.modes holds the modes.
void parse_trajectory_csv(std::string_view text, const std::string& file, RunRecord& run);

}  // namespace forage::io
