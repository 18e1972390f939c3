#pragma once
// The subcommands of forage. Each registers itself on the app and returns the action to run
// when it was the one chosen; main() maps exceptions to exit codes.

#include <CLI/CLI.hpp>

#include <functional>

namespace forage::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

/// A usage or input error found after parsing: printed as one line, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Action = std::function<int()>;

Action add_run_command(CLI::App& app);
Action add_validate_command(CLI::App& app);
Action add_plot_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_bench_merge_command(CLI::App& app);
Action add_generate_command(CLI::App& app);
Action add_params_command(CLI::App& app);

}  // namespace forage::cli
