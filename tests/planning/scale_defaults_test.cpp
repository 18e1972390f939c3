// Defaults that follow the robot (planning/scale.hpp, params.hpp): the rules resolve for any
// robot, reproduce the old values for the reference robot, and a file's value overrides them.

#include <gtest/gtest.h>

#include "forage/planning/registry.hpp"
#include "forage/planning/swbfo.hpp"
#include "forage/planning/tangentbug.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

double value_of(const std::vector<ParamInfo>& table, const std::string& key) {
  for (const ParamInfo& p : table) {
    if (p.key == key) return p.value;
  }
  ADD_FAILURE() << "no parameter " << key;
  return 0.0;
}

TEST(ScaleDefaults, TheReferenceRobotKeepsTheRoundOneValues) {
  const Scale ref;
  const SwbfoParams s = default_params<SwbfoParams>(kSwbfoParamTable, ref);
  EXPECT_EQ(s.step, 1.0);
  EXPECT_EQ(s.w_obstacle, 0.32);  // the thesis's 0.08 is in its files
  EXPECT_EQ(s.w_goal, 5e-5);
  EXPECT_EQ(s.wait_time, 10.0);
  EXPECT_EQ(s.dis, 10.0);
  EXPECT_EQ(s.vo_radius, 5.0);
  EXPECT_EQ(s.progress_window, 60.0);
  EXPECT_EQ(s.record_spacing, 0.5);
  const TangentBugParams t = default_params<TangentBugParams>(kTangentBugParamTable, ref);
  EXPECT_EQ(t.clearance, 0.2);  // round 2: BARN's gaps (docs/bench/barn.md)
  EXPECT_EQ(t.follow_distance, 0.6);
}

TEST(ScaleDefaults, LengthsScaleWithTheBodyAndTimesWithTheBodyTime) {
  const Scale small{.radius = 0.1, .wheel_base = 0.15, .max_speed = 0.5, .max_accel = 1.0, .sensor_range = 4.0, .dt = 0.05};
  const PlannerConfig swbfo{.name = "swbfo", .params = {}};
  const auto table = planner_params(swbfo, small);
  EXPECT_DOUBLE_EQ(value_of(table, "step"), 0.2);
  EXPECT_DOUBLE_EQ(value_of(table, "margin"), 0.04);
  EXPECT_DOUBLE_EQ(value_of(table, "map_resolution"), 0.05);  // r/2 = 0.05, the lower end of its range
  EXPECT_DOUBLE_EQ(value_of(table, "w_obstacle"), 0.08 / 0.01);
  EXPECT_DOUBLE_EQ(value_of(table, "wait_time"), 20.0 * 0.2 / 0.5);
  EXPECT_DOUBLE_EQ(value_of(table, "progress_window"), 120.0 * 0.2 / 0.5);
  const auto apf = planner_params(PlannerConfig{.name = "apf", .params = {}}, small);
  EXPECT_DOUBLE_EQ(value_of(apf, "d0"), 1.0);  // 5 diameters, within the 4 m sensor
  const Scale short_sight{.radius = 1.0, .sensor_range = 3.0};
  EXPECT_DOUBLE_EQ(value_of(planner_params(PlannerConfig{.name = "apf", .params = {}}, short_sight), "d0"), 3.0);
}

TEST(ScaleDefaults, AFileValueOverridesTheRuleAndIsReportedAsGiven) {
  const Scale s{.radius = 0.25};
  const PlannerConfig c{.name = "swbfo", .params = {{"margin", 0.3}}};
  const auto table = planner_params(c, s);
  EXPECT_DOUBLE_EQ(value_of(table, "margin"), 0.3);
  EXPECT_DOUBLE_EQ(value_of(table, "step"), 0.5);
  for (const ParamInfo& p : table) EXPECT_EQ(p.given, p.key == "margin") << p.key;
}

TEST(ScaleDefaults, ADerivedDefaultOutOfItsRangeMustBeGiven) {
  // A 10 km robot at 2 m/s would wait 1.2e6 s for progress, beyond progress_window's range:
  // the error names the parameter, and giving it a value is the way out. map_resolution's rule
  // clamps into its own range instead.
  const Scale huge{.radius = 1e4};
  try {
    validate_planner(PlannerConfig{.name = "swbfo", .params = {}}, huge);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "planner.progress_window");
  }
  EXPECT_NO_THROW(validate_planner(PlannerConfig{.name = "swbfo", .params = {{"progress_window", 1e5}}}, huge));
  const Scale tiny{.radius = 0.001};
  EXPECT_NO_THROW(validate_planner(PlannerConfig{.name = "swbfo", .params = {}}, tiny));
}

TEST(ScaleDefaults, GoalToleranceIsFourRadiiUnlessGiven) {
  Scenario s = test::thesis("s1-three");
  s.sim.goal_tolerance.reset();
  EXPECT_DOUBLE_EQ(s.goal_tolerance(), 2.0);
  s.robot.radius = 0.25;
  EXPECT_DOUBLE_EQ(s.goal_tolerance(), 1.0);
  s.sim.goal_tolerance = 0.3;
  EXPECT_DOUBLE_EQ(s.goal_tolerance(), 0.3);
}

TEST(PlannerVariants, ParseNamesKeysAndValues) {
  const PlannerVariant v = parse_planner_variant("swbfo[memory=0, margin=0.1]", "--planners");
  EXPECT_EQ(v.label, "swbfo[memory=0,margin=0.1]");
  EXPECT_EQ(v.name, "swbfo");
  ASSERT_EQ(v.params.size(), 2u);
  EXPECT_EQ(v.params[1].first, "margin");
  EXPECT_DOUBLE_EQ(v.params[1].second, 0.1);
  EXPECT_EQ(parse_planner_variant("bug2", "--planners").params.size(), 0u);
  for (const char* bad : {"swbfo[", "swbfo[margin]", "swbfo[margin=x]", "[margin=1]", "swbfo[a=1,a=2]",
                          "swbfo[margin=nan]", "swbfo]"}) {
    EXPECT_THROW(parse_planner_variant(bad, "--planners"), InputError) << bad;
  }
  EXPECT_EQ(split_planner_list("swbfo,swbfo[memory=0,margin=0.1],bug2"),
            (std::vector<std::string>{"swbfo", "swbfo[memory=0,margin=0.1]", "bug2"}));
}

TEST(PlannerVariants, OverridesKeepTheFilesOtherParameters) {
  const PlannerConfig file{.name = "swbfo", .params = {{"margin", 0.5}, {"dis", 7.0}}};
  const std::vector<std::pair<std::string, double>> over = {{"margin", 0.1}, {"memory", 0.0}};
  const PlannerConfig same = apply_planner(file, "swbfo", over);
  EXPECT_EQ(same.params, (std::vector<std::pair<std::string, double>>{{"margin", 0.1}, {"dis", 7.0}, {"memory", 0.0}}));
  const PlannerConfig other = apply_planner(file, "bfo", {});
  EXPECT_EQ(other.name, "bfo");
  EXPECT_TRUE(other.params.empty());
  EXPECT_EQ(apply_planner(file, "", {}).params, file.params);
}

}  // namespace
}  // namespace forage
