// The bench runner and bench-merge: combinations, resume, sharding, parallel runs, progress.

#include "forage/io/bench.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <tuple>

#include "forage/io/cpu_time.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/metrics/optimal_path.hpp"
#include "forage/planning/registry.hpp"
#include "forage/sim/simulation.hpp"
#include "forage/validation/validate.hpp"

namespace forage::io {

namespace {

using Clock = std::chrono::steady_clock;
using Key = std::tuple<std::string, std::string, std::uint64_t>;

Key key_of(const BenchRow& r) { return {r.scenario, run_label(r), r.seed}; }

std::string duration_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

/// Runs done, rate and ETA (EtaEstimator) on stderr: a bar redrawn in place on a terminal,
/// else a plain line every 5 s or every tenth of the runs. A ticker redraws it between runs too,
/// so that the ETA keeps counting down while the last, long runs finish.
class Progress {
 public:
  Progress(std::vector<std::size_t> group, int threads, bool quiet)
      : total_(group.size()), quiet_(quiet || group.empty()), tty_(::isatty(2) == 1), eta_(std::move(group), threads) {
    if (!quiet_) ticker_ = std::thread([this] { tick(); });
  }
  ~Progress() {
    {
      const std::lock_guard<std::mutex> guard(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void started(std::size_t job) {
    const std::lock_guard<std::mutex> guard(mutex_);
    eta_.started(job, seconds());
  }
  void finished(std::size_t job) {
    const std::lock_guard<std::mutex> guard(mutex_);
    eta_.finished(job, seconds());
    ++done_;
    print(false);
  }

 private:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  void tick() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_ && done_ < total_) {
      wake_.wait_for(lock, std::chrono::seconds(1));
      if (!stop_ && done_ < total_) print(true);
    }
  }

  // Under mutex_.
  void print(bool ticking) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double since_print = std::chrono::duration<double>(now - last_print_).count();
    const bool last = done_ == total_;
    if (tty_) {
      if (!last && since_print < (ticking ? 0.9 : 0.1)) return;
    } else {
      const std::size_t decile = done_ * 10 / total_;
      if (!last && since_print < 5.0 && decile == last_decile_) return;
      last_decile_ = decile;
    }
    last_print_ = now;
    const double elapsed = seconds();
    const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
    const std::optional<double> left = eta_.remaining(elapsed);
    const std::string eta = left ? duration_text(*left) : "?";
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(kWidth * done_ / total_);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu runs  %.1f runs/s  ETA %s   ", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), done_, total_, rate, eta.c_str());
      if (last) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "bench: %zu/%zu runs (%.0f%%), %.1f runs/s, ETA %s\n", done_, total_,
                   100.0 * static_cast<double>(done_) / static_cast<double>(total_), rate, eta.c_str());
    }
    std::fflush(stderr);
  }

  std::size_t total_;
  bool quiet_;
  bool tty_;
  EtaEstimator eta_;
  std::size_t done_ = 0;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_print_ = Clock::now();
  std::size_t last_decile_ = 0;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;  // last: started once everything it reads is made
};

/// runs.csv opened for appending whole runs.
class RunsAppender {
 public:
  explicit RunsAppender(const std::filesystem::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
  }
  ~RunsAppender() {
    if (fd_ >= 0) ::close(fd_);
  }
  RunsAppender(const RunsAppender&) = delete;
  RunsAppender& operator=(const RunsAppender&) = delete;

  /// One write(2) for the whole text where the kernel allows (it does for regular files), so a
  /// kill leaves the run wholly in or out but for a torn tail, which the next bench trims.
  void append(std::string_view text) {
    while (!text.empty()) {
      const ssize_t n = ::write(fd_, text.data(), text.size());
      if (n < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
      }
      text.remove_prefix(static_cast<std::size_t>(n));
    }
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

struct LoadedScenario {
  std::filesystem::path file;
  Scenario scenario;
  std::vector<std::optional<double>> scen_optimal;  ///< per robot, for --scen tasks
};

std::vector<LoadedScenario> load_all(const BenchOptions& options) {
  std::vector<LoadedScenario> out;
  std::map<std::string, std::filesystem::path> names;
  for (const auto& file : options.scenarios) {
    Scenario s = load_scenario(file);
    if (!options.sensor.empty()) s.sensor = parse_sensor_spec(options.sensor, s.sensor);
    if (auto [it, fresh] = names.emplace(s.name, file); !fresh) {
      throw ScenarioError(file.string(), "name", 0, 0,
                          "scenario name '" + s.name + "' is also the name of " + it->second.string() +
                              ": runs.csv keys runs by name");
    }
    for (const std::string& planner : options.planners) {
      Scenario t = s;
      const PlannerVariant v = parse_planner_variant(planner, "--planners");
      t.planner = apply_planner(t.planner, v.name, v.params);
      try {
        validate(t);
      } catch (const InputError& e) {
        // A variant's own key is the flag's fault, not the file's; so is a --sensor key.
        std::string where = e.field() == "planner.name" ? "--planners" : e.field();
        for (const auto& kv : v.params) {
          if (e.field() == "planner." + kv.first) where = "--planners " + planner;
        }
        if (!options.sensor.empty() && where.starts_with("sensor.")) where = "--sensor " + where.substr(7);
        throw ScenarioError(file.string(), where, 0, 0, e.what());
      }
    }
    out.push_back({file, std::move(s), {}});
  }
  for (const ScenSource& source : options.scen) {
    for (ScenScenario& t : scen_scenarios(source)) {
      // A MovingAI task's sensor is made for its cell size; --sensor changes it as for a file.
      if (!options.sensor.empty()) {
        t.scenario.sensor = parse_sensor_spec(options.sensor, t.scenario.sensor);
        try {
          validate(t.scenario);
        } catch (const InputError& e) {
          const std::string where = e.field().starts_with("sensor.") ? "--sensor " + e.field().substr(7) : e.field();
          throw ScenarioError(source.file.string(), where, 0, 0, e.what());
        }
      }
      if (auto [it, fresh] = names.emplace(t.scenario.name, source.file); !fresh) {
        throw ScenarioError(source.file.string(), "name", 0, 0,
                            "scenario name '" + t.scenario.name + "' is also the name of " + it->second.string() +
                                ": runs.csv keys runs by name");
      }
      out.push_back({source.file, std::move(t.scenario),
                     std::vector<std::optional<double>>(t.scen_optimal.begin(), t.scen_optimal.end())});
    }
  }
  return out;
}

std::vector<BenchRow> run_one(const Scenario& base, const std::string& planner, std::uint64_t seed,
                              const std::vector<std::optional<double>>& optimal,
                              const std::vector<std::optional<double>>& scen_optimal) {
  Scenario s = base;
  const PlannerVariant v = parse_planner_variant(planner, "--planners");
  s.planner = apply_planner(s.planner, v.name, v.params);
  s.sim.seed = seed;
  const double cpu0 = thread_cpu_seconds();
  // The rows need the counts, not the samples: the simulation's default keeps a large swarm's
  // trace within its budget.
  Simulation sim(s);
  const Trace& trace = sim.run();
  const RunSummary summary = summarize(s, trace, 0.0);
  const double cpu = thread_cpu_seconds() - cpu0;
  const std::string hash = planner_params_hash(s.planner, scale_of(s));
  std::vector<BenchRow> rows;
  for (std::size_t i = 0; i < summary.robots.size(); ++i) {
    const RobotSummary& r = summary.robots[i];
    BenchRow row{.scenario = s.name,
                 .planner = planner,
                 .seed = seed,
                 .robot = r.name,
                 .status = std::string(to_string(r.status)),
                 .time = r.time,
                 .path_length = r.path_length,
                 .optimal_length = optimal[i],
                 .length_ratio = std::nullopt,
                 .local_minima = r.local_minima,
                 .virtual_obstacles = r.virtual_obstacles,
                 .min_clearance = r.min_clearance,
                 .steps = trace.robots[i].steps,
                 .cpu_seconds = cpu,
                 .scen_optimal_length = i < scen_optimal.size() ? scen_optimal[i] : std::nullopt,
                 .params_hash = hash,
                 .sensor = sensor_spec(s.sensor)};
    if (optimal[i] && *optimal[i] > 0.0) {
      // BARN's optimal time and score (the challenge's run.py, 2022-2023 rule).
      const double t_opt = *optimal[i] / s.robot.max_wheel_speed;
      row.score = 0.0;
      if (r.status == RobotStatus::Reached) {
        row.length_ratio = r.path_length / *optimal[i];
        row.time_ratio = r.time / t_opt;
        row.score = t_opt / std::clamp(r.time, 4.0 * t_opt, 8.0 * t_opt);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

/// Reads runs.csv for resuming: trims a torn last line, and a last run with fewer rows than
/// its scenario has robots (a run is written whole, so only the tail can be short), so that
/// appending goes on from whole runs. Returns the rows kept.
std::vector<BenchRow> prepare_resume(const std::filesystem::path& path, const std::map<std::string, std::size_t>& robots) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  RunsFile file = read_runs_csv(path);
  std::size_t keep = file.header_end;
  std::size_t rows = file.rows.size();
  if (rows > 0) {
    const Key last = key_of(file.rows.back());
    std::size_t first = rows;
    while (first > 0 && key_of(file.rows[first - 1]) == last) --first;
    const auto it = robots.find(std::get<0>(last));
    if (it != robots.end() && rows - first < it->second) rows = first;
    keep = rows > 0 ? file.ends[rows - 1] : file.header_end;
  }
  if (file.torn || rows < file.rows.size()) {
    std::filesystem::resize_file(path, keep);
    file.rows.resize(rows);
  }
  if (file.old_header) {
    // Rows are appended in the new layout: rewrite the old ones in it first (the column blank).
    std::string text = std::string(kRunsHeader) + "\n";
    for (const BenchRow& r : file.rows) text += format_row(r);
    write_file_atomic(path, text);
  }
  return std::move(file.rows);
}

void require_directory(const std::filesystem::path& out) {
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec)) {
    throw InputError("--out", "--out " + out.string() + ": exists and is not a directory");
  }
}

}  // namespace

EtaEstimator::EtaEstimator(std::vector<std::size_t> group, int threads)
    : group_(std::move(group)), threads_(std::max(1, threads)) {
  for (std::size_t g : group_) {
    if (g >= groups_.size()) groups_.resize(g + 1);
    ++groups_[g].waiting;
  }
}

void EtaEstimator::started(std::size_t job, double t) {
  --groups_[group_[job]].waiting;
  running_[job] = t;
}

void EtaEstimator::finished(std::size_t job, double t) {
  const auto it = running_.find(job);
  const double took = it != running_.end() ? t - it->second : 0.0;
  if (it != running_.end()) running_.erase(it);
  Group& g = groups_[group_[job]];
  ++g.finished;
  g.total += took;
  ++finished_;
  total_ += took;
}

double EtaEstimator::expected(std::size_t group) const {
  const Group& g = groups_[group];
  return g.finished > 0 ? g.total / static_cast<double>(g.finished) : total_ / static_cast<double>(finished_);
}

std::optional<double> EtaEstimator::remaining(double t) const {
  if (finished_ == 0) return std::nullopt;
  double work = 0.0;
  for (std::size_t g = 0; g < groups_.size(); ++g) work += static_cast<double>(groups_[g].waiting) * expected(g);
  double longest = 0.0;
  for (const auto& [job, start] : running_) {
    const double rest = std::max(0.0, expected(group_[job]) - (t - start));
    work += rest;
    longest = std::max(longest, rest);
  }
  return std::max(longest, work / static_cast<double>(threads_));
}

std::vector<std::filesystem::path> expand_scenario_paths(std::span<const std::string> paths) {
  std::vector<std::filesystem::path> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    const auto status = std::filesystem::status(p, ec);
    if (status.type() == std::filesystem::file_type::directory) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.path().extension() == ".yaml" && !e.is_directory()) files.push_back(e.path());
      }
      if (files.empty()) throw ScenarioError(p, "", 0, 0, "directory holds no *.yaml scenario");
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else if (status.type() == std::filesystem::file_type::not_found) {
      throw ScenarioError(p, "", 0, 0, "no such file or directory");
    } else {
      out.emplace_back(p);
    }
  }
  return out;
}

BenchSummary run_bench(const BenchOptions& options) {
  const std::vector<std::string_view> known = planner_names();
  std::set<std::string> listed;
  for (const std::string& p : options.planners) {
    const PlannerVariant v = parse_planner_variant(p, "--planners");
    if (std::find(known.begin(), known.end(), v.name) == known.end()) {
      std::string names;
      for (std::string_view n : known) names += (names.empty() ? "" : ", ") + std::string(n);
      throw InputError("--planners", "unknown planner '" + v.name + "' (known: " + names + ")");
    }
    if (v.label != p) throw InputError("--planners", "planner '" + p + "' has spaces: write it as '" + v.label + "'");
    if (!listed.insert(p).second) throw InputError("--planners", "planner '" + p + "' is listed twice");
  }
  if (options.planners.empty()) throw InputError("--planners", "no planner given");
  if (options.scenarios.empty() && options.scen.empty()) throw InputError("--scenarios", "no scenario given: --scenarios or --scen");
  if (options.seeds.empty()) throw InputError("--seeds", "no seed given");
  if (options.threads < 0) throw InputError("--threads", "must be >= 1");

  const std::vector<LoadedScenario> scenarios = load_all(options);
  std::map<std::string, std::size_t> robots;
  for (const LoadedScenario& s : scenarios) robots[s.scenario.name] = s.scenario.robots.size();

  require_directory(options.out);
  std::filesystem::create_directories(options.out);
  const std::filesystem::path csv = options.out / "runs.csv";
  const std::vector<BenchRow> recorded_rows = prepare_resume(csv, robots);
  std::set<Key> recorded;
  for (const BenchRow& r : recorded_rows) recorded.insert(key_of(r));

  const std::vector<BenchJob> all = bench_jobs(scenarios.size(), options.planners.size(), options.seeds, options.shard);
  std::vector<BenchJob> pending;
  for (const BenchJob& j : all) {
    const Scenario& sc = scenarios[j.scenario].scenario;
    if (!recorded.count(key_of({.scenario = sc.name, .planner = options.planners[j.planner], .seed = j.seed,
                                .sensor = sensor_spec(sc.sensor)}))) {
      pending.push_back(j);
    }
  }
  BenchSummary summary{.combinations = all.size(), .recorded = all.size() - pending.size()};

  const int threads = options.threads > 0 ? options.threads
                                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!options.quiet) {
    std::fprintf(stderr, "bench: %zu runs to do of %zu (%zu already in %s), %d threads\n", pending.size(), all.size(),
                 summary.recorded, csv.string().c_str(), threads);
  }

  const auto t0 = Clock::now();
  if (!pending.empty()) {
    tbb::task_arena arena(threads);
    // The optimal lengths depend on the scenario alone: once per scenario and robot.
    std::vector<std::vector<std::optional<double>>> optimal(scenarios.size());
    std::vector<bool> needed(scenarios.size(), false);
    for (const BenchJob& j : pending) needed[j.scenario] = true;
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, scenarios.size(), [&](std::size_t k) {
        if (!needed[k]) return;
        const Scenario& s = scenarios[k].scenario;
        optimal[k].resize(s.robots.size());
        for (std::size_t i = 0; i < s.robots.size(); ++i) optimal[k][i] = optimal_length(s, i);
      });
    });

    RunsAppender out(csv);
    if (std::filesystem::file_size(csv) == 0) out.append(std::string(kRunsHeader) + "\n");
    std::mutex lock;
    std::size_t done = 0;
    std::vector<std::size_t> group;
    for (const BenchJob& j : pending) group.push_back(j.scenario * options.planners.size() + j.planner);
    Progress progress(std::move(group), threads, options.quiet);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pending.size(), 1), [&](const auto& range) {
        for (std::size_t k = range.begin(); k != range.end(); ++k) {
          const BenchJob& j = pending[k];
          progress.started(k);
          const std::vector<BenchRow> rows = run_one(scenarios[j.scenario].scenario, options.planners[j.planner],
                                                     j.seed, optimal[j.scenario], scenarios[j.scenario].scen_optimal);
          std::string text;
          for (const BenchRow& r : rows) text += format_row(r);
          const std::lock_guard<std::mutex> guard(lock);
          out.append(text);
          ++done;
          progress.finished(k);
        }
      });
    });
    summary.ran = done;
  }
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // The report comes from the file alone, so that it always agrees with it.
  std::vector<BenchRow> rows;
  std::error_code ec;
  if (std::filesystem::exists(csv, ec)) rows = read_runs_csv(csv).rows;
  sort_rows(rows);
  summary.rows = rows.size();
  write_bench_outputs(options.out, rows, options.provenance);
  return summary;
}

std::size_t merge_bench(std::span<const std::filesystem::path> dirs, const std::filesystem::path& out,
                        const Provenance& provenance) {
  std::map<Key, std::pair<std::vector<BenchRow>, std::filesystem::path>> runs;
  for (const auto& dir : dirs) {
    const std::filesystem::path csv = dir / "runs.csv";
    const RunsFile file = read_runs_csv(csv);
    if (file.torn) std::fprintf(stderr, "bench-merge: %s ends with a torn line, left out\n", csv.string().c_str());
    std::map<Key, std::vector<BenchRow>> mine;
    for (const BenchRow& r : file.rows) mine[key_of(r)].push_back(r);
    for (auto& [key, rows] : mine) {
      auto [it, fresh] = runs.try_emplace(key, rows, csv);
      if (fresh) continue;
      const auto& [kept, from] = it->second;
      bool same = kept.size() == rows.size();
      for (std::size_t i = 0; same && i < rows.size(); ++i) same = row_result(kept[i]) == row_result(rows[i]);
      if (!same) {
        throw InputError("", fmt::format("conflicting results for scenario {}, planner {}, seed {} in {} and {}",
                                         std::get<0>(key), std::get<1>(key), std::get<2>(key), from.string(),
                                         csv.string()));
      }
    }
  }
  std::vector<BenchRow> rows;
  for (const auto& [key, entry] : runs) rows.insert(rows.end(), entry.first.begin(), entry.first.end());
  sort_rows(rows);
  std::string text = std::string(kRunsHeader) + "\n";
  for (const BenchRow& r : rows) text += format_row(r);
  require_directory(out);
  std::filesystem::create_directories(out);
  write_file_atomic(out / "runs.csv", text);
  write_bench_outputs(out, rows, provenance);
  return rows.size();
}

}  // namespace forage::io
