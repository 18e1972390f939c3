// forage: the command-line tool. It parses arguments, calls the library and maps errors to exit
// codes: 0 for a completed run whatever its outcome, 2 for bad input or usage, 1 for an
// internal error. Each subcommand lives in its own cmd_*.cpp.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "forage/error.hpp"
#include "forage/io/scenario_loader.hpp"

int main(int argc, char** argv) {
  using namespace forage::cli;
  CLI::App app{"forage: plan and simulate swarms of differential-drive robots in unknown 2-D worlds"};
  app.require_subcommand(1);
  const std::vector<Action> actions = {add_run_command(app), add_validate_command(app), add_plot_command(app),
                                       add_bench_command(app), add_bench_merge_command(app),
                                       add_generate_command(app), add_params_command(app),
#ifdef FORAGE_HAVE_DDS
                                       add_agent_command(app), add_swarm_command(app)
#endif
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    if (const auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
    fmt::print(stderr, "forage: {} (see forage --help)\n", forage::printable_line(msg));
    return kExitBadInput;
  }

  try {
    for (const Action& action : actions) {
      if (const int status = action(); status >= 0) return status;
    }
  } catch (const forage::io::ScenarioError& e) {
    fmt::print(stderr, "{}\n", forage::printable_line(e.what()));
    return kExitBadInput;
  } catch (const forage::InputError& e) {  // an option's value: --out
    fmt::print(stderr, "forage: {}\n", forage::printable_line(e.what()));
    return kExitBadInput;
  } catch (const UsageError& e) {
    fmt::print(stderr, "forage: {}\n", forage::printable_line(e.what()));
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "forage: internal error: {}\n", forage::printable_line(e.what()));
    return kExitInternal;
  }
  return kExitInternal;
}
