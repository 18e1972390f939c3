#include <fmt/format.h>

#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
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
  std::string planner;
  std::uint64_t seed = 0;
  std::string out;
  std::string share;
  std::string sensor;               // omni | lidar[KEY=VALUE,...]
  std::vector<std::string> params;  // KEY=VALUE
};

/// CPU time of this process [s], whatever else the machine is doing.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int run(const RunOptions& opt, bool seed_given) {
  const std::string text = io::read_text_file(opt.scenario, io::kMaxScenarioBytes);
  Scenario scenario = io::parse_scenario(text, opt.scenario);
  // Another planner's parameters do not apply: it runs with its defaults, then the overrides.
  std::vector<std::pair<std::string, double>> overrides;
  for (const std::string& kv : opt.params) {
    try {
      const PlannerVariant v = parse_planner_variant("p[" + kv + "]", "--param");
      overrides.push_back(v.params.at(0));
    } catch (const InputError& e) {
      throw UsageError(std::string("--param: ") + e.what());
    }
  }
  scenario.planner = apply_planner(scenario.planner, opt.planner, overrides);
  if (seed_given) scenario.sim.seed = opt.seed;
  if (!opt.share.empty()) scenario.swarm.share = opt.share == "on";
  if (!opt.sensor.empty()) {
    try {
      scenario.sensor = io::parse_sensor_spec(opt.sensor, scenario.sensor);
    } catch (const InputError& e) {
      throw UsageError(e.field() + ": " + e.what());
    }
  }
  try {
    validate(scenario);
  } catch (const InputError& e) {
    std::string where = e.field() == "planner.name" ? "--planner" : e.field();
    if (!opt.sensor.empty() && e.field().starts_with("sensor.")) where = "--sensor " + e.field().substr(7);
    for (const auto& [key, value] : overrides) {
      if (e.field() == "planner." + key) where = "--param " + key;
    }
    throw io::ScenarioError(opt.scenario, where, 0, 0, e.what());
  }

  // The scenario's name chooses only a directory under out/, never a path.
  const std::filesystem::path out = !opt.out_given
                                        ? std::filesystem::path("out") / io::path_component(scenario.name)
                                        : std::filesystem::path(opt.out);
  // An output directory that cannot be made or replaced is a usage error, found before the run.
  io::RunDirectory run_dir(out);
  const double cpu0 = cpu_seconds();
  Simulation sim(scenario);
  const Trace& trace = sim.run();
  const RunSummary summary = summarize(scenario, trace, cpu_seconds() - cpu0);
  io::write_run_directory(run_dir, text, scenario, trace, summary);

  std::string outcome;
  for (const auto& r : summary.robots) {
    outcome += fmt::format("{}{} {} {:.1f}s", outcome.empty() ? "" : ", ", r.name, to_string(r.status), r.time);
  }
  fmt::print("{} [{} seed {}]: {} -> {}\n", scenario.name, scenario.planner.name, scenario.sim.seed, outcome,
             out.string());
  return kExitOk;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one scenario and write its results");
  cmd->add_option("scenario", opt->scenario, "Scenario file (YAML)")->required();
  std::string planners;
  for (std::string_view n : planner_names()) planners += (planners.empty() ? "" : "|") + std::string(n);
  cmd->add_option("--planner", opt->planner, "Planner, overriding the file: " + planners);
  cmd->add_option("--seed", opt->seed, "Random seed, overriding the file")->check(seed_validator());
  cmd->add_option("--param", opt->params, "KEY=VALUE: a planner parameter, over the file's (repeatable)");
  cmd->add_option("--out", opt->out, "Output directory (default out/<scenario name>)");
  cmd->add_option("--sensor", opt->sensor,
                  "Sensor, overriding the file: omni, or lidar[KEY=VALUE,...] with keys fov, rays, range, "
                  "range_min, noise, dropout (e.g. lidar[fov=4.71,rays=720,noise=0.01])");
  cmd->add_option("--share", opt->share, "Share virtual obstacles: on|off, overriding the file")
      ->check(CLI::IsMember({"on", "off"}));
  return [cmd, opt]() {
    if (!*cmd) return -1;
    opt->out_given = cmd->count("--out") > 0;
    return run(*opt, cmd->count("--seed") > 0);
  };
}

}  // namespace forage::cli
