#pragma once
// The subcommands of forage. Each registers itself on the app and returns the action to run
// when it was the one chosen; main() maps exceptions to exit codes.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "forage/io/plugin_loader.hpp"

namespace forage::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

/// A usage or input error found after parsing: printed as one line, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A seed as in the file (docs/scenario_format.md, "integer"): decimal digits only, at most
/// 18446744073709551615; CLI11 alone would take hexadecimal and wrap larger numbers.
inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
          return "must be a decimal integer from 0 to 18446744073709551615, got '" + text.substr(0, 40) + "'";
        }
        return {};
      },
      "UINT64");
}

/// `--plugin FILE`, repeatable: planner plugins to load before the command runs.
inline void add_plugin_option(CLI::App* cmd, std::vector<std::string>& plugins) {
  cmd->add_option("--plugin", plugins, "A planner plugin (.so) to load first (repeatable; docs/plugins.md)");
}

inline void load_plugins(const std::vector<std::string>& plugins) {
  for (const std::string& p : plugins) io::load_plugin(p);
}

using Action = std::function<int()>;

Action add_run_command(CLI::App& app);
Action add_validate_command(CLI::App& app);
Action add_plot_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_bench_merge_command(CLI::App& app);
Action add_generate_command(CLI::App& app);
Action add_params_command(CLI::App& app);

}  // namespace forage::cli
