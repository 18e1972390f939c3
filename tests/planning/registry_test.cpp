// The public registration API: a planner written outside the library is registered with a
// name, a summary, a parameter table and a factory, then runs like a built-in.

#include <gtest/gtest.h>

#include "forage/planning/registry.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

/// Drives straight at the goal at a fraction of top speed: no sensing, so it reaches an open
/// field's goal and nothing else.
struct StraightParams {
  double speed_fraction = 1.0;
  double lookahead = 1.0;
};

inline constexpr ParamSpec<StraightParams> kStraightTable[] = {
    {.key = "speed_fraction", .member = &StraightParams::speed_fraction, .lo = 0.0, .hi = 1.0, .lo_open = true,
     .unit = "-", .doc = "share of the top speed"},
    {.key = "lookahead", .member = &StraightParams::lookahead, .lo = 0.0, .hi = kNoLimit, .lo_open = true,
     .unit = "m", .doc = "distance to the target point", .rule = "2 * radius",
     .derive = [](const Scale& s) { return 2.0 * s.radius; }},
};

class StraightPlanner : public LocalPlanner {
 public:
  StraightPlanner(StraightParams p, const PlannerContext& ctx) : p_(p), speed_(p.speed_fraction * ctx.scale.max_speed) {}
  std::string_view name() const override { return "test-straight"; }
  PlanStep step(const Observation& obs) override {
    const Vec2 d = obs.goal - obs.pose.position;
    const double n = norm(d);
    PlanStep s;
    s.target = n <= p_.lookahead ? obs.goal : obs.pose.position + d * (p_.lookahead / n);
    s.max_speed = speed_;
    return s;
  }

 private:
  StraightParams p_;
  double speed_;
};

void register_straight_once() {
  static const bool done = [] {
    register_planner(planner_registration<StraightParams, StraightPlanner>(
        "test-straight", "straight at the goal", std::span(kStraightTable)));
    return true;
  }();
  (void)done;
}

TEST(Registry, ARegisteredPlannerIsListedDescribedAndRun) {
  register_straight_once();
  const auto names = planner_names();
  ASSERT_GE(names.size(), 6u);
  EXPECT_EQ(names[0], "apf");  // the built-ins first, in the docs' order
  EXPECT_EQ(names.back(), "test-straight");
  EXPECT_EQ(planner_summary("test-straight"), "straight at the goal");

  const auto params = planner_params(PlannerConfig{.name = "test-straight", .params = {}}, Scale{.radius = 0.3});
  ASSERT_EQ(params.size(), 2u);
  EXPECT_EQ(params[1].key, "lookahead");
  EXPECT_DOUBLE_EQ(params[1].value, 0.6);
  EXPECT_THROW(validate_planner(PlannerConfig{.name = "test-straight", .params = {{"speed_fraction", 2.0}}}),
               InputError);

  Scenario s = test::with_planner(test::thesis("s1-one-static"), "test-straight", 1);
  s.obstacles.clear();  // an open field
  Simulation sim(s);
  const Trace& trace = sim.run();
  ASSERT_EQ(trace.robots.size(), 1u);
  EXPECT_EQ(trace.robots[0].status, RobotStatus::Reached);
}

TEST(Registry, RefusesADuplicateOrMalformedName) {
  register_straight_once();
  auto reg = [](std::string name) {
    return planner_registration<StraightParams, StraightPlanner>(std::move(name), "", std::span(kStraightTable));
  };
  EXPECT_THROW(register_planner(reg("swbfo")), InputError);
  EXPECT_THROW(register_planner(reg("test-straight")), InputError);
  EXPECT_THROW(register_planner(reg("")), InputError);
  EXPECT_THROW(register_planner(reg("a,b")), InputError);
  EXPECT_THROW(register_planner(reg("mine[x=1]")), InputError);
  EXPECT_THROW(register_planner(PlannerRegistration{.name = "no-factory", .summary = "", .describe = {}, .make = {}}),
               InputError);
  EXPECT_THROW((void)planner_summary("no-factory"), InputError);
}

}  // namespace
}  // namespace forage
