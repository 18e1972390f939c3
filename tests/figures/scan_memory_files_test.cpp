// A lidar run's scans and a memory's map in the run directory: scans.csv and memory.csv as
// written and read back, the map with a robot's last scan (forage run --scan, forage plot
// --scan), and forage plot --memory's figure; and the one line bad input gets.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "figure_checks.hpp"
#include "forage/io/run_reader.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/planning/memory_map.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

const std::string kLidar = "'lidar[fov=4.71,rays=360,noise=0.01]'";

Scenario lidar(Scenario s, int rays = 360) {
  s.sensor.model = SensorModel::Lidar;
  s.sensor.rays = rays;
  s.sensor.fov = 4.71;
  return s;
}

TEST(ScanRecords, EveryPeriodAndTheLast) {
  const Scenario s = lidar(test::thesis("s2-u-shape"));
  Simulation sim(s, nullptr, {.scan_every = 10});
  const Trace& trace = sim.run();
  const RobotTrace& r = trace.robots[0];
  ASSERT_GT(r.scans.size(), 10u);
  for (std::size_t k = 0; k + 1 < r.scans.size(); ++k) {
    const double ticks = r.scans[k].t / s.sim.dt;
    EXPECT_NEAR(std::fmod(std::round(ticks), 10.0), 0.0, 0.0) << k;
    EXPECT_EQ(r.scans[k].ranges.size(), 360u);
  }
  // The last is the scan of the tick that ended the run, cast where that tick began.
  EXPECT_NEAR(r.scans.back().t, r.end_time - s.sim.dt, 1e-9);
  const Sample& before_last = r.samples[r.samples.size() - 2];
  EXPECT_EQ(r.scans.back().pose.position, before_last.pose.position);
  // Without the option, or with omni, none: the trace costs nothing more.
  Simulation quiet(s);
  EXPECT_TRUE(quiet.run().robots[0].scans.empty());
  Simulation omni(test::thesis("s2-u-shape"), nullptr, {.scan_every = 10});
  EXPECT_TRUE(omni.run().robots[0].scans.empty());
}

TEST(ScansCsv, WrittenAndReadBack) {
  Trace t;
  t.robots.push_back({.name = "r1"});
  t.robots[0].scans.push_back({.t = 0.5, .pose = {{1.0, -2.0}, 0.25},
                               .ranges = {1.25f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}});
  std::ostringstream out;
  io::write_scans_csv(out, t);
  EXPECT_EQ(out.str(), "robot,t,x,y,yaw,ranges\nr1,0.500000,1.000000,-2.000000,0.250000,1.250 inf -inf\n");
  io::RunRecord run;
  run.scenario.sensor.rays = 3;
  run.trace.robots.push_back({.name = "r1"});
  io::parse_scans_csv(out.str(), "scans.csv", run);
  ASSERT_EQ(run.trace.robots[0].scans.size(), 1u);
  const ScanRecord& s = run.trace.robots[0].scans[0];
  EXPECT_EQ(s.pose.yaw, 0.25);
  EXPECT_EQ(s.ranges[0], 1.25f);
  EXPECT_TRUE(std::isinf(s.ranges[1]) && s.ranges[1] > 0);
  EXPECT_TRUE(std::isinf(s.ranges[2]) && s.ranges[2] < 0);
  auto error = [&](const std::string& text) {
    try {
      io::parse_scans_csv(text, "d/scans.csv", run);
      return std::string("accepted");
    } catch (const io::ScenarioError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(error("robot,t,x,y,yaw,ranges\nr1,0,0,0,0,1 2\n"),
            "d/scans.csv:2: ranges: expected 3 ranges, the sensor's rays, got 2");
  EXPECT_EQ(error("robot,t,x,y,yaw,ranges\nr2,0,0,0,0,1 2 3\n"), "d/scans.csv:2: robot: no robot named 'r2' in the run");
  EXPECT_EQ(error("robot,t,x,y,yaw,ranges\nr1,0,0,0,0,1 x 3\n"), "d/scans.csv:2: ranges: not a number: 'x'");
}

TEST(MemoryCsv, RunsOfEqualCellsWrittenAndReadBack) {
  const RobotMemory m{.robot = "r1",
                      .origin = {-10.0, -5.0},
                      .resolution = 0.5,
                      .cells = {{0, 0, kMapSeen, 0.0f},
                                {1, 0, kMapSeen, 0.0f},
                                {2, 0, kMapSeen | kMapRoomy, 0.0f},
                                {4, 0, kMapSeen, 0.0f},
                                {4, 1, kMapSeen | kMapSolid, 1.7f}}};
  std::ostringstream out;
  io::write_memory_csv(out, std::span(&m, 1));
  EXPECT_EQ(out.str(),
            "robot,x,y,cell,cells,flags,log_odds\n"
            "r1,-10.000000,-5.000000,0.500000,2,seen,0.00\n"
            "r1,-9.000000,-5.000000,0.500000,1,seen|roomy,0.00\n"
            "r1,-8.000000,-5.000000,0.500000,1,seen,0.00\n"
            "r1,-8.000000,-4.500000,0.500000,1,seen|solid,1.70\n");
  const auto back = io::parse_memory_csv(out.str(), "memory.csv");
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].runs.size(), 4u);
  EXPECT_EQ(back[0].runs[0].cells, 2u);
  EXPECT_EQ(back[0].runs[3].flags, kMapSeen | kMapSolid);
  EXPECT_EQ(back[0].runs[3].log_odds, 1.7);
  try {
    io::parse_memory_csv("robot,x,y,cell,cells,flags,log_odds\nr1,0,0,0.5,1,seen|wet,0\n", "d/memory.csv");
    FAIL();
  } catch (const io::ScenarioError& e) {
    EXPECT_STREQ(e.what(), "d/memory.csv:2: flags: unknown flag 'wet' (seen, roomy, tight, solid, closed)");
  }
}

#ifdef FORAGE_BINARY
const std::string kForage = FORAGE_BINARY;

TEST(ScanFiles, ALidarRunKeepsItsScansAndTheMapShowsOne) {
  const auto dir = test::temp_dir("scan-files");
  const std::string scenario = test::thesis_file("s2-u-shape");
  const auto run = [&](const std::string& out, const std::string& more) {
    return test::run_command(kForage + " run " + scenario + " --sensor " + kLidar + " --out " + (dir / out).string() + more);
  };
  ASSERT_EQ(run("plain", "").status, 0);
  const auto r = run("scan", " --scan r1");
  ASSERT_EQ(r.status, 0) << r.out;
  // From t = 0 every half second of the run (10 ticks at dt 0.05), and the last.
  const std::string scans = test::slurp(dir / "scan" / "scans.csv");
  ASSERT_EQ(scans.rfind("robot,t,x,y,yaw,ranges\n", 0), 0u);
  const auto rows = std::count(scans.begin(), scans.end(), '\n') - 1;
  const io::RunRecord record = io::read_run_directory(dir / "scan");
  const double end = record.trace.robots[0].end_time;
  const long last = std::lround(end / 0.05) - 1;  // the tick the last scan was cast at
  EXPECT_EQ(rows, last / 10 + 1 + (last % 10 != 0 ? 1 : 0)) << end;
  ASSERT_EQ(record.trace.robots[0].scans.size(), static_cast<std::size_t>(rows));
  EXPECT_EQ(record.trace.robots[0].scans.back().ranges.size(), 360u);
  // The map with the scan is the map without it and more; redrawn from the files, the same bytes.
  const std::string with = test::slurp(dir / "scan" / "map.svg");
  EXPECT_NE(with, test::slurp(dir / "plain" / "map.svg"));
  EXPECT_EQ(test::slurp(dir / "scan" / "trajectory.csv"), test::slurp(dir / "plain" / "trajectory.csv"));
  std::filesystem::remove(dir / "plain" / "map.svg");
  const auto p = test::run_command(kForage + " plot " + (dir / "plain").string() + " --only map --scan r1");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(test::slurp(dir / "plain" / "map.svg"), with);
  // An omni run records no scans, and its map cannot show one.
  ASSERT_EQ(test::run_command(kForage + " run " + scenario + " --out " + (dir / "omni").string()).status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "omni" / "scans.csv"));
  const auto bad = test::run_command(kForage + " plot " + (dir / "omni").string() + " --scan r1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "forage: --scan r1: the run recorded no scans (they are kept under the lidar)\n");
  const auto nobody = test::run_command(kForage + " run " + scenario + " --sensor " + kLidar + " --scan r9 --out " +
                                        (dir / "x").string());
  EXPECT_EQ(nobody.status, 2);
  EXPECT_EQ(nobody.out, "forage: --scan: no robot named 'r9' in " + scenario + "\n");
  const auto omni = test::run_command(kForage + " run " + scenario + " --scan r1 --out " + (dir / "x").string());
  EXPECT_EQ(omni.status, 2);
  EXPECT_EQ(omni.out, "forage: --scan r1: the sensor is omni; a scan is the lidar's (--sensor)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
}

TEST(ScanFiles, ASwarmKeepsThemLessOften) {
  // Eleven robots: a scan each second instead of each half, so scans.csv grows with the run, not
  // with the swarm.
  const auto dir = test::temp_dir("scan-swarm");
  std::string yaml = "name: eleven\nbounds: [0, 0, 120, 40]\nsim: {max_time: 3.2}\n"
                     "sensor: {model: lidar, rays: 8}\nrobots:\n";
  for (int k = 0; k < 11; ++k) {
    yaml += "  - {name: r" + std::to_string(k) + ", start: [" + std::to_string(5 + 10 * k) + ", 5], goal: [" +
            std::to_string(5 + 10 * k) + ", 35]}\n";
  }
  {
    std::ofstream f(dir / "eleven.yaml");
    f << yaml;
  }
  const auto r = test::run_command(kForage + " run " + (dir / "eleven.yaml").string() + " --out " + (dir / "r").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const io::RunRecord run = io::read_run_directory(dir / "r");
  for (const RobotTrace& robot : run.trace.robots) {
    ASSERT_EQ(robot.scans.size(), 5u) << robot.name;  // t = 0, 1, 2, 3, and the last at 3.15
    for (std::size_t k = 0; k + 1 < robot.scans.size(); ++k) EXPECT_NEAR(robot.scans[k].t, static_cast<double>(k), 1e-9);
    EXPECT_NEAR(robot.scans.back().t, 3.15, 1e-9);
  }
}

TEST(MemoryFiles, PlotMemoryDrawsWhatTheRobotBelieved) {
  const auto dir = test::temp_dir("memory-files");
  for (const char* sensor : {"omni", "lidar[fov=4.71,rays=360,noise=0.01]"}) {
    SCOPED_TRACE(sensor);
    const auto out = dir / (std::string(sensor) == "omni" ? "omni" : "lidar");
    const auto r = test::run_command(kForage + " run " + test::thesis_file("s2-u-shape") + " --sensor '" + sensor +
                                     "' --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    // memory.csv holds the robot's map as the run ended: the same cells as in-process.
    Scenario s = test::thesis("s2-u-shape");
    if (std::string(sensor) != "omni") s = lidar(s);
    s.sensor.noise = std::string(sensor) == "omni" ? 0.0 : 0.01;
    Simulation sim(s);
    sim.run();
    const std::vector<RobotMemory> memories = sim.memories();
    ASSERT_EQ(memories.size(), 1u);
    const auto file = io::parse_memory_csv(test::slurp(out / "memory.csv"), "memory.csv");
    ASSERT_EQ(file.size(), 1u);
    EXPECT_EQ(file[0].robot, "r1");
    std::size_t cells = 0;
    std::size_t solid = 0;
    std::size_t wall = 0;  // solid, or occupied by the lidar's evidence
    for (const io::MemoryRun& run : file[0].runs) {
      cells += run.cells;
      if (run.flags & kMapSolid) solid += run.cells;
      if ((run.flags & kMapSolid) || run.log_odds >= MemoryMap::kLogOddsOccupied) wall += run.cells;
    }
    std::size_t solid_in = 0;
    for (const MemoryCell& c : memories[0].cells) solid_in += (c.flags & kMapSolid) ? 1 : 0;
    EXPECT_EQ(cells, memories[0].cells.size());
    EXPECT_EQ(solid, solid_in);
    EXPECT_GT(wall, 100u);  // the U's wall, learnt: 30 m of it at 0.25 m cells and more
    EXPECT_LT(file[0].runs.size(), cells);  // runs, not cells
    const auto p = test::run_command(kForage + " plot " + out.string() + " --memory r1");
    ASSERT_EQ(p.status, 0) << p.out;
    EXPECT_EQ(p.out, out.string() + ": memory-r1.svg memory-r1.png\n");
    const std::string svg = test::slurp(out / "memory-r1.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    const test::Png png = test::inspect_png(test::slurp(out / "memory-r1.png"));
    EXPECT_EQ(png.error, "");
    EXPECT_EQ(png.width, 1200);
    // Deterministic: drawn again, the same bytes.
    ASSERT_EQ(test::run_command(kForage + " plot " + out.string() + " --memory r1").status, 0);
    EXPECT_EQ(test::slurp(out / "memory-r1.svg"), svg);
  }
  // Omni and lidar believe differently.
  EXPECT_NE(test::slurp(dir / "omni" / "memory-r1.png"), test::slurp(dir / "lidar" / "memory-r1.png"));
  // A run directory with a plotted memory is still a run directory: a new run replaces it.
  ASSERT_EQ(test::run_command(kForage + " run " + test::thesis_file("s1-three") + " --out " + (dir / "omni").string()).status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "omni" / "memory-r1.svg"));
  // Without a memory, none is written, and --memory says why in one line.
  const auto none = dir / "none";
  ASSERT_EQ(test::run_command(kForage + " run " + test::thesis_file("s2-u-shape") + " --param memory=0 --out " +
                              none.string()).status, 0);
  EXPECT_FALSE(std::filesystem::exists(none / "memory.csv"));
  const auto bad = test::run_command(kForage + " plot " + none.string() + " --memory r1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "forage: --memory: " + (none / "memory.csv").string() +
                         " is missing: the run's planner kept no memory (swbfo, memory 1)\n");
  const auto nobody = test::run_command(kForage + " plot " + (dir / "lidar").string() + " --memory r7");
  EXPECT_EQ(nobody.status, 2);
  EXPECT_EQ(nobody.out, "forage: --memory: no robot named 'r7' in the run\n");
}
#endif

}  // namespace
}  // namespace forage
