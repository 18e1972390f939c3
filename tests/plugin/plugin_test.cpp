// Loading planner plugins: a good one adds its planner to this process's registry, once; a
// plugin built for another forage, a library that is no plugin, and a taken name are refused
// with one line naming the file.

#include <gtest/gtest.h>

#include <algorithm>

#include "forage/error.hpp"
#include "forage/io/plugin_loader.hpp"
#include "forage/planning/registry.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

std::string load_error(const std::string& path) {
  try {
    io::load_plugin(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--plugin");
    return e.what();
  }
  return "";
}

bool registered(std::string_view name) {
  const auto names = planner_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(Plugin, AddsItsPlannerOnce) {
  io::load_plugin(PLUGIN_GOOD);
  EXPECT_TRUE(registered("apf_plugin"));
  io::load_plugin(PLUGIN_GOOD);  // again: no "already registered"
  // The plugin's planner drives as the built-in it wraps.
  Scenario s = test::thesis("s1-one-static");
  s.planner = {.name = "apf", .params = {}};
  Simulation a(s);
  const Trace& ta = a.run();
  s.planner.name = "apf_plugin";
  Simulation b(s);
  const Trace& tb = b.run();
  ASSERT_EQ(ta.robots[0].samples.size(), tb.robots[0].samples.size());
  EXPECT_EQ(ta.robots[0].samples.back().pose.position.x, tb.robots[0].samples.back().pose.position.x);
  EXPECT_EQ(to_string(tb.robots[0].status), "reached");
}

TEST(Plugin, RefusesAnotherBuild) {
  const std::string e = load_error(PLUGIN_FOREIGN);
  EXPECT_NE(e.find("built for another forage or compiler: it has 'forage plugin abi 1, forage 0.0.1, g++ 1.0'"),
            std::string::npos) << e;
  EXPECT_NE(e.find(std::string("--plugin '") + PLUGIN_FOREIGN + "'"), std::string::npos) << e;
}

TEST(Plugin, RefusesATakenName) {
  EXPECT_NE(load_error(PLUGIN_TAKEN).find("planner 'apf' is already registered"), std::string::npos);
}

TEST(Plugin, RefusesWhatIsNoPlugin) {
  EXPECT_NE(load_error("/nonexistent/libnone.so").find("cannot load it"), std::string::npos);
  // A shared library without the entry points: the fixture's own C library will do.
  EXPECT_NE(load_error("libc.so.6").find("not a forage plugin"), std::string::npos);
}

TEST(PluginCli, RunsAndBenchesAPluginPlanner) {
  const auto dir = test::temp_dir("plugin-cli");
  const auto run = test::run_command(std::string(FORAGE_BINARY) + " run " + test::thesis_file("s1-one-static") +
                                     " --plugin " + PLUGIN_GOOD + " --planner apf_plugin --out " +
                                     (dir / "run").string());
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("[apf_plugin seed 1]: r1 reached"), std::string::npos) << run.out;
  const auto bad = test::run_command(std::string(FORAGE_BINARY) + " run " + test::thesis_file("s1-one-static") +
                                     " --plugin " + PLUGIN_FOREIGN + " --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1) << bad.out;
  const auto bench = test::run_command(std::string(FORAGE_BINARY) + " bench --scenarios " +
                                       test::thesis_file("s1-one-static") + " --plugin " + PLUGIN_GOOD +
                                       " --planners 'apf_plugin,apf_plugin[k_att=2]' --seeds 1 --quiet --out " +
                                       (dir / "bench").string());
  EXPECT_EQ(bench.status, 0) << bench.out;
  const std::string runs = test::slurp(dir / "bench" / "runs.csv");
  EXPECT_NE(runs.find("s1-one-static,apf_plugin,1,r1,reached"), std::string::npos) << runs;
  EXPECT_NE(runs.find("s1-one-static,apf_plugin[k_att=2],1,r1,reached"), std::string::npos) << runs;
}

}  // namespace
}  // namespace forage
