// forage agent: one robot as its own process, on DDS (docs/dds.md).

#include <fmt/format.h>

#include <memory>

#include "dds/dds_options.hpp"

namespace forage::cli {

namespace {

struct AgentOptions {
  DdsCliOptions common;
  std::string robot;
};

int run_agent_command(AgentOptions& opt) {
  std::string text;
  const Scenario scenario = load_dds_scenario(opt.common, text);
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    if (scenario.robots[i].name == opt.robot) {
      dds::run_agent(scenario, i, opt.common.dds);
      return kExitOk;
    }
  }
  throw UsageError(fmt::format("--robot: no robot named '{}' in {}", opt.robot.substr(0, 64), opt.common.scenario));
}

}  // namespace

Action add_agent_command(CLI::App& app) {
  auto opt = std::make_shared<AgentOptions>();
  CLI::App* cmd = app.add_subcommand("agent", "Run one robot of a scenario as its own process over DDS");
  add_dds_options(cmd, opt->common);
  cmd->add_option("--robot", opt->robot, "The robot's name in the scenario")->required();
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return run_agent_command(*opt);
  };
}

}  // namespace forage::cli
