#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "forage/io/cpu_time.hpp"
#include "forage/io/parallel_executor.hpp"
#include "forage/io/provenance.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/planning/registry.hpp"
#include "forage/sim/simulation.hpp"

namespace forage::cli {

namespace {

struct RunOptions {
  std::string scenario;
  bool out_given = false;  ///< --out was on the command line, maybe as ""
  ScenarioOverrides overrides;
  std::string out;
  std::string scan;  ///< --scan ROBOT: the map shows its last scan
  std::optional<std::size_t> record_every;  ///< --record-every N; none = the simulation's default
  int threads = 0;  ///< --threads N; 0 = one per core
};

/// A scan kept every half second of the run (up to ten robots): the viewer plays them and the map
/// draws the last. A 720-ray scan is about 4 KB of scans.csv.
constexpr double kScanPeriod = 0.5;  // [s]

/// Steps sim to its end. On a terminal, a line on stderr, redrawn once a second, says how far
/// the run has come (its time, the robots that have ended, how much faster than real time) and
/// is cleared at the end; into a pipe or a file nothing, so the outcome stays the one line.
const Trace& run_showing_progress(Simulation& sim) {
  if (::isatty(2) != 1) return sim.run();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto shown = start;
  bool any = false;
  const std::size_t robots = sim.trace().robots.size();
  while (sim.step()) {
    const auto now = Clock::now();
    if (now - shown < std::chrono::seconds(1)) continue;
    shown = now;
    std::size_t ended = 0;
    for (const RobotTrace& r : sim.trace().robots) ended += r.status != RobotStatus::Running ? 1 : 0;
    const double wall = std::chrono::duration<double>(now - start).count();
    fmt::print(stderr, "\rforage run: {:.1f} of {:.1f} s, {} of {} robots ended, {:.1f}x real time ", sim.time(),
               sim.scenario().sim.max_time, ended, robots, sim.time() / wall);
    std::fflush(stderr);
    any = true;
  }
  if (any) fmt::print(stderr, "\r\033[K");
  return sim.trace();
}

int run(const RunOptions& opt) {
  std::string text;
  const Scenario scenario = load_scenario(opt.scenario, opt.overrides, text);
  const bool lidar = scenario.sensor.model == SensorModel::Lidar;
  if (!opt.scan.empty()) {
    // Found before the run, not after it.
    const auto& robots = scenario.robots;
    if (std::none_of(robots.begin(), robots.end(), [&](const RobotSpec& r) { return r.name == opt.scan; })) {
      throw UsageError("--scan: no robot named '" + opt.scan.substr(0, 60) + "' in " + opt.scenario);
    }
    if (!lidar) throw UsageError("--scan " + opt.scan.substr(0, 60) + ": the sensor is omni; a scan is the lidar's (--sensor)");
  }

  // The scenario's name chooses only a directory under out/, never a path.
  const std::filesystem::path out = !opt.out_given
                                        ? std::filesystem::path("out") / io::path_component(scenario.name)
                                        : std::filesystem::path(opt.out);
  // An output directory that cannot be made or replaced is a usage error, found before the run.
  io::RunDirectory run_dir(out);
  const double cpu0 = io::process_cpu_seconds();
  // A swarm keeps them less often, one period more each ten robots, so that scans.csv grows with
  // the run's length and not with the swarm: at most 20 scans a second of the run in all.
  const std::size_t tens = (scenario.robots.size() + 9) / 10;
  const auto scan_every = tens * static_cast<std::size_t>(std::max(1.0, std::round(kScanPeriod / scenario.sim.dt)));
  // The robots' steps on every core: any executor gives the same bytes (docs/architecture.md).
  const auto executor = io::make_parallel_executor(opt.threads);
  Simulation sim(scenario, nullptr,
                 {.executor = executor.get(), .record_every = opt.record_every, .scan_every = lidar ? scan_every : 0});
  const Trace& trace = run_showing_progress(sim);
  const RunSummary summary = summarize(scenario, trace, io::process_cpu_seconds() - cpu0);
  // What each robot with a memory believed at the end: forage plot --memory draws it.
  const std::vector<RobotMemory> memories = sim.memories();
  io::write_run_directory(run_dir, text, scenario, trace, summary,
                          {.command = io::command_line(), .machine = io::machine_description()},
                          {.memories = memories, .scan_robot = opt.scan, .executor = executor.get()});

  print_outcome(scenario, summary, out.string());
  return kExitOk;
}

}  // namespace

void print_outcome(const Scenario& scenario, const RunSummary& summary, const std::string& out) {
  std::string outcome;
  if (summary.robots.size() <= kSwarmReportRobots) {
    for (const auto& r : summary.robots) {
      outcome += fmt::format("{}{} {} {:.1f}s", outcome.empty() ? "" : ", ", r.name, to_string(r.status), r.time);
    }
  } else {
    // A swarm's line counts its robots by status, collisions first, not one entry a robot
    // (summary.json has those).
    outcome = fmt::format("{} robots", summary.robots.size());
    for (const RobotStatus status : kStatusReportOrder) {
      std::size_t n = 0;
      double last = 0.0;
      for (const auto& r : summary.robots) {
        if (r.status != status) continue;
        ++n;
        last = std::max(last, r.time);
      }
      if (n == 0) continue;
      outcome += fmt::format(", {} {}", n, to_string(status));
      if (status == RobotStatus::Reached) outcome += fmt::format(" (the last at {:.1f}s)", last);
    }
  }
  fmt::print("{} [{} seed {}]: {} -> {}\n", scenario.name, scenario.planner.name, scenario.sim.seed, outcome, out);
}

Scenario load_scenario(const std::string& path, const ScenarioOverrides& opt, std::string& text) {
  load_plugins(opt.plugins);
  text = io::read_text_file(path, io::kMaxScenarioBytes);
  io::RunOverrides overrides{.planner = opt.planner};
  for (const std::string& kv : opt.params) {
    try {
      const PlannerVariant v = parse_planner_variant("p[" + kv + "]", "--param");
      overrides.params.push_back(v.params.at(0));
    } catch (const InputError& e) {
      throw UsageError(std::string("--param: ") + e.what());
    }
  }
  overrides.seed = opt.seed;
  if (!opt.share.empty()) overrides.share = opt.share == "on";
  overrides.sensor = opt.sensor;
  return io::with_overrides(io::parse_scenario(text, path), overrides, path);
}

void add_override_options(CLI::App* cmd, ScenarioOverrides& opt) {
  std::string planners;
  for (std::string_view n : planner_names()) planners += (planners.empty() ? "" : "|") + std::string(n);
  cmd->add_option("--planner", opt.planner, "Planner, overriding the file: " + planners);
  cmd->add_option("--seed", opt.seed, "Random seed, overriding the file")->check(seed_validator());
  cmd->add_option("--param", opt.params, "KEY=VALUE: a planner parameter, over the file's (repeatable)");
  cmd->add_option("--share", opt.share, "Share virtual obstacles: on|off, overriding the file")
      ->check(CLI::IsMember({"on", "off"}));
  add_sensor_option(cmd, opt.sensor);
  add_plugin_option(cmd, opt.plugins);
}

Action add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one scenario and write its results");
  cmd->add_option("scenario", opt->scenario, "Scenario file (YAML)")->required();
  add_override_options(cmd, opt->overrides);
  cmd->add_option("--out", opt->out, "Output directory (default out/<scenario name>)");
  cmd->add_option("--scan", opt->scan, "ROBOT: the map shows that robot's last lidar scan (lidar runs)");
  cmd->add_option("--record-every", opt->record_every,
                  fmt::format("N: keep every N-th tick in trajectory.csv, 0 = only each robot's start and end "
                              "(default 1, or what keeps a large swarm within {} samples)",
                              kDefaultMaxSamples))
      ->check(decimal_validator(1000000000, "TICKS"));
  cmd->add_option("--threads", opt->threads,
                  "Worker threads for the robots' steps and for writing the files (default one per core); the "
                  "results are the same for any N")
      ->check(CLI::Range(1, 1024));
  return [cmd, opt]() {
    if (!*cmd) return -1;
    opt->out_given = cmd->count("--out") > 0;
    return run(*opt);
  };
}

}  // namespace forage::cli
