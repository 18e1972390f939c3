// The forage command line end to end: exit codes, one-line errors, the files of a run, and
// their agreement with each other.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "forage/generators/generators.hpp"
#include "forage/io/bench.hpp"
#include "forage/io/scenario_writer.hpp"
#include "forage/io/provenance.hpp"
#include "forage/planning/registry.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

const std::string kForage = FORAGE_BINARY;

using test::slurp;
using test::thesis_file;

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Cli, RunWritesEveryFileOfARun) {
  const auto dir = test::temp_dir("run");
  const auto out = dir / "r";
  const auto r = test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --planner apf --out " +
                                   out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"trajectory.csv", "summary.json", "map.svg", "scenario.yaml", "scenario.given.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  EXPECT_EQ(slurp(out / "scenario.given.yaml"), slurp(thesis_file("s1-one-static")));
  const std::string csv = slurp(out / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "robot,t,x,y,yaw,v_left,v_right,mode");
  EXPECT_EQ(slurp(out / "map.svg").rfind("<?xml", 0), 0u);
  // No temporaries are left behind.
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

// Provenance: scenario.yaml is the scenario as run (the flags applied, every derived default
// written out) and runs again to the same trajectory; the file as given sits beside it;
// summary.json names forage's version, the command and the resolved parameters, whose hash
// runs.csv repeats.
TEST(Cli, RunRecordsWhatRanAndWhereItCameFrom) {
  const auto dir = test::temp_dir("provenance");
  const auto r = test::run_command(kForage + " run " + thesis_file("s1-three") +
                                   " --planner bfo --param step=0.3 --seed 4 --out " + (dir / "a").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(slurp(dir / "a" / "scenario.given.yaml"), slurp(thesis_file("s1-three")));
  const Scenario as_run = io::load_scenario(dir / "a" / "scenario.yaml");
  EXPECT_EQ(as_run.planner.name, "bfo");
  EXPECT_EQ(as_run.sim.seed, 4u);
  ASSERT_TRUE(as_run.sim.goal_tolerance);
  EXPECT_EQ(*as_run.sim.goal_tolerance, 2.0);  // 4·radius, written out
  const auto summary = nlohmann::json::parse(slurp(dir / "a" / "summary.json"));
  EXPECT_EQ(summary["forage_version"].get<std::string>(), io::forage_version());
  EXPECT_NE(summary["forage_version"].get<std::string>().find("0.1.0"), std::string::npos);
  EXPECT_NE(summary["command"].get<std::string>().find("--planner bfo --param step=0.3 --seed 4"), std::string::npos);
  EXPECT_EQ(summary["sensor"]["range"].get<double>(), 15.0);
  // Every parameter of bfo, the one given and the defaults, in scenario.yaml and summary.json.
  const std::vector<ParamInfo> params = planner_params(as_run.planner, scale_of(as_run));
  ASSERT_EQ(as_run.planner.params.size(), params.size());
  ASSERT_EQ(summary["planner_params"].size(), params.size());
  for (const ParamInfo& p : params) EXPECT_EQ(summary["planner_params"][p.key].get<double>(), p.value) << p.key;
  EXPECT_EQ(summary["planner_params"]["step"].get<double>(), 0.3);
  ASSERT_EQ(test::run_command(kForage + " run " + (dir / "a" / "scenario.yaml").string() + " --out " +
                              (dir / "b").string()).status, 0);
  EXPECT_TRUE(slurp(dir / "a" / "trajectory.csv") == slurp(dir / "b" / "trajectory.csv"));
  const std::string hash = summary["planner_params_hash"].get<std::string>();
  EXPECT_EQ(hash.size(), 16u);
  // The bench's hash of the same parameters is the run's; a default given explicitly changes
  // nothing, another value changes it.
  const auto b = test::run_command(kForage + " bench --scenarios " + thesis_file("s1-three") +
                                   " --planners 'bfo[step=0.3],bfo[step=0.3,margin=0.2],bfo' --seeds 1 --quiet --out " +
                                   (dir / "bench").string());
  ASSERT_EQ(b.status, 0) << b.out;
  const io::RunsFile runs = io::read_runs_csv(dir / "bench" / "runs.csv");
  std::map<std::string, std::string> hashes;
  for (const auto& row : runs.rows) hashes[row.planner] = row.params_hash;
  EXPECT_EQ(hashes["bfo[step=0.3]"], hash);
  EXPECT_EQ(hashes["bfo[step=0.3,margin=0.2]"], hash);
  EXPECT_NE(hashes["bfo"], hash);
}

TEST(Cli, SummaryAgreesWithTheTrajectory) {
  const auto root = test::temp_dir("agree");
  const auto out = root / "r";
  ASSERT_EQ(test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --out " + out.string()).status, 0);
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["scenario"], "s1-one-static");
  EXPECT_EQ(summary["seed"], 1);
  EXPECT_DOUBLE_EQ(summary["dt"].get<double>(), 0.05);
  ASSERT_EQ(summary["robots"].size(), 1u);
  const auto& robot = summary["robots"][0];

  std::istringstream csv(slurp(out / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  double length = 0.0, px = 0.0, py = 0.0, last_t = 0.0;
  bool first = true;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string name, field;
    std::getline(row, name, ',');
    std::vector<double> v;
    for (int i = 0; i < 6 && std::getline(row, field, ','); ++i) v.push_back(std::stod(field));
    if (!first) length += std::hypot(v[1] - px, v[2] - py);
    first = false;
    px = v[1];
    py = v[2];
    last_t = v[0];
  }
  EXPECT_NEAR(robot["path_length"].get<double>(), length, 0.01 * length);
  EXPECT_NEAR(robot["time"].get<double>(), last_t, 1e-6);
  const bool near_goal = std::hypot(px - -20.0, py - 90.0) <= 2.0;
  EXPECT_EQ(robot["reached"].get<bool>(), near_goal);
  EXPECT_EQ(robot["status"] == "reached", near_goal);
}

TEST(Cli, SameSeedGivesByteIdenticalFiles) {
  const auto dir = test::temp_dir("determinism");
  for (const char* sub : {"a", "b"}) {
    ASSERT_EQ(test::run_command(kForage + " run " + thesis_file("s2-l-shape") + " --seed 7 --out " +
                                (dir / sub).string()).status, 0);
  }
  EXPECT_EQ(slurp(dir / "a" / "trajectory.csv"), slurp(dir / "b" / "trajectory.csv"));
  EXPECT_EQ(slurp(dir / "a" / "map.svg"), slurp(dir / "b" / "map.svg"));
}

TEST(Cli, BadFlagsExitTwoWithOneLine) {
  for (const std::string args : {"", "run", "frobnicate", "run --seed -3 x.yaml", "run x.yaml --share maybe",
                                 "run x.yaml --bogus"}) {
    const auto r = test::run_command(kForage + " " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << args << ": " << r.out;
  }
}

// forage generate swarm writes the swarm benchmark's world as a file: the generator's, byte for
// byte, and a size out of range is one line and status 2.
TEST(Cli, GenerateSwarmWritesTheBenchmarksWorld) {
  const auto dir = test::temp_dir("generate-swarm");
  const std::string file = (dir / "swarm.yaml").string();
  const auto r = test::run_command(kForage + " generate swarm --seed 5 --size 100 --out " + file);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "swarm-5-size100: 100 robots, 50 obstacles in 100 m x 100 m -> " + file + "\n");
  EXPECT_EQ(slurp(file), io::scenario_yaml(generate_swarm(5, 100)));
  for (const char* bad : {"--size 99", "--size 100001", "--size x"}) {
    const auto b = test::run_command(kForage + " generate swarm --seed 5 " + bad + " --out " + (dir / "b.yaml").string());
    EXPECT_EQ(b.status, 2) << bad << ": " << b.out;
    EXPECT_EQ(count_lines(b.out), 1) << bad << ": " << b.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "b.yaml")) << bad;
  }
}

// --record-every thins trajectory.csv and nothing else: the summary counts every tick.
TEST(Cli, RecordEveryThinsTheTrajectoryOnly) {
  const auto dir = test::temp_dir("record-every");
  const std::string run = kForage + " run " + thesis_file("s1-one-static") + " --planner apf --out ";
  ASSERT_EQ(test::run_command(run + (dir / "all").string()).status, 0);
  ASSERT_EQ(test::run_command(run + (dir / "thin").string() + " --record-every 10").status, 0);
  const int all = count_lines(slurp(dir / "all" / "trajectory.csv"));
  const int thin = count_lines(slurp(dir / "thin" / "trajectory.csv"));
  EXPECT_GT(all, 100);
  EXPECT_NEAR(thin, all / 10, 3) << all << " rows against " << thin;
  const auto a = nlohmann::json::parse(slurp(dir / "all" / "summary.json"));
  const auto b = nlohmann::json::parse(slurp(dir / "thin" / "summary.json"));
  EXPECT_EQ(a["robots"], b["robots"]);
  for (const char* bad : {"-1", "x", "''", "1e3", "1000000001"}) {
    const auto r = test::run_command(run + (dir / "bad").string() + " --record-every " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("--record-every: must be a decimal integer from 0 to 1000000000"), std::string::npos) << r.out;
  }
}

// A swarm's outcome line counts its robots by status; up to 20 robots it lists each.
TEST(Cli, ASwarmsOutcomeLineCountsItsRobots) {
  const auto dir = test::temp_dir("outcome-line");
  for (const int robots : {20, 21}) {
    std::string yaml = "name: row\nbounds: [-5, -5, 15, 50]\nplanner: {name: apf}\nsim: {max_time: 60}\nrobots:\n";
    for (int i = 0; i < robots; ++i) {
      yaml += fmt::format("  - {{name: r{}, start: [0, {}], goal: [4, {}]}}\n", i, 2 * i, 2 * i);
    }
    const auto file = dir / fmt::format("row{}.yaml", robots);
    std::ofstream(file) << yaml;
    const auto r = test::run_command(kForage + " run " + file.string() + " --out " + (dir / "out").string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << r.out;
    const auto summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
    double last = 0.0;
    for (const auto& robot : summary["robots"]) {
      ASSERT_EQ(robot["status"], "reached") << robot;
      last = std::max(last, robot["time"].get<double>());
    }
    if (robots == 20) {
      EXPECT_NE(r.out.find("[apf seed 1]: r0 reached "), std::string::npos) << r.out;
      EXPECT_NE(r.out.find(", r19 reached "), std::string::npos) << r.out;
    } else {
      EXPECT_EQ(r.out, fmt::format("row [apf seed 1]: 21 robots, 21 reached (the last at {:.1f}s) -> {}\n", last,
                                   (dir / "out").string()));
    }
  }
}

TEST(Cli, HelpExitsZero) {
  const auto r = test::run_command(kForage + " --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("run"), std::string::npos);
}

TEST(Cli, UnknownPlannerOnTheCommandLineIsBadInput) {
  const auto root = test::temp_dir("planner");
  const auto out = root / "r";
  const auto r = test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --planner astar --out " +
                                   out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(count_lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("unknown planner 'astar'"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// One malformed scenario of each kind the loader rejects: exit 2, one line naming the file, and
// no output directory.
TEST(Cli, MalformedScenariosExitTwoAndLeaveNothing) {
  const std::string robots = "robots:\n  - {name: r1, start: [0, 0]}\n";
  const std::string base = "name: t\nbounds: [-10, -10, 10, 10]\ngoal: [5, 5]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"malformed", "name: [unclosed\n"},
      {"empty", ""},
      {"toplevel-list", "- a\n- b\n"},
      {"missing-bounds", "name: t\ngoal: [1, 1]\n" + robots},
      {"unknown-key", base + robots + "sim: {dt: 0.05, max_tme: 10}\n"},
      {"wrong-type", base + robots + "sensor: {range: far}\n"},
      {"nan", base + robots + "sim: {dt: .nan}\n"},
      {"inverted-bounds", "name: t\nbounds: [10, -10, -10, 10]\ngoal: [5, 5]\n" + robots},
      {"huge-bounds", "name: t\nbounds: [-1e300, -10, 1e300, 10]\ngoal: [5, 5]\n" + robots},
      {"zero-radius", base + robots + "obstacles:\n  - {type: circle, center: [5, 0], radius: 0}\n"},
      {"negative-thickness", base + robots + "obstacles:\n  - {type: wall, points: [[3, 0], [3, 3]], thickness: -1}\n"},
      {"zero-speed", base + robots + "robot: {max_wheel_speed: 0}\n"},
      {"zero-dt", base + robots + "sim: {dt: 0}\n"},
      {"negative-time", base + robots + "sim: {max_time: -5}\n"},
      {"polygon-2", base + robots + "obstacles:\n  - {type: polygon, points: [[3, 0], [4, 0]]}\n"},
      {"wall-1", base + robots + "obstacles:\n  - {type: wall, points: [[3, 0]]}\n"},
      {"unknown-type", base + robots + "obstacles:\n  - {type: blob, center: [5, 0], radius: 1}\n"},
      {"unknown-planner", base + robots + "planner: {name: astar}\n"},
      {"bad-planner-param", base + robots + "planner: {name: apf, k_att: -1}\n"},
      {"duplicate-names", base + "robots:\n  - {name: r1, start: [0, 0]}\n  - {name: r1, start: [3, 0]}\n"},
      {"no-goal", "name: t\nbounds: [-10, -10, 10, 10]\n" + robots},
      {"start-outside", base + "robots:\n  - {name: r1, start: [20, 0]}\n"},
      {"goal-outside", "name: t\nbounds: [-10, -10, 10, 10]\ngoal: [50, 5]\n" + robots},
      {"start-in-obstacle", base + robots + "obstacles:\n  - {type: circle, center: [0.5, 0], radius: 2}\n"},
  };
  const auto dir = test::temp_dir("malformed");
  for (const auto& [name, text] : cases) {
    const auto file = dir / (name + ".yaml");
    std::ofstream(file) << text;
    const auto out = dir / ("out-" + name);
    const auto r = test::run_command(kForage + " run " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << name << ": " << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << name << ": " << r.out;
    EXPECT_EQ(r.out.rfind(file.string(), 0), 0u) << name << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << name;
    const auto v = test::run_command(kForage + " validate " + file.string());
    EXPECT_EQ(v.status, 2) << name << ": " << v.out;
  }
}

TEST(Cli, UnwritableOutputDirectoryIsBadInput) {
  const auto dir = test::temp_dir("unwritable");
  std::ofstream(dir / "file") << "not a directory";
  const auto r = test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --out " +
                                   (dir / "file" / "sub").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(count_lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
}

TEST(Cli, ValidateAcceptsEveryShippedScenario) {
  std::string files;
  for (const auto& f : test::thesis_scenarios()) files += " " + f.string();
  const auto r = test::run_command(kForage + " validate" + files);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(count_lines(r.out), static_cast<int>(test::thesis_scenarios().size()));
}

TEST(Cli, MissingFileIsBadInput) {
  const auto r = test::run_command(kForage + " run /nonexistent/scenario.yaml");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(count_lines(r.out), 1) << r.out;
}

}  // namespace
}  // namespace forage
