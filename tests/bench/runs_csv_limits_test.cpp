// Issue 11.6: runs.csv rows that would skew a report are errors: a repeated run of a robot,
// and a number that is not finite.
#include <gtest/gtest.h>

#include "forage/io/bench.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::io {
namespace {

std::string error_of(const std::string& rows) {
  try {
    parse_runs_csv(std::string(kRunsHeader) + "\n" + rows, "runs.csv");
    return "accepted";
  } catch (const ScenarioError& e) {
    return e.what();
  }
}

const std::string kRow = "s,apf,1,r1,reached,12.500000,25.000000,,,,,0,0,0.500000,200,0.250000,,,omni\n";

TEST(RunsCsvLimits, ARepeatedRowIsAnError) {
  EXPECT_EQ(error_of(kRow + "s,apf,1,r2,reached,1,1,,,,,0,0,0.5,20,0.25,,,omni\n"), "accepted");
  EXPECT_EQ(error_of(kRow + "s,apf,2,r1,reached,1,1,,,,,0,0,0.5,20,0.25,,,omni\n" + kRow),
            "runs.csv:4: duplicate row: scenario s, planner apf, seed 1, robot r1 is also at line 2");
}

TEST(RunsCsvLimits, NotFiniteNumbersAreErrors) {
  EXPECT_EQ(error_of("s,apf,1,r1,reached,nan,25,,,,,0,0,0.5,200,0.25,,,omni\n"), "runs.csv:2: time: not a finite number: 'nan'");
  EXPECT_EQ(error_of("s,apf,1,r1,reached,1,inf,,,,,0,0,0.5,200,0.25,,,omni\n"),
            "runs.csv:2: path_length: not a finite number: 'inf'");
  EXPECT_EQ(error_of("s,apf,1,r1,reached,1,1,-nan,,,,0,0,0.5,200,0.25,,,omni\n"),
            "runs.csv:2: optimal_length: not a finite number: '-nan'");
}

}  // namespace
}  // namespace forage::io
