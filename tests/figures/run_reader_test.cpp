// A run directory read back: the same run as in memory, to the files' precision; figures drawn
// from it are byte-identical to those drawn from memory; each malformed file is one error naming
// it and, where there is one, its line.

#include <gtest/gtest.h>

#include <fstream>

#include "figure_checks.hpp"
#include "forage/io/figures.hpp"
#include "forage/io/run_reader.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/metrics/metrics.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

struct WrittenRun {
  test::TempDir root;
  std::filesystem::path dir;
  Scenario scenario;
  Trace trace;
};

/// Runs a thesis scenario (with another planner and seed than its file's, as forage run
/// --planner --seed would) and writes its directory.
WrittenRun write_run(const std::string& name, const std::string& planner, std::uint64_t seed) {
  WrittenRun w{.root = test::temp_dir("reader-" + name)};
  const auto file = test::source_dir() / "scenarios" / "thesis" / (name + ".yaml");
  w.scenario = test::with_planner(io::load_scenario(file), planner, seed);
  Simulation sim(w.scenario);
  w.trace = sim.run();
  w.dir = w.root / "run";
  io::write_run_directory(w.dir, test::slurp(file), w.scenario, w.trace, summarize(w.scenario, w.trace, 0.0));
  return w;
}

TEST(RunReader, ReadsBackWhatTheRunWrote) {
  const WrittenRun w = write_run("s2-u-shape", "swbfo", 4);
  const io::RunRecord run = io::read_run_directory(w.dir);
  EXPECT_EQ(run.scenario.name, "s2-u-shape");
  EXPECT_EQ(run.scenario.planner.name, "swbfo");
  EXPECT_EQ(run.scenario.sim.seed, 4u);
  EXPECT_DOUBLE_EQ(run.trace.dt, w.trace.dt);
  ASSERT_EQ(run.trace.robots.size(), w.trace.robots.size());
  for (std::size_t i = 0; i < w.trace.robots.size(); ++i) {
    const RobotTrace& a = w.trace.robots[i];
    const RobotTrace& b = run.trace.robots[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.goal, a.goal);
    EXPECT_NEAR(b.end_time, a.end_time, 1e-6);
    EXPECT_EQ(b.local_minima, a.local_minima);
    EXPECT_EQ(b.virtual_obstacles, a.virtual_obstacles);
    ASSERT_EQ(b.samples.size(), a.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      EXPECT_NEAR(b.samples[k].t, a.samples[k].t, 5e-7);
      EXPECT_NEAR(b.samples[k].pose.position.x, a.samples[k].pose.position.x, 5e-7);
      EXPECT_NEAR(b.samples[k].pose.position.y, a.samples[k].pose.position.y, 5e-7);
      EXPECT_NEAR(b.samples[k].pose.yaw, a.samples[k].pose.yaw, 5e-7);
      EXPECT_EQ(b.samples[k].mode, a.samples[k].mode);
    }
  }
  ASSERT_EQ(run.trace.virtual_obstacles.size(), w.trace.virtual_obstacles.size());
  for (std::size_t k = 0; k < w.trace.virtual_obstacles.size(); ++k) {
    EXPECT_NEAR(run.trace.virtual_obstacles[k].center.x, w.trace.virtual_obstacles[k].center.x, 5e-7);
    EXPECT_EQ(run.trace.virtual_obstacles[k].robot, w.trace.virtual_obstacles[k].robot);
  }
}

TEST(RunReader, ARecordMovesWithItsModes) {
  const WrittenRun w = write_run("s1-one-static", "apf", 1);
  io::RunRecord a = io::read_run_directory(w.dir);
  const std::string first_mode(a.trace.robots.at(0).samples.at(1).mode);
  io::RunRecord b = std::move(a);
  EXPECT_EQ(b.trace.robots.at(0).samples.at(1).mode, first_mode);
}

// What `forage plot` relies on: the figures from the files are those `forage run` drew from memory.
TEST(RunReader, FiguresFromTheFilesAreTheFiguresFromMemory) {
  for (const auto& [name, planner] : {std::pair{"s1-one-moving", "apf"}, std::pair{"s2-u-shape", "swbfo"}}) {
    const WrittenRun w = write_run(name, planner, 2);
    const io::RunRecord run = io::read_run_directory(w.dir);
    for (io::Figure f : io::kAllFigures) {
      for (io::ImageFormat format : {io::ImageFormat::Svg, io::ImageFormat::Png}) {
        const std::string from_files = io::render_figure(f, format, run.scenario, run.trace);
        const std::string ext = format == io::ImageFormat::Svg ? ".svg" : ".png";
        EXPECT_TRUE(from_files == test::slurp(w.dir / (std::string(io::to_string(f)) + ext)))
            << name << " " << io::to_string(f) << ext;
      }
    }
  }
}

class RunReaderErrors : public ::testing::Test {
 protected:
  /// Replaces a file of the run, reads the directory, and returns the error's text.
  std::string error_after(const std::string& file, const std::string& content) {
    std::ofstream(run_.dir / file, std::ios::binary | std::ios::trunc) << content;
    try {
      (void)io::read_run_directory(run_.dir);
    } catch (const io::ScenarioError& e) {
      return e.what();
    }
    return "no error";
  }

  std::string path(const std::string& file) const { return (run_.dir / file).string(); }

  std::string csv() const { return test::slurp(run_.dir / "trajectory.csv"); }
  std::string summary() const { return test::slurp(run_.dir / "summary.json"); }

  WrittenRun run_ = write_run("s1-one-static", "apf", 1);
};

TEST_F(RunReaderErrors, MissingFilesAreNamed) {
  std::filesystem::remove(run_.dir / "trajectory.csv");
  try {
    (void)io::read_run_directory(run_.dir);
    FAIL() << "no error";
  } catch (const io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path("trajectory.csv"), 0), 0u) << e.what();
  }
  std::filesystem::remove(run_.dir / "summary.json");
  EXPECT_THROW((void)io::read_run_directory(run_.dir), io::ScenarioError);
  EXPECT_THROW((void)io::read_run_directory(run_.dir / "nonexistent"), io::ScenarioError);
}

TEST_F(RunReaderErrors, MalformedCsv) {
  const std::string good = csv();
  const std::string header = good.substr(0, good.find('\n') + 1);
  const std::string row1 = good.substr(header.size(), good.find('\n', header.size()) + 1 - header.size());
  EXPECT_EQ(error_after("trajectory.csv", ""), path("trajectory.csv") + ": empty, expected a header line");
  EXPECT_EQ(error_after("trajectory.csv", "robot,t,x,y\n"),
            path("trajectory.csv") + ":1: header must begin robot,t,x,y,yaw,v_left,v_right,mode; got 'robot,t,x,y'");
  EXPECT_EQ(error_after("trajectory.csv", header + row1 + "r1,0.05,1.0,zz,0,0,0,go\n"),
            path("trajectory.csv") + ":3: y: not a number: 'zz'");
  EXPECT_EQ(error_after("trajectory.csv", header + "r1,0,1\n"), path("trajectory.csv") + ":2: expected 8 fields, got 3");
  EXPECT_EQ(error_after("trajectory.csv", header + "r9,0,1,2,3,4,5,go\n"),
            path("trajectory.csv") + ":2: robot: no robot named 'r9' in the run");
  EXPECT_EQ(error_after("trajectory.csv", header + row1 + row1),
            path("trajectory.csv") + ":3: t: time of robot 'r1' does not increase (0 after 0)");
  // Extra columns after the eight are allowed.
  std::string extra = "robot,t,x,y,yaw,v_left,v_right,mode,extra\n";
  extra += row1.substr(0, row1.size() - 1) + ",42\n";
  EXPECT_EQ(error_after("trajectory.csv", extra), "no error");
}

TEST_F(RunReaderErrors, MalformedSummary) {
  const std::string good = summary();
  EXPECT_NE(error_after("summary.json", "{").rfind(path("summary.json") + ": invalid json: ", 0), std::string::npos);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::string status(to_string(run_.trace.robots.at(0).status));
  EXPECT_EQ(error_after("summary.json", replaced("\"status\": \"", "\"status\": \"x")),
            path("summary.json") + ": robots[0].status: unknown status 'x" + status + "'");
  EXPECT_EQ(error_after("summary.json", replaced("\"dt\"", "\"dtt\"")), path("summary.json") + ": dt: missing");
  EXPECT_EQ(error_after("summary.json", replaced("\"name\": \"r1\"", "\"name\": \"zz\"")),
            path("summary.json") + ": robots: not the robots of scenario.yaml");
  EXPECT_EQ(error_after("summary.json", replaced("\"scenario\": \"s1-one-static\"", "\"scenario\": \"other\"")),
            path("summary.json") + ": scenario: the run is of 'other' but scenario.yaml is 's1-one-static'");
}

}  // namespace
}  // namespace forage
