#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::cli {

Action add_validate_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "Check scenario files without running them");
  cmd->add_option("files", *files, "Scenario files")->required();
  auto plugins = std::make_shared<std::vector<std::string>>();
  add_plugin_option(cmd, *plugins);
  return [cmd, files, plugins]() {
    if (!*cmd) return -1;
    load_plugins(*plugins);
    int status = kExitOk;
    for (const std::string& f : *files) {
      try {
        (void)io::load_scenario(f);
        fmt::print("{}: ok\n", f);
      } catch (const io::ScenarioError& e) {
        fmt::print(stderr, "{}\n", e.what());
        status = kExitBadInput;
      }
    }
    return status;
  };
}

}  // namespace forage::cli
