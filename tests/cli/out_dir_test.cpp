// Issue 11.5: output directories are complete or absent, never a mix of two runs, never a path
// the scenario's name chose, and a bad --out is exit status 2 before any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "forage/io/run_writers.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

namespace fs = std::filesystem;
const std::string kForage = FORAGE_BINARY;
using test::thesis_file;

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Nothing in dir whose name holds ".tmp." or ".old.".
void expect_no_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << e.path();
    EXPECT_EQ(name.find(".old."), std::string::npos) << e.path();
  }
}

TEST(OutDir, ARerunReplacesTheEarlierRunWhole) {
  const auto dir = test::temp_dir("rerun");
  const auto out = dir / "r";
  ASSERT_EQ(test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --planner apf --out " + out.string()).status, 0);
  // What a killed writer leaves: a temporary beside the run and one inside it, of a dead PID.
  fs::create_directories(dir / ".r.tmp.999999999");
  std::ofstream(out / "viewer.html.tmp.999999999") << "<html";
  std::ofstream(dir / "notes.tmp.999999999") << "mine";  // not forage's: left alone
  const auto r = test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --planner bug2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(test::slurp(dir / "notes.tmp.999999999"), "mine");
  fs::remove(dir / "notes.tmp.999999999");
  EXPECT_EQ(nlohmann::json::parse(test::slurp(out / "summary.json"))["planner"], "bug2");
  EXPECT_NE(test::slurp(out / "trajectory.csv").find("follow"), std::string::npos);  // bug2's modes, not apf's
  expect_no_temporaries(dir);
  // forage plot into the run directory cleans a killed plot's temporaries too.
  std::ofstream(out / "map.svg.tmp.999999999") << "<svg";
  ASSERT_EQ(test::run_command(kForage + " plot " + out.string() + " --only map").status, 0);
  expect_no_temporaries(dir);
}

TEST(OutDir, AnUncommittedRunLeavesNothing) {
  const auto dir = test::temp_dir("uncommitted");
  {
    io::RunDirectory run(dir / "a" / "b" / "r");
    std::ofstream(run.staging() / "trajectory.csv") << "robot\n";
  }  // as when the run throws before commit
  EXPECT_FALSE(fs::exists(dir / "a"));
  expect_no_temporaries(dir);
  // An earlier run stays as it was.
  fs::create_directories(dir / "r");
  std::ofstream(dir / "r" / "summary.json") << "{}";
  { io::RunDirectory run(dir / "r"); }
  EXPECT_EQ(test::slurp(dir / "r" / "summary.json"), "{}");
}

TEST(OutDir, ADirectoryWithOtherFilesIsNeverReplaced) {
  const auto dir = test::temp_dir("foreign");
  std::ofstream(dir / "notes.txt") << "mine";
  const auto r = test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("holds 'notes.txt', which no run writes"), std::string::npos) << r.out;
  EXPECT_EQ(test::slurp(dir / "notes.txt"), "mine");
}

TEST(OutDir, AnUnwritableOutIsAnErrorBeforeTheRun) {
  // Root writes anywhere: as root, run forage as nobody (util-linux's setpriv).
  std::string as_user;
  if (::geteuid() == 0) {
    if (test::run_command("command -v setpriv").status != 0) GTEST_SKIP() << "root, and no setpriv";
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    if (test::run_command(as_user + kForage + " validate " + thesis_file("s1-one-static")).status != 0) {
      GTEST_SKIP() << "root, and nobody cannot run this build's forage";
    }
  }
  const auto dir = test::temp_dir("readonly");
  fs::create_directories(dir / "r");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::others_read | fs::perms::others_exec);
  const auto r = test::run_command(as_user + kForage + " run " + thesis_file("s1-one-static") + " --out " + (dir / "r").string());
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(": cannot be replaced: Permission denied"), std::string::npos) << r.out;
}

TEST(OutDir, TheNameChoosesOnlyADirectoryUnderOut) {
  EXPECT_EQ(io::path_component("/tmp/x"), "_tmp_x");
  EXPECT_EQ(io::path_component(".."), "_.");
  EXPECT_EQ(io::path_component(".hidden"), "_hidden");
  EXPECT_EQ(io::path_component(""), "run");
  EXPECT_EQ(io::path_component("a b\x1b\xc3\xa9"), "a_b___");
  EXPECT_EQ(io::path_component(std::string(500, 'n')), std::string(100, 'n'));
  EXPECT_EQ(io::path_component("s2-u-shape.v1"), "s2-u-shape.v1");

  const auto dir = test::temp_dir("name");
  const std::string text = test::slurp(thesis_file("s1-one-static"));
  const auto at = text.find("name:");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(dir / "s.yaml") << text.substr(0, at) << "name: ../" << dir.path().filename().string() << "-up\n"
                                << text.substr(text.find('\n', at) + 1);
  const auto r = test::run_command("cd " + dir.string() + " && " + kForage + " run s.yaml --planner apf");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "out" / ("_._" + dir.path().filename().string() + "-up") / "summary.json")) << r.out;
  EXPECT_FALSE(fs::exists(dir.path().parent_path() / (dir.path().filename().string() + "-up")));
}

TEST(OutDir, BadOutOfEveryCommandIsExitTwo) {
  const auto dir = test::temp_dir("badout");
  const std::string scenario = thesis_file("s1-one-static");
  const std::string commands[] = {
      "run " + scenario + " --out ''",
      "run " + scenario + " --out /proc/self/x",
      "bench --scenarios " + scenario + " --planners apf --seeds 1 --quiet --out ''",
      "bench --scenarios " + scenario + " --planners apf --seeds 1 --quiet --out /proc/self/x",
      "bench-merge " + dir.string() + " --out ''",
      "bench-merge " + dir.string() + " --out /proc/self/x",
      "generate forest --seed 1 --out ''",
      "generate forest --seed 1 --out /proc/self/x",
      "generate forest --seed 1 --out " + (dir / "missing" / "x.yaml").string(),
      "generate forest --seed 1 --out " + dir.string(),
  };
  for (const std::string& c : commands) {
    const auto r = test::run_command(kForage + " " + c);
    EXPECT_EQ(r.status, 2) << c << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << c << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

}  // namespace
}  // namespace forage
