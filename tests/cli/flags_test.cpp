// Issue 11.8: a --seed is read as in the file: decimal, at most 2^64 - 1. And the other flags of a run.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace forage {
namespace {

const std::string kForage = FORAGE_BINARY;

TEST(Flags, SeedIsADecimalUint64) {
  const auto dir = test::temp_dir("seed");
  const std::string run = kForage + " run " + test::thesis_file("s1-one-static") + " --planner apf --out " +
                          (dir / "r").string() + " --seed ";
  for (const char* bad : {"0x10", "18446744073709551616", "-1", "1e3", "' 1'", "''"}) {
    const auto r = test::run_command(run + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  const auto r = test::run_command(run + "18446744073709551615");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("seed 18446744073709551615"), std::string::npos) << r.out;
  EXPECT_EQ(test::run_command(kForage + " generate forest --seed 0x1 --out " + (dir / "g.yaml").string()).status, 2);
}

TEST(Flags, ASensorOverrideIsRunAndRecorded) {
  const auto dir = test::temp_dir("sensor-flag");
  const std::string file = test::thesis_file("s1-one-static");
  const std::string run = kForage + " run " + file + " --out " + (dir / "r").string() + " --sensor ";
  // A spec that does not parse is the option's fault; a value validate() refuses names the key.
  auto bad = test::run_command(run + "'lidar[fov=x]'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "forage: --sensor fov: must be a finite number, got 'x'\n");
  bad = test::run_command(run + "'lidar[fov=9]'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, file + ": --sensor fov: must be in (0, 2 pi] radians, got 9\n");
  bad = test::run_command(run + "sonar");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "forage: --sensor: must be omni or lidar[KEY=VALUE,...], got 'sonar'\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "r"));
  // Run: summary.json and scenario.yaml record the sensor as run, and scenario.yaml runs it again.
  const auto r = test::run_command(run + "'lidar[fov=3.14,rays=90,dropout=0.1]'");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string summary = test::slurp(dir / "r" / "summary.json");
  EXPECT_NE(summary.find("\"spec\": \"lidar[fov=3.14,rays=90,dropout=0.1]\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"model\": \"lidar\""), std::string::npos) << summary;
  const std::string yaml = test::slurp(dir / "r" / "scenario.yaml");
  EXPECT_NE(yaml.find("model: lidar"), std::string::npos) << yaml;
  const auto again = test::run_command(kForage + " run " + (dir / "r" / "scenario.yaml").string() + " --out " +
                                       (dir / "again").string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(test::slurp(dir / "again" / "trajectory.csv"), test::slurp(dir / "r" / "trajectory.csv"));
  // The default is the file's omni, as summary.json says.
  const auto omni = test::run_command(kForage + " run " + file + " --out " + (dir / "omni").string());
  ASSERT_EQ(omni.status, 0) << omni.out;
  EXPECT_NE(test::slurp(dir / "omni" / "summary.json").find("\"spec\": \"omni\""), std::string::npos);
  EXPECT_NE(test::slurp(dir / "omni" / "trajectory.csv"), test::slurp(dir / "r" / "trajectory.csv"));
}

// forage run --threads N: the robots' steps on N workers, the same bytes for any N.
TEST(Flags, ThreadsChangeNoByteOfARun) {
  const auto dir = test::temp_dir("threads");
  const std::string run = kForage + " run " + test::thesis_file("swarm-sharing") + " --out ";
  for (const char* n : {"1", "2", "3"}) {
    const auto r = test::run_command(run + (dir / n).string() + " --threads " + n);
    ASSERT_EQ(r.status, 0) << r.out;
  }
  const std::string one = test::slurp(dir / "1" / "trajectory.csv");
  EXPECT_GT(std::count(one.begin(), one.end(), '\n'), 1000);
  EXPECT_EQ(test::slurp(dir / "2" / "trajectory.csv"), one);
  EXPECT_EQ(test::slurp(dir / "3" / "trajectory.csv"), one);
  for (const char* bad : {"0", "x", "1025", "''"}) {
    const auto r = test::run_command(run + (dir / "bad").string() + " --threads " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find("--threads"), std::string::npos) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

}  // namespace
}  // namespace forage
