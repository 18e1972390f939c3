#pragma once
// The subcommands of forage. Each registers itself on the app and returns the action to run
// when it was the one chosen; main() maps exceptions to exit codes.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "forage/io/plugin_loader.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/world/scenario.hpp"

namespace forage::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

/// A usage or input error found after parsing: printed as one line, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A decimal integer from 0 to most, as written: no sign, no hex, no exponent, no space. CLI11
/// alone would take hexadecimal and wrap larger numbers.
inline CLI::Validator decimal_validator(std::uint64_t most, std::string name) {
  return CLI::Validator(
      [most](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || v > most) {
          return "must be a decimal integer from 0 to " + std::to_string(most) + ", got '" + text.substr(0, 40) + "'";
        }
        return {};
      },
      std::move(name));
}

/// A seed as in the file (docs/scenario_format.md, "integer"): decimal digits only, at most
/// 18446744073709551615.
inline CLI::Validator seed_validator() { return decimal_validator(UINT64_MAX, "UINT64"); }

/// `--plugin FILE`, repeatable: planner plugins to load before the command runs.
inline void add_plugin_option(CLI::App* cmd, std::vector<std::string>& plugins) {
  cmd->add_option("--plugin", plugins, "A planner plugin (.so) to load first (repeatable; docs/plugins.md)");
}

inline void load_plugins(const std::vector<std::string>& plugins) {
  for (const std::string& p : plugins) io::load_plugin(p);
}

using Action = std::function<int()>;

/// What a command may change of a scenario file.
struct ScenarioOverrides {
  std::string planner;
  std::optional<std::uint64_t> seed;
  std::string share;                // "", on, off
  std::string sensor;               // "", omni, lidar[KEY=VALUE,...] (io::parse_sensor_spec)
  std::vector<std::string> params;  // KEY=VALUE
  std::vector<std::string> plugins;  // loaded before the scenario is read
};
/// `--sensor SPEC`: the sensor over the file's, as run, bench, agent and swarm all take it.
inline void add_sensor_option(CLI::App* cmd, std::string& sensor) {
  cmd->add_option("--sensor", sensor,
                  "Sensor, overriding the file: omni, or lidar[KEY=VALUE,...] with keys fov, rays, range, "
                  "range_min, noise, dropout (e.g. lidar[fov=4.71,rays=720,noise=0.01])");
}
/// --planner, --seed, --param, --share, --sensor, --plugin.
void add_override_options(CLI::App* cmd, ScenarioOverrides& opt);
/// Reads a scenario file into text, applies the overrides and validates it; bad input throws
/// io::ScenarioError or UsageError.
Scenario load_scenario(const std::string& path, const ScenarioOverrides& opt, std::string& text);
/// The line a finished run prints: every robot's outcome (beyond kSwarmReportRobots, the count
/// of each status) and where the run directory is.
void print_outcome(const Scenario& scenario, const RunSummary& summary, const std::string& out);

Action add_run_command(CLI::App& app);
Action add_validate_command(CLI::App& app);
Action add_plot_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_bench_merge_command(CLI::App& app);
Action add_generate_command(CLI::App& app);
Action add_params_command(CLI::App& app);
#ifdef FORAGE_HAVE_DDS
Action add_agent_command(CLI::App& app);  // dds/cmd_agent.cpp
Action add_swarm_command(CLI::App& app);  // dds/cmd_swarm.cpp
#endif

}  // namespace forage::cli
