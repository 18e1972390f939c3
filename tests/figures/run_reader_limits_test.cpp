// Issue 11.6: a summary.json that forage could not have written is an error naming the field,
// never an escaped exception or a drawing that does not end.
#include <gtest/gtest.h>

#include "forage/io/run_reader.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::io {
namespace {

std::string summary(const std::string& vo) {
  return R"({"scenario": "s", "planner": "apf", "seed": 1, "dt": 0.05,
  "robots": [{"name": "r1", "status": "reached", "reached": true, "time": 1, "path_length": 1,
              "min_clearance": 1, "local_minima": 0, "virtual_obstacles": 1}],
  "virtual_obstacles": [)" + vo + R"(], "cpu_seconds": 0.1})";
}

std::string error_of(const std::string& text) {
  try {
    parse_summary_json(text, "summary.json");
    return "accepted";
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("escaped: ") + e.what();
  }
}

TEST(RunReaderLimits, ANumberBeyondDoubleIsAnError) {
  const std::string e = error_of(summary(R"({"x": 1e400, "y": 0, "radius": 1, "robot": "r1", "t": 1})"));
  EXPECT_EQ(e.rfind("summary.json: invalid json: ", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(RunReaderLimits, VirtualObstaclesStayWithinTheGeometryLimits) {
  EXPECT_EQ(error_of(summary(R"({"x": 0, "y": 0, "radius": 1, "robot": "r1", "t": 1})")), "accepted");
  EXPECT_EQ(error_of(summary(R"({"x": 0, "y": 0, "radius": 1e308, "robot": "r1", "t": 1})")),
            "summary.json: virtual_obstacles[0].radius: too large to draw: must be <= 1000000");
  EXPECT_EQ(error_of(summary(R"({"x": -2e6, "y": 0, "radius": 1, "robot": "r1", "t": 1})")),
            "summary.json: virtual_obstacles[0]: too far to draw: |x| and |y| must be <= 1000000");
}

}  // namespace
}  // namespace forage::io
