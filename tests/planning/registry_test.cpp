// The public registration API: a planner written outside the library is registered with a
// name, a summary, a parameter table and a factory, then runs like a built-in.

#include <gtest/gtest.h>

#include <map>

#include "forage/planning/registry.hpp"
#include "forage/planning/rng.hpp"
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

TEST(RobotCollisions, BlindRobotsThatMeetAreEachCollidedAndNoOverlapGoesUnseen) {
  // Robots that drive straight at their goals, blind to each other, across one field: every
  // pair that meets must be caught the tick its bodies overlap (both stop there, collided), and
  // no two robots still running may overlap at any recorded tick.
  register_straight_once();
  Scenario s = test::with_planner(test::thesis("s1-one-static"), "test-straight", 1);
  s.obstacles.clear();
  s.robots.clear();
  s.sim.max_time = 60.0;
  Rng rng(11);
  const double r = s.robot.radius;
  const Vec2 lo = s.bounds.min + Vec2{5.0, 5.0}, hi = lo + Vec2{40.0, 40.0};
  auto at = [&](double u, double v) { return Vec2{lo.x + u * (hi.x - lo.x), lo.y + v * (hi.y - lo.y)}; };
  while (s.robots.size() < 80) {
    const Vec2 start = at(rng.uniform(), rng.uniform());
    bool apart = true;
    for (const RobotSpec& o : s.robots) apart = apart && distance(o.start, start) > 3.0 * r;
    if (!apart) continue;
    s.robots.push_back({.name = "r" + std::to_string(s.robots.size()), .start = start,
                        .goal = at(rng.uniform(), rng.uniform())});
  }
  validate(s);
  Simulation sim(s, nullptr, {.record_every = 1});
  const Trace& trace = sim.run();
  const auto& robots = trace.robots;
  int collided = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].status != RobotStatus::Collided) continue;
    ++collided;
    const Vec2 end = robots[i].samples.back().pose.position;
    bool partner = false;
    for (std::size_t j = 0; j < robots.size(); ++j) {
      partner = partner || (j != i && robots[j].status == RobotStatus::Collided &&
                            robots[j].end_time == robots[i].end_time &&
                            distance(robots[j].samples.back().pose.position, end) < 2.0 * r);
    }
    EXPECT_TRUE(partner) << robots[i].name << " collided with no robot";
  }
  EXPECT_GE(collided, 10);
  // Every recorded tick: no two robots that were still running then overlap.
  std::map<double, std::vector<std::pair<std::size_t, Vec2>>> by_time;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (const Sample& x : robots[i].samples) {
      if (x.t < robots[i].end_time) by_time[x.t].emplace_back(i, x.pose.position);
    }
  }
  for (const auto& [t, bodies] : by_time) {
    for (std::size_t a = 0; a < bodies.size(); ++a) {
      for (std::size_t b = a + 1; b < bodies.size(); ++b) {
        ASSERT_GE(distance(bodies[a].second, bodies[b].second), 2.0 * r)
            << robots[bodies[a].first].name << " and " << robots[bodies[b].first].name << " overlap at t = " << t;
      }
    }
  }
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
