#pragma once
// The options forage agent and forage swarm share.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "commands.hpp"
#include "forage/dds/swarm.hpp"

namespace forage::cli {

struct DdsCliOptions {
  std::string scenario;
  ScenarioOverrides overrides;
  dds::DdsOptions dds;
  std::string clock = "lockstep";
  std::optional<double> latency;
};

inline void add_dds_options(CLI::App* cmd, DdsCliOptions& opt) {
  cmd->add_option("scenario", opt.scenario, "Scenario file (YAML)")->required();
  add_override_options(cmd, opt.overrides);
  cmd->add_option("--domain", opt.dds.domain, "DDS domain id; processes see only their own domain")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--clock", opt.clock, "lockstep: tick by tick, deterministic; realtime: at wall-clock rate")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  cmd->add_option("--latency", opt.latency, "Seconds before another robot receives a shared item, over swarm.latency")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--lost-timeout", opt.dds.lost_timeout, "Seconds of silence after which a robot is lost")
      ->check(CLI::Range(0.1, 3600.0));
}

/// The scenario with the overrides, as every process of a run must read it.
inline Scenario load_dds_scenario(DdsCliOptions& opt, std::string& text) {
  opt.dds.clock = opt.clock == "realtime" ? dds::ClockMode::Realtime : dds::ClockMode::Lockstep;
  Scenario scenario = load_scenario(opt.scenario, opt.overrides, text);
  if (opt.latency) scenario.swarm.latency = *opt.latency;
  return scenario;
}

}  // namespace forage::cli
