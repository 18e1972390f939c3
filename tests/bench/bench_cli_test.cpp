// forage bench and bench-merge end to end: a resumed bench gives the rows of an uninterrupted
// one, two shards merged give the unsharded rows and report, the report agrees with runs.csv,
// and bad flags are one-line usage errors.

#ifdef FORAGE_BINARY

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "forage/io/bench.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

const std::string kForage = FORAGE_BINARY;

using test::slurp;
using test::thesis_file;

// Two scenarios, one of six robots, so that a run is several rows.
const std::string kScenarios = thesis_file("s1-one-static") + " " + thesis_file("swarm-sharing");

test::CommandResult bench(const std::filesystem::path& out, const std::string& extra = "") {
  return test::run_command(kForage + " bench --scenarios " + kScenarios + " --planners apf --seeds 1-6 --threads 2 --out " +
                           out.string() + " " + extra);
}

/// The rows of a runs.csv, as text without cpu_seconds, each with how often it occurs.
std::multiset<std::string> results(const std::filesystem::path& csv) {
  std::multiset<std::string> out;
  for (const io::BenchRow& r : io::read_runs_csv(csv).rows) out.insert(io::row_result(r));
  return out;
}

/// report.md less its command and machine lines: what rows alone decide.
std::string report_body(const std::filesystem::path& md) {
  std::istringstream in(slurp(md));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("- Command:", 0) == 0 || line.rfind("- Machine:", 0) == 0) continue;
    out += line + "\n";
  }
  return out;
}

class BenchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("bench-cli");
    const auto r = bench(*dir_ / "full", "--quiet");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::filesystem::path full() { return *dir_ / "full"; }
  static std::filesystem::path dir() { return *dir_; }

 private:
  static test::TempDir* dir_;
};

test::TempDir* BenchCli::dir_ = nullptr;

TEST_F(BenchCli, WritesEveryRowAndFile) {
  const auto rows = io::read_runs_csv(full() / "runs.csv").rows;
  EXPECT_EQ(rows.size(), 6u * (1u + 6u));  // 6 seeds x (1 + 6 robots)
  for (const char* f : {"runs.csv", "report.md", "success.svg", "success.png"}) {
    EXPECT_TRUE(std::filesystem::exists(full() / f)) << f;
  }
  EXPECT_EQ(slurp(full() / "success.png").substr(1, 3), "PNG");
  for (const auto& r : rows) {
    EXPECT_EQ(r.planner, "apf");
    ASSERT_TRUE(r.optimal_length) << r.scenario << " " << r.robot;
    EXPECT_EQ(r.length_ratio.has_value(), r.status == "reached");
    if (r.length_ratio) {
      EXPECT_NEAR(*r.length_ratio, r.path_length / *r.optimal_length, 1e-5);
    }
  }
}

TEST_F(BenchCli, ReportRatesAgreeWithRunsCsv) {
  // Count the statuses straight from the CSV text, and find each count in the report's table.
  std::map<std::string, std::map<std::string, std::size_t>> counts;  // scenario/planner -> status -> n
  std::istringstream in(slurp(full() / "runs.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.emplace_back();  // getline drops a last empty field
    ASSERT_EQ(f.size(), 19u) << line;  // kRunsHeader's columns
    auto& c = counts[f[0] + " | " + f[1]];
    ++c[f[4]];
    ++c["all"];
  }
  const std::string report = slurp(full() / "report.md");
  ASSERT_EQ(counts.size(), 2u);
  for (const auto& [cell, c] : counts) {
    const std::size_t n = c.at("all");
    std::string expected = "| " + cell + " | 6 | " + std::to_string(n) + " |";
    for (const char* status : {"reached", "collided", "stuck", "timeout", "unreachable"}) {
      const std::size_t k = c.count(status) ? c.at(status) : 0;
      const io::Interval ci = io::wilson_interval(k, n);
      char text[64];
      std::snprintf(text, sizeof text, " %.1f%% [%.1f, %.1f] |", 100.0 * static_cast<double>(k) / static_cast<double>(n),
                    100.0 * ci.lo, 100.0 * ci.hi);
      expected += text;
    }
    EXPECT_NE(report.find(expected), std::string::npos) << expected << "\n" << report;
  }
}

TEST_F(BenchCli, RerunningACompleteBenchRunsNothing) {
  const auto dir2 = dir() / "again";
  std::filesystem::copy(full(), dir2);
  const std::string before = slurp(dir2 / "runs.csv");
  const auto r = bench(dir2, "--quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("bench: 0 runs"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir2 / "runs.csv"), before);
}

TEST_F(BenchCli, AKilledBenchResumesToTheSameRows) {
  // A kill leaves whole runs and at worst a torn last line: keep the header, the first runs,
  // half of the next run (as a torn write of a six-robot run would), and half a line.
  const std::string text = slurp(full() / "runs.csv");
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l + "\n");
  std::size_t cut = 1;
  while (cut < lines.size() && lines[cut].rfind("swarm-sharing", 0) != 0) ++cut;
  cut += 3;  // three of six robots
  ASSERT_LT(cut + 1, lines.size());
  std::string partial;
  for (std::size_t i = 0; i < cut; ++i) partial += lines[i];
  partial += lines[cut].substr(0, lines[cut].size() / 2);
  const auto dir2 = dir() / "resumed";
  std::filesystem::create_directories(dir2);
  std::ofstream(dir2 / "runs.csv", std::ios::binary) << partial;

  const auto r = bench(dir2, "--quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(results(dir2 / "runs.csv"), results(full() / "runs.csv"));
  EXPECT_EQ(report_body(dir2 / "report.md"), report_body(full() / "report.md"));
}

TEST_F(BenchCli, AReallyKilledBenchResumesToTheSameRows) {
  // Killed at a moment nobody chooses: whatever it had written, the rerun completes it to the
  // rows of an uninterrupted bench, each run once.
  const std::string args = " bench --scenarios " + kScenarios + " --planners apf --seeds 1-60 --threads 2 --quiet --out ";
  const auto killed = dir() / "killed";
  const auto whole = dir() / "whole";
  (void)test::run_command("timeout -s KILL 0.3 " + kForage + args + killed.string());
  const auto r = test::run_command(kForage + args + killed.string());
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_EQ(test::run_command(kForage + args + whole.string()).status, 0);
  const auto rows = results(killed / "runs.csv");
  EXPECT_EQ(rows.size(), 60u * 7u);
  EXPECT_EQ(rows, results(whole / "runs.csv"));
}

TEST_F(BenchCli, TwoShardsMergedEqualOneUnshardedBench) {
  const auto d0 = dir() / "shard0";
  const auto d1 = dir() / "shard1";
  ASSERT_EQ(bench(d0, "--shard 0/2 --quiet").status, 0);
  ASSERT_EQ(bench(d1, "--shard 1/2 --quiet").status, 0);
  const auto r0 = results(d0 / "runs.csv");
  const auto r1 = results(d1 / "runs.csv");
  EXPECT_FALSE(r0.empty());
  EXPECT_FALSE(r1.empty());
  for (const auto& row : r0) EXPECT_EQ(r1.count(row), 0u) << "in both shards: " << row;

  const auto merged = dir() / "merged";
  const auto r = test::run_command(kForage + " bench-merge " + d0.string() + " " + d1.string() + " --out " +
                                   merged.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(results(merged / "runs.csv"), results(full() / "runs.csv"));
  EXPECT_EQ(report_body(merged / "report.md"), report_body(full() / "report.md"));
  EXPECT_EQ(slurp(merged / "success.svg"), slurp(full() / "success.svg"));
  // The merged file is in the canonical order; merging it with a shard again changes nothing.
  const auto again = dir() / "merged-again";
  ASSERT_EQ(test::run_command(kForage + " bench-merge " + merged.string() + " " + d1.string() + " --out " +
                              again.string())
                .status,
            0);
  EXPECT_EQ(slurp(again / "runs.csv"), slurp(merged / "runs.csv"));
}

TEST_F(BenchCli, MergeRejectsConflictingResults) {
  const auto bad = dir() / "conflict";
  std::filesystem::create_directories(bad);
  std::string text = slurp(full() / "runs.csv");
  const auto pos = text.find(",stuck,");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 7, ",timeout,");
  std::ofstream(bad / "runs.csv", std::ios::binary) << text;
  const auto r = test::run_command(kForage + " bench-merge " + full().string() + " " + bad.string() + " --out " +
                                   (dir() / "m2").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("conflicting results"), std::string::npos) << r.out;
}

TEST(BenchCliErrors, BadFlagsAreOneLineUsageErrors) {
  const auto root = test::temp_dir("bench-bad");
  const auto out = root / "o";
  const std::string s = " --scenarios " + thesis_file("s1-one-static") + " --out " + out.string();
  for (const std::string& flags : {std::string(" --seeds 5-1"), std::string(" --shard 3/2"),
                                   std::string(" --planners apf,nope"), std::string(" --planners apf,apf"),
                                   std::string(" --threads 0")}) {
    const auto r = test::run_command(kForage + " bench" + s + flags);
    EXPECT_EQ(r.status, 2) << flags << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << flags << ": " << r.out;
  }
  const auto missing = test::run_command(kForage + " bench --scenarios /nonexistent.yaml --out " + out.string());
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_EQ(missing.out, "/nonexistent.yaml: no such file or directory\n");
  const auto merge = test::run_command(kForage + " bench-merge /nonexistent --out " + out.string());
  EXPECT_EQ(merge.status, 2) << merge.out;
  EXPECT_FALSE(std::filesystem::exists(out / "runs.csv"));
}

TEST(BenchCliErrors, ProgressIsPlainLinesOffATerminalAndQuietSilencesIt) {
  const auto out = test::temp_dir("bench-progress");
  const std::string base = kForage + " bench --scenarios " + thesis_file("s1-one-static") +
                           " --planners apf --seeds 1-3 --threads 1 --out ";
  const auto loud = test::run_command(base + (out / "a").string());
  ASSERT_EQ(loud.status, 0) << loud.out;
  EXPECT_NE(loud.out.find("bench: 3/3 runs (100%)"), std::string::npos) << loud.out;
  EXPECT_EQ(loud.out.find('\r'), std::string::npos);
  const auto quiet = test::run_command(base + (out / "b").string() + " --quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_EQ(std::count(quiet.out.begin(), quiet.out.end(), '\n'), 1) << quiet.out;  // the summary line only
}

}  // namespace
}  // namespace forage

#endif  // FORAGE_BINARY
