// forage params [PLANNER] [--scenario FILE]: every parameter of a planner, its unit, range, the
// rule of its default and the default resolved for the scenario's robot and sensor (the
// reference robot without a scenario), or the value the file gives.

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/planning/registry.hpp"

namespace forage::cli {

namespace {

struct ParamsOptions {
  std::string planner;
  std::string scenario;
  std::vector<std::string> plugins;
};

std::string range_text(const ParamInfo& p) {
  const std::string lo = (p.lo_open ? "> " : ">= ") + param_number(p.lo);
  if (std::isinf(p.hi)) return lo;
  return (p.lo_open ? "(" : "[") + param_number(p.lo) + ", " + param_number(p.hi) + "]";
}

int params(const ParamsOptions& opt) {
  load_plugins(opt.plugins);
  Scale scale;
  PlannerConfig file;
  std::optional<Scenario> scenario;
  std::string for_what = "the reference robot (radius 0.5 m, wheel base 0.5 m, 2 m/s, 4 m/s^2, 15 m sensor, dt 0.05 s)";
  if (!opt.scenario.empty()) {
    scenario = io::load_scenario(opt.scenario);
    const Scenario& s = *scenario;
    scale = scale_of(s);
    file = s.planner;
    for_what = fmt::format("{} (radius {:g} m, wheel base {:g} m, {:g} m/s, {:g} m/s^2, {:g} m sensor, dt {:g} s)",
                           opt.scenario, scale.radius, scale.wheel_base, scale.max_speed, scale.max_accel,
                           scale.sensor_range, scale.dt);
  }
  std::vector<std::string> names;
  if (!opt.planner.empty()) {
    names.push_back(opt.planner);
  } else {
    for (std::string_view n : planner_names()) names.emplace_back(n);
  }
  fmt::print("# Planner parameters for {}\n", for_what);
  for (const std::string& name : names) {
    // The file's values apply to the file's planner only, as in `forage run --planner`.
    const PlannerConfig config = apply_planner(file, name, {});
    std::vector<ParamInfo> table;
    try {
      table = planner_params(config, scale);
    } catch (const InputError& e) {
      if (e.field() == "planner.name") throw UsageError(std::string("params: ") + e.what());
      throw io::ScenarioError(opt.scenario, e.field(), 0, 0, e.what());
    }
    fmt::print("\n{}\n", name);
    fmt::print("  {:<18} {:>12} {:<9} {:<18} {:<34} {}\n", "key", "value", "unit", "range", "default", "meaning");
    for (const ParamInfo& p : table) {
      const std::string source = p.given ? "given in the file" : (p.rule.empty() ? "fixed" : p.rule);
      fmt::print("  {:<18} {:>12} {:<9} {:<18} {:<34} {}\n", p.key, param_number(p.value), p.unit, range_text(p),
                 source, p.doc);
    }
  }
  if (scenario) {
    fmt::print("\nsim.goal_tolerance {:g} m ({})\n", scenario->goal_tolerance(),
               scenario->sim.goal_tolerance ? "given in the file" : "default 4·radius");
  }
  return kExitOk;
}

}  // namespace

Action add_params_command(CLI::App& app) {
  auto opt = std::make_shared<ParamsOptions>();
  CLI::App* cmd = app.add_subcommand("params", "List planner parameters: unit, range and the default for a robot");
  cmd->add_option("planner", opt->planner, "Planner (default: every planner)");
  cmd->add_option("--scenario", opt->scenario, "Resolve the defaults for this scenario's robot and sensor");
  add_plugin_option(cmd, opt->plugins);
  return [cmd, opt]() { return *cmd ? params(*opt) : -1; };
}

}  // namespace forage::cli
