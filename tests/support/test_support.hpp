#pragma once
// Helpers shared by the test suites: paths into the source tree, loading the thesis scenarios,
// running a scenario with a planner and seed, and running the CLI.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "forage/io/scenario_loader.hpp"
#include "forage/sim/simulation.hpp"

namespace forage::test {

inline std::filesystem::path source_dir() { return FORAGE_SOURCE_DIR; }
/// The data from outside the project (maps, benchmarks): ../shared/data beside the source tree.
inline std::filesystem::path shared_data() { return FORAGE_SHARED_DATA; }

inline std::vector<std::filesystem::path> thesis_scenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(source_dir() / "scenarios" / "thesis")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline Scenario thesis(const std::string& name) {
  return io::load_scenario(source_dir() / "scenarios" / "thesis" / (name + ".yaml"));
}

inline std::string thesis_file(const std::string& name) {
  return (source_dir() / "scenarios" / "thesis" / (name + ".yaml")).string();
}

/// A whole file as bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline Scenario with_planner(Scenario s, const std::string& planner, std::uint64_t seed) {
  if (s.planner.name != planner) s.planner = PlannerConfig{.name = planner, .params = {}};
  s.sim.seed = seed;
  validate(s);
  return s;
}

struct CommandResult {
  int status = -1;
  std::string out;  ///< stdout and stderr, merged
};

/// Runs a shell command line and captures its merged output and exit status.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

/// A fresh, empty temporary directory for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("forage-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace forage::test
