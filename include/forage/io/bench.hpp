#pragma once
// The bench: every scenario x planner x seed, run in parallel, one row per robot per run in
// DIR/runs.csv, and a report computed from that file alone (docs/bench.md).
//
// runs.csv is the bench's only state. A run's rows are appended together, in one write(2) under
// a lock, so a killed bench leaves whole runs (and at worst a torn last line, which the next
// bench trims). Running again with the same DIR skips the runs already recorded. --shard I/K
// keeps the combinations whose index is I mod K, so shards on many machines, merged, give the
// rows of one unsharded bench; because report.md, success.svg and success.png are computed only
// from the rows, in a canonical order, a merged report equals the unsharded one (but for the
// command and machine lines).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "forage/io/provenance.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

/// One row of runs.csv: one robot of one run.
struct BenchRow {
  std::string scenario;                  ///< the scenario's name
  std::string planner;
  std::uint64_t seed = 0;
  std::string robot;                     ///< the robot's name
  std::string status;                    ///< reached, collided, stuck, timeout, unreachable
  double time = 0.0;                     ///< when the robot's run ended [s]
  double path_length = 0.0;              ///< [m]
  std::optional<double> optimal_length;  ///< [m]; none where no path exists (optimal_path.hpp)
  std::optional<double> length_ratio;    ///< path_length / optimal_length; only for reached robots
  /// time / T_opt, T_opt = optimal_length / max_wheel_speed (BARN's optimal time); only for
  /// reached robots.
  std::optional<double> time_ratio;
  /// BARN's score (2022-2023 rule): T_opt / clip(time, 4 T_opt, 8 T_opt) if reached, else 0;
  /// at most 0.25. None where there is no optimal length.
  std::optional<double> score;
  std::uint32_t local_minima = 0;
  std::uint32_t virtual_obstacles = 0;
  double min_clearance = 0.0;            ///< [m]
  std::uint64_t steps = 0;               ///< ticks the robot was active
  double cpu_seconds = 0.0;              ///< thread CPU time of the whole run, on every robot's row [s]
  std::optional<double> scen_optimal_length;  ///< [m]; a MovingAI task's own octile length (--scen), else none
  /// planner_params_hash() of the run's planner: which parameters the label stood for ("" in
  /// rows read from a runs.csv written before the column).
  std::string params_hash;
  /// The sensor the run used: "omni", or its spec as sensor_spec() writes it
  /// ("lidar[fov=4.71,rays=720,noise=0.01]"); "omni" in rows read from a runs.csv written
  /// before the column.
  std::string sensor = "omni";
};

/// What a row's run is told apart by besides its scenario and seed: its planner, and its sensor
/// unless omni ("swbfo @lidar[fov=4.71]"). The report's planner column, and part of the key of
/// resume and merge, so omni and lidar runs of one scenario sit side by side in one report.
std::string run_label(const BenchRow& row);

inline constexpr std::string_view kRunsHeader =
    "scenario,planner,seed,robot,status,time,path_length,optimal_length,length_ratio,time_ratio,score,local_minima,"
    "virtual_obstacles,min_clearance,steps,cpu_seconds,scen_optimal_length,params_hash,sensor";
/// The header of a runs.csv written before the sensor column: still read (sensor omni), and
/// rewritten with the new header before a bench appends to it, as are the older ones.
inline constexpr std::string_view kRunsHeaderV3 =
    "scenario,planner,seed,robot,status,time,path_length,optimal_length,length_ratio,time_ratio,score,local_minima,"
    "virtual_obstacles,min_clearance,steps,cpu_seconds,scen_optimal_length,params_hash";
/// The header of a runs.csv written before params_hash: still read (the column blank, sensor
/// omni).
inline constexpr std::string_view kRunsHeaderV2 =
    "scenario,planner,seed,robot,status,time,path_length,optimal_length,length_ratio,time_ratio,score,local_minima,"
    "virtual_obstacles,min_clearance,steps,cpu_seconds,scen_optimal_length";
/// The header of a runs.csv written before time_ratio, score and scen_optimal_length: still
/// read (those columns blank), and rewritten with the new header before a bench appends to it.
inline constexpr std::string_view kRunsHeaderV1 =
    "scenario,planner,seed,robot,status,time,path_length,optimal_length,length_ratio,local_minima,"
    "virtual_obstacles,min_clearance,steps,cpu_seconds";

/// One CSV line, with its '\n'. Reals with 6 decimals, blank for none; text fields quoted
/// (RFC 4180) only when they hold a comma, a quote or a line break.
std::string format_row(const BenchRow& row);

/// The row with cpu_seconds and params_hash left out: what two runs of the same combination
/// must agree on (a shard written before params_hash merges with one written after).
std::string row_result(const BenchRow& row);

/// The contents of a runs.csv.
struct RunsFile {
  std::vector<BenchRow> rows;     ///< in file order
  std::vector<std::size_t> ends;  ///< byte offset just past each row's line
  std::size_t header_end = 0;     ///< byte offset just past the header line; 0 = empty file
  bool torn = false;              ///< the text ends with an unterminated line, left out of rows
  bool old_header = false;        ///< written with kRunsHeaderV1, V2 or V3
};

/// Parses runs.csv text. Throws ScenarioError (file, line) for a wrong header or a bad row
/// other than a torn last line.
RunsFile parse_runs_csv(std::string_view text, const std::string& file);
RunsFile read_runs_csv(const std::filesystem::path& path);

/// The canonical order: scenario, planner (byte order), seed (numeric); within one run the
/// robots keep their order. Stable.
void sort_rows(std::vector<BenchRow>& rows);

// --- statistics ---------------------------------------------------------------------------

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// Wilson's score interval for k successes in n trials (Wilson 1927; Agresti & Coull 1998):
/// (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), p = k/n. n must be > 0.
/// z = 1.959964 is the 95% two-sided normal quantile.
Interval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054);

/// The q-quantile (0 <= q <= 1) by linear interpolation between order statistics, Hyndman &
/// Fan's type 7 (R's and NumPy's default). values must not be empty.
double quantile(std::vector<double> values, double q);

/// What the report says of one scenario x planner.
struct BenchCell {
  std::string scenario;    ///< or the suite: see suite_of
  std::string planner;
  std::size_t scenarios = 1;  ///< distinct scenarios in it (more than 1: a suite)
  std::size_t runs = 0;    ///< distinct (scenario, seed)
  std::size_t robots = 0;  ///< rows: the denominator of every rate
  std::size_t reached = 0;
  std::size_t collided = 0;
  std::size_t stuck = 0;
  std::size_t timeout = 0;
  std::size_t unreachable = 0;
  std::optional<double> ratio_median;  ///< of length_ratio over the reached robots that have one
  std::optional<double> ratio_p95;
  std::optional<double> time_median;   ///< of time over the reached robots [s]
  std::optional<double> time_ratio_median;  ///< of time_ratio over the reached robots
  std::optional<double> score_mean;    ///< of score over every robot that has one (BARN's mean)
};

/// The suite a scenario belongs to: its name without a trailing "-<number>" ("maze-17" ->
/// "maze"), as `forage generate` names what it makes; the name itself when it has none.
std::string suite_of(const std::string& scenario);

/// One cell per scenario x planner present in rows, in the canonical order; with by_suite,
/// scenarios whose suite holds more than one scenario in rows are pooled into one cell per
/// suite x planner (200 generated mazes, say, are one row of the report).
std::vector<BenchCell> bench_cells(std::span<const BenchRow> rows, bool by_suite = false);

/// report.md: the table of cells, the definitions, the provenance. Same rows and provenance,
/// same bytes, whatever the rows' order.
std::string bench_report(std::span<const BenchRow> rows, const Provenance& provenance);

/// success.svg / success.png: success rate per scenario (groups) and planner (bars), with the
/// Wilson intervals as error bars. Same cells, same bytes. Throws std::runtime_error if cairo fails.
std::string success_chart_svg(std::span<const BenchCell> cells);
std::string success_chart_png(std::span<const BenchCell> cells);

/// Writes report.md, success.svg and success.png into dir from rows, each file whole.
void write_bench_outputs(const std::filesystem::path& dir, std::span<const BenchRow> rows,
                         const Provenance& provenance);

// --- the runner ---------------------------------------------------------------------------

/// "1-100", "7", "1,3,10-20": the seeds in the order given. Throws InputError (field "--seeds")
/// for an empty or reversed range, a repeated seed, or more than a million seeds.
std::vector<std::uint64_t> parse_seeds(std::string_view text);

struct Shard {
  std::uint64_t index = 0;  ///< I, 0 <= I < count
  std::uint64_t count = 1;  ///< K >= 1
};

/// "I/K". Throws InputError (field "--shard") unless 0 <= I < K.
Shard parse_shard(std::string_view text);

/// One combination. index = (scenario * planners + planner) * seeds + seed position.
struct BenchJob {
  std::size_t index = 0;
  std::size_t scenario = 0;  ///< into the scenario list
  std::size_t planner = 0;   ///< into the planner list
  std::uint64_t seed = 0;
};

/// The combinations of shard, in index order.
std::vector<BenchJob> bench_jobs(std::size_t scenarios, std::size_t planners, std::span<const std::uint64_t> seeds,
                                 Shard shard = {});

/// The time left of a bench, from the runs finished so far. A run still to start is expected to
/// take the mean time of the finished runs of its group (its scenario x planner: their costs
/// differ by orders of magnitude), or of all finished runs while its group has none; a run in
/// flight, that less the time it has run (and at least 0). Their sum is shared by the threads,
/// but the estimate is never less than the longest remainder of a run in flight: at the end of
/// a bench the last, long runs are what it waits for.
class EtaEstimator {
 public:
  /// group[k]: the group of job k. threads >= 1.
  EtaEstimator(std::vector<std::size_t> group, int threads);
  void started(std::size_t job, double t);   ///< t [s] on any clock, the same for every call
  void finished(std::size_t job, double t);
  /// Seconds left at time t; none before any run has finished.
  std::optional<double> remaining(double t) const;

 private:
  struct Group {
    std::size_t waiting = 0;  // jobs not started
    std::size_t finished = 0;
    double total = 0.0;       // their time [s]
  };
  double expected(std::size_t group) const;
  std::vector<std::size_t> group_;
  std::vector<Group> groups_;
  std::map<std::size_t, double> running_;  // job -> start time
  std::size_t finished_ = 0;
  double total_ = 0.0;
  int threads_ = 1;
};

/// Scenario files from files and directories (a directory = every *.yaml in it, sorted), in the
/// order given. Throws ScenarioError naming a path that does not exist or a directory without
/// any *.yaml.
std::vector<std::filesystem::path> expand_scenario_paths(std::span<const std::string> paths);

/// Tasks of a MovingAI .scen file run as scenarios (--scen FILE [--tasks A-B] [--swarm N]).
/// Each task is a robot from the centre of its start cell to the centre of its goal cell, on
/// the map the .scen names (relative to it) at 1 m a cell; `swarm` consecutive tasks make one
/// run. The robot and sensor scale with the cell side h: radius 0.25 h (a disc below 0.5 h
/// passes every octile move without corner cutting, and 0.25 h leaves room to steer in a
/// corridor one cell wide), wheel base 0.5 h, sensor range 8 h, goal tolerance 0.5 h (half a
/// cell); the rest is default. Scenario k is named "<scen file stem>-<index of its first task>".
struct ScenSource {
  std::filesystem::path file;
  std::size_t first = 0;  ///< first task, 0-based, inclusive
  std::size_t last = static_cast<std::size_t>(-1);  ///< last task, inclusive; clamped to the file
  std::size_t swarm = 1;  ///< tasks per run, >= 1
};

struct ScenScenario {
  Scenario scenario;
  std::vector<double> scen_optimal;  ///< per robot: the file's optimal length x h [m]
};

/// The scenarios of source, validated. Throws ScenarioError naming the .scen file (and line)
/// or the map.
std::vector<ScenScenario> scen_scenarios(const ScenSource& source);

/// "A-B" (0-based, inclusive) or "A". Throws InputError (field "--tasks").
std::pair<std::size_t, std::size_t> parse_tasks(std::string_view text);

struct BenchOptions {
  std::vector<std::filesystem::path> scenarios;  ///< files
  std::vector<ScenSource> scen;                  ///< MovingAI tasks, after the files
  std::vector<std::string> planners;             ///< known planner names, each once
  std::vector<std::uint64_t> seeds;
  int threads = 0;   ///< worker threads, >= 1; 0 = one per core
  Shard shard;
  std::filesystem::path out;
  /// Every scenario's sensor replaced by this spec (parse_sensor_spec: "lidar[fov=4.71,...]");
  /// empty: each file's own.
  std::string sensor;
  bool quiet = false;  ///< no progress on stderr
  Provenance provenance;
};

struct BenchSummary {
  std::size_t combinations = 0;  ///< of this shard
  std::size_t recorded = 0;      ///< of them already in runs.csv, skipped
  std::size_t ran = 0;
  std::size_t rows = 0;          ///< in runs.csv at the end
  double seconds = 0.0;          ///< wall time of the runs [s]
};

/// Runs the bench into options.out (created if needed): appends the missing runs to
/// runs.csv, then writes the report and chart from the whole file. Scenarios are loaded and
/// validated first (ScenarioError); a planner not known, two scenario files with one name,
/// or a runs.csv that is not one throw InputError / ScenarioError before anything runs.
BenchSummary run_bench(const BenchOptions& options);

/// Merges the runs.csv of dirs into out (created if needed): the union of their rows by
/// (scenario, planner, seed), in the canonical order, then the report and chart. The same
/// combination in two dirs must have the same results but for cpu_seconds (the first is kept);
/// otherwise InputError naming both. A torn last line in an input is left out. Returns the
/// number of rows written.
std::size_t merge_bench(std::span<const std::filesystem::path> dirs, const std::filesystem::path& out,
                        const Provenance& provenance);

}  // namespace forage::io
