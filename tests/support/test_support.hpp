#pragma once
// Helpers shared by the test suites: paths into the source tree, loading the thesis scenarios,
// running a scenario with a planner and seed, and running the CLI.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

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

/// A fresh, empty temporary directory for one test, removed with everything in it when the
/// object goes, so that test runs do not fill the machine's temporary directory. It is kept (and
/// its path printed) when the test has failed, or when FORAGE_KEEP_TEST_DIRS is set, to look at.
/// Use it as a named object: a path taken from a temporary one would name a removed directory,
/// so the conversions and / are for lvalues only.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("forage-test-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir() { remove(); }

  const std::filesystem::path& path() const& { return path_; }
  operator const std::filesystem::path&() const& { return path_; }
  operator const std::filesystem::path&() const&& = delete;
  std::filesystem::path operator/(const std::filesystem::path& p) const& { return path_ / p; }
  std::filesystem::path operator/(const std::filesystem::path& p) const&& = delete;
  std::string string() const { return path_.string(); }

 private:
  void remove() {
    if (path_.empty()) return;  // moved from
    if (::testing::Test::HasFailure() || std::getenv("FORAGE_KEEP_TEST_DIRS") != nullptr) {
      std::fprintf(stderr, "kept the test's files in %s\n", path_.c_str());
      return;
    }
    std::error_code ec;  // a file the test left read-only is no reason to fail
    std::filesystem::remove_all(path_, ec);
  }

  std::filesystem::path path_;
};

inline TempDir temp_dir(const std::string& name) { return TempDir(name); }

}  // namespace forage::test
