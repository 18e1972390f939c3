// Grid worlds through the command line: a MovingAI map named relative to its scenario, run end
// to end, redrawn by forage plot from a copy of the run directory, byte-identical on a second
// run; and forage bench --scen over the real MovingAI tasks.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "forage/io/bench.hpp"
#include "forage/io/grid_reader.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

const std::string kForage = FORAGE_BINARY;
using test::slurp;

// 12 x 8 cells of 2 m: a wall with a gap between two open halves.
constexpr const char* kMap =
    "type octile\nheight 8\nwidth 12\nmap\n"
    "............\n"
    "............\n"
    ".....@......\n"
    ".....@......\n"
    ".....@......\n"
    ".....@......\n"
    "............\n"
    "............\n";

constexpr const char* kScenario =
    "name: grid-cli\n"
    "obstacles:\n"
    "  - {type: grid, file: maps/wall.map, resolution: 2}\n"
    "robots:\n"
    "  - {name: a, start: [3, 9], goal: [21, 9]}\n"
    "sim: {max_time: 120}\n";

std::filesystem::path write_world(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "maps");
  std::ofstream(dir / "maps" / "wall.map") << kMap;
  std::ofstream(dir / "grid-cli.yaml") << kScenario;
  return dir / "grid-cli.yaml";
}

TEST(GridCli, RunPlotAndDeterminism) {
  const auto dir = test::temp_dir("grid-cli");
  const auto scenario = write_world(dir / "world");
  // Run from elsewhere: the map is found relative to the scenario, not to the working directory.
  const auto r = test::run_command("cd / && " + kForage + " run " + scenario.string() + " --out " + (dir / "a").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("a reached"), std::string::npos) << r.out;
  ASSERT_EQ(test::run_command(kForage + " run " + scenario.string() + " --out " + (dir / "b").string()).status, 0);
  for (const char* f : {"trajectory.csv", "map.svg", "map.png", "viewer.html"}) {
    EXPECT_TRUE(slurp(dir / "a" / f) == slurp(dir / "b" / f)) << f << " differs between two runs";
  }
  // The run directory keeps the scenario as given but for the map's path, made absolute; the
  // scenario as run names the map by its absolute path too.
  const std::string kept = slurp(dir / "a" / "scenario.given.yaml");
  EXPECT_NE(kept.find("file: \"" + (dir / "world" / "maps" / "wall.map").string() + "\""), std::string::npos) << kept;
  EXPECT_NE(kept.find("resolution: 2}"), std::string::npos) << kept;
  const std::string as_run = slurp(dir / "a" / "scenario.yaml");
  EXPECT_NE(as_run.find((dir / "world" / "maps" / "wall.map").string()), std::string::npos) << as_run;
  // The viewer carries the grid inline.
  EXPECT_NE(slurp(dir / "a" / "viewer.html").find("\"type\":\"grid\""), std::string::npos);
  EXPECT_NE(slurp(dir / "a" / "viewer.html").find("data:image/png;base64,iVBOR"), std::string::npos);
  // forage plot redraws the same figures from a copy of the run directory.
  std::filesystem::copy(dir / "a", dir / "copy", std::filesystem::copy_options::recursive);
  for (const char* f : {"map.svg", "map.png"}) std::filesystem::remove(dir / "copy" / f);
  const auto p = test::run_command("cd / && " + kForage + " plot " + (dir / "copy").string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_TRUE(slurp(dir / "copy" / "map.svg") == slurp(dir / "a" / "map.svg"));
  EXPECT_TRUE(slurp(dir / "copy" / "map.png") == slurp(dir / "a" / "map.png"));
}

TEST(GridCli, BadGridIsOneLineExitTwo) {
  const auto dir = test::temp_dir("grid-cli-bad");
  const auto scenario = write_world(dir);
  std::ofstream(dir / "maps" / "wall.map") << "type octile\nheight 800000\nwidth 12\nmap\n";
  const auto r = test::run_command(kForage + " run " + scenario.string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("grid-cli.yaml:3:24: obstacles[0].file: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wall.map: height: too large: 12 x 800000 cells"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(GridCli, BenchScenRunsTasksWithTheFilesOwnLengths) {
  const auto dir = test::temp_dir("grid-bench");
  const auto scen = test::shared_data() / "movingai" / "random-32-32-20-random-1.scen";
  const auto r = test::run_command(kForage + " bench --scen " + scen.string() +
                                   " --tasks 2-5 --swarm 2 --planners bug2 --seeds 1 --quiet --threads 1 --out " +
                                   (dir / "o").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = io::read_runs_csv(dir / "o" / "runs.csv").rows;
  const auto tasks = io::read_movingai_scen(scen);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(rows[k].scenario, k < 2 ? "random-32-32-20-random-1-2" : "random-32-32-20-random-1-4");
    EXPECT_EQ(rows[k].robot, "task" + std::to_string(k + 2));
    ASSERT_TRUE(rows[k].scen_optimal_length);
    EXPECT_NEAR(*rows[k].scen_optimal_length, tasks[k + 2].optimal_length, 1e-6);
    // Any-angle, and cut at the goal disc: never longer than the octile length.
    ASSERT_TRUE(rows[k].optimal_length);
    EXPECT_LE(*rows[k].optimal_length, *rows[k].scen_optimal_length + 1e-9);
  }
  const auto usage = test::run_command(kForage + " bench --tasks 1-2 --out " + (dir / "u").string());
  EXPECT_EQ(usage.status, 2) << usage.out;
  EXPECT_EQ(std::count(usage.out.begin(), usage.out.end(), '\n'), 1) << usage.out;
  const auto bad = test::run_command(kForage + " bench --scen " + scen.string() + " --tasks 9-3 --out " +
                                     (dir / "b").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
}

}  // namespace
}  // namespace forage
