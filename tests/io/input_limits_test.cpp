// Regression tests of issue 11: inputs that once hung the loader, exhausted memory or printed
// unbounded messages. Each uses a small input that would hang or explode without the fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "forage/io/scenario_loader.hpp"
#include "test_support.hpp"

namespace forage::io {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scenario(text, "f.yaml");
    return "accepted";
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("escaped: ") + e.what();
  }
}

// yaml-cpp 0.7.0's LoadAll loops forever on a stray ',' (its issue #1040).
TEST(InputLimits, StrayCommaIsAnErrorNotAHang) {
  EXPECT_EQ(error_of(","), "f.yaml:1:1: invalid yaml: unexpected ',' where a document should start");
  EXPECT_EQ(error_of("\n  ,"), "f.yaml:2:3: invalid yaml: unexpected ',' where a document should start");
  EXPECT_EQ(error_of("[a, b],"), "f.yaml:1:7: invalid yaml: unexpected ',' where a document should start");
  EXPECT_EQ(error_of("a: 1\n...\n,"), "f.yaml:3:1: invalid yaml: unexpected ',' where a document should start");
}

TEST(InputLimits, SecondDocumentIsStillNamed) {
  EXPECT_EQ(error_of("name: a\n---\nname: b\n"), "f.yaml:2:1: more than one yaml document: a file holds one scenario");
  EXPECT_EQ(error_of("---\n---\n"), "f.yaml:2:1: more than one yaml document: a file holds one scenario");
}

TEST(InputLimits, FileLargerThanTheLimitIsRefusedUnread) {
  const auto dir = test::temp_dir("input-limits");
  const auto file = dir / "big.yaml";
  {
    std::ofstream out(file, std::ios::binary);
    out << std::string(1000, '#');
  }
  EXPECT_EQ(read_text_file(file, 1000).size(), 1000u);
  try {
    (void)read_text_file(file, 999);
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": too large: more than 999 bytes");
  }
}

// A device that never ends: read up to the limit, then refused.
TEST(InputLimits, EndlessDeviceEnds) {
  try {
    (void)load_scenario("/dev/zero");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: too large: more than " + std::to_string(kMaxScenarioBytes) + " bytes");
  }
}


std::string scenario_with(const std::string& top, const std::string& robots = "  - {name: r1, start: [0, -40]}\n") {
  return "name: t\nbounds: [-50, -50, 50, 50]\ngoal: [0, 40]\n" + top + "robots:\n" + robots;
}

// Control bytes in a key reach the terminal as text, never raw.
TEST(InputLimits, ControlCharactersInKeysAreEscaped) {
  const std::string e = error_of(scenario_with("sim: {\"dt\\e[31m\\x7f\": 1}\n"));
  EXPECT_EQ(e.rfind("f.yaml:4:7: sim.dt\\x1b[31m\\x7f: unknown key (known: dt,", 0), 0u) << e;
  for (const char c : e) EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) << e;
  EXPECT_EQ(printable_line("a\nb\tc\x01\x7f" "d\xc3\xa9"), "a b c\\x01\\x7fd\xc3\xa9");
}

// A huge unknown key: no edit-distance table of its size, and a message of bounded length.
TEST(InputLimits, AHugeUnknownKeyGivesAShortMessage) {
  const std::string key(100'000, 'k');
  // An explicit key ("? "): yaml-cpp takes implicit keys of at most 1024 characters.
  const std::string e = error_of(scenario_with("sim:\n  ? " + key + "\n  : 1\n"));
  EXPECT_LT(e.size(), 300u) << e.size();
  EXPECT_EQ(e.rfind("f.yaml:5:5: sim." + std::string(116, 'k') + "...: unknown key (known: dt, max_time", 0), 0u) << e.substr(0, 200);
}

TEST(InputLimits, TheFirstDuplicateKeyIsNamedAmongMany) {
  std::string planner = "planner: {name: apf";
  for (int k = 0; k < 20'000; ++k) planner += ", p" + std::to_string(k) + ": 1";
  planner += ", p7: 2}\n";
  const std::string e = error_of(scenario_with(planner));
  EXPECT_NE(e.find("planner.p7: duplicate key (first given at line 4)"), std::string::npos) << e.substr(0, 200);
}

TEST(InputLimits, ParameterRangesPrintTheirDigits) {
  const std::string e = error_of(scenario_with("planner: {name: bfo, patience: 1e300}\n"));
  EXPECT_NE(e.find("must be >= 1 and <= 1e+06, got 1e+300"), std::string::npos) << e;
}

TEST(InputLimits, RobotChecksFindTheFirstClashAmongMany) {
  std::string robots;
  for (int i = 0; i < 2000; ++i) {
    robots += "  - {name: r" + std::to_string(i) + ", start: [" + std::to_string(-45 + (i % 40) * 2) + ", " +
              std::to_string(-45 + (i / 40) * 1.5) + "]}\n";
  }
  EXPECT_EQ(error_of(scenario_with("", robots)), "accepted");
  const std::string name_clash = robots + "  - {name: r1500, start: [49, 49]}\n";
  EXPECT_NE(error_of(scenario_with("", name_clash)).find("robots[2000].name: duplicate name 'r1500', already used by robots[1500]"),
            std::string::npos);
  const std::string start_clash = robots + "  - {name: x, start: [-45.5, -45]}\n";
  EXPECT_NE(error_of(scenario_with("", start_clash)).find("robots[2000].start: robot body overlaps robots[0] ('r0')"),
            std::string::npos) << error_of(scenario_with("", start_clash));
  const std::string long_name = "  - {name: " + std::string(10'000, 'n') + ", start: [0, 0]}\n";
  EXPECT_LT(error_of(scenario_with("", long_name + long_name)).size(), 300u);
}

TEST(InputLimits, PolygonCheckFindsTheFirstCrossingAmongMany) {
  // A 4000-point zig-zag comb, simple; then with its last tooth bent back over the first.
  std::string points;
  const int teeth = 1000;
  for (int k = 0; k < teeth; ++k) {
    const double x = -40.0 + 80.0 * k / teeth;
    points += "[" + std::to_string(x) + ", 0], [" + std::to_string(x) + ", 10], [" + std::to_string(x + 0.04) +
              ", 10], [" + std::to_string(x + 0.04) + ", 0], ";
  }
  const std::string comb = "obstacles:\n  - {type: polygon, points: [" + points + "[40, -5], [-40, -5]]}\n";
  EXPECT_EQ(error_of(scenario_with(comb)), "accepted");
  const std::string crossed = "obstacles:\n  - {type: polygon, points: [" + points + "[40, -5], [-39.98, 5]]}\n";
  const std::string e = error_of(scenario_with(crossed));
  EXPECT_NE(e.find("polygon is not simple: edge 2-3 meets edge 4000-4001"), std::string::npos) << e;
}

// Issue 11.3: a start on the edge put the body across the arena's wall; swbfo then never moved.
TEST(InputLimits, AStartOnTheArenasEdgeIsAnError) {
  EXPECT_EQ(error_of(scenario_with("", "  - {name: r1, start: [0, -50]}\n")),
            "f.yaml:5:23: robots[0].start: robot body overlaps the arena's edge at t = 0: the start is 0 m from it, "
            "robot radius 0.5 m");
  EXPECT_NE(error_of(scenario_with("", "  - {name: r1, start: [-50, -50]}\n")).find("overlaps the arena's edge"),
            std::string::npos);
  EXPECT_EQ(error_of(scenario_with("", "  - {name: r1, start: [0, -49.5]}\n")), "accepted");
}

}  // namespace
}  // namespace forage::io
