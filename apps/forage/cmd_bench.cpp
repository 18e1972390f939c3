#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "commands.hpp"
#include "forage/io/bench.hpp"
#include "forage/io/provenance.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/planning/registry.hpp"
#include "forage/world/scenario.hpp"

namespace forage::cli {

namespace {

/// Bad values of our own flags are usage errors (exit 2); scenario errors keep their own form.
template <class F>
auto as_usage(F&& f) {
  try {
    return f();
  } catch (const io::ScenarioError&) {
    throw;
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

struct BenchArgs {
  std::vector<std::string> scenarios;
  std::string scen;
  std::string tasks;
  std::size_t swarm = 1;
  std::string planners;
  std::string seeds = "1-100";
  int threads = 0;
  std::string shard = "0/1";
  std::string out;
  std::string sensor;
  bool quiet = false;
  std::vector<std::string> plugins;
};

int bench(const BenchArgs& a) {
  load_plugins(a.plugins);
  io::BenchOptions options;
  options.scenarios = io::expand_scenario_paths(a.scenarios);
  if (!a.scen.empty()) {
    io::ScenSource source{.file = a.scen, .swarm = a.swarm};
    if (!a.tasks.empty()) std::tie(source.first, source.last) = as_usage([&] { return io::parse_tasks(a.tasks); });
    options.scen.push_back(source);
  } else if (!a.tasks.empty() || a.swarm != 1) {
    throw UsageError("--tasks and --swarm go with --scen");
  }
  if (options.scenarios.empty() && options.scen.empty()) throw UsageError("give --scenarios or --scen");
  if (a.planners.empty()) {
    for (std::string_view p : planner_names()) options.planners.emplace_back(p);
  } else {
    options.planners = split_planner_list(a.planners);
  }
  options.seeds = as_usage([&] { return io::parse_seeds(a.seeds); });
  options.shard = as_usage([&] { return io::parse_shard(a.shard); });
  options.threads = a.threads;
  options.out = a.out;
  options.sensor = a.sensor;
  io::require_writable_directory(options.out);
  options.quiet = a.quiet;
  options.provenance = {.command = io::command_line(), .machine = io::machine_description()};
  const io::BenchSummary s = as_usage([&] { return io::run_bench(options); });
  fmt::print("bench: {} runs in {:.1f} s ({} of {} already recorded); {} rows -> {}\n", s.ran, s.seconds, s.recorded,
             s.combinations, s.rows, (options.out / "report.md").string());
  return kExitOk;
}

}  // namespace

Action add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Run every scenario x planner x seed in parallel, with a report");
  cmd->add_option("--scenarios", a->scenarios, "Scenario files, or directories of *.yaml");
  cmd->add_option("--scen", a->scen, "A MovingAI .scen file: each task a robot from cell centre to cell centre");
  cmd->add_option("--tasks", a->tasks, "With --scen: the tasks A-B (0-based, inclusive; default all)");
  cmd->add_option("--swarm", a->swarm, "With --scen: N consecutive tasks as one run of N robots (default 1)")
      ->check(CLI::Range(std::size_t{1}, kMaxRobots));
  std::string planners;
  for (std::string_view n : planner_names()) planners += (planners.empty() ? "" : ",") + std::string(n);
  cmd->add_option("--planners", a->planners,
                  "Comma-separated planners, each NAME or a variant NAME[KEY=VALUE,...] (default " + planners + ")");
  cmd->add_option("--seeds", a->seeds, "Seeds: N, A-B, or a comma-separated list of them (default 1-100)");
  cmd->add_option("--threads", a->threads, "Worker threads (default one per core)")->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", a->shard, "Run only the combinations whose index is I mod K (default 0/1)");
  cmd->add_option("--out", a->out, "Output directory; an existing one is resumed")->required();
  add_sensor_option(cmd, a->sensor);
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  add_plugin_option(cmd, a->plugins);
  return [cmd, a]() { return *cmd ? bench(*a) : -1; };
}

Action add_bench_merge_command(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("bench-merge", "Merge the outputs of bench shards into one report");
  cmd->add_option("dirs", *dirs, "Bench output directories")->required();
  cmd->add_option("--out", *out, "Output directory for the merged runs.csv, report.md and chart")->required();
  return [cmd, dirs, out]() {
    if (!*cmd) return -1;
    const std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
    io::require_writable_directory(*out);
    const std::size_t rows = as_usage([&] {
      return io::merge_bench(paths, *out, {.command = io::command_line(), .machine = io::machine_description()});
    });
    fmt::print("bench-merge: {} rows from {} directories -> {}\n", rows, paths.size(),
               (std::filesystem::path(*out) / "report.md").string());
    return kExitOk;
  };
}

}  // namespace forage::cli
