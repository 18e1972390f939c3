#pragma once
// The conformance test every forage planner passes, for any planner's author to run with
// GoogleTest (OMPL's planner tests): in one test file,
//
//   #include <forage/testing/conformance.hpp>
//   FORAGE_PLANNER_CONFORMANCE(Straight, "straight", "straight[clearance=2]")
//
// registers, for each planner (a name or a variant NAME[KEY=VALUE,...], as `forage bench
// --planners` takes them), four tests on two small worlds built here:
//   PhysicallyValid       both worlds: no collision, and the trace keeps the robot's limits
//                         (check_physical_validity: speeds, accelerations, bounds, overlap)
//   Deterministic         both worlds run twice with one seed give the same trace, bit for bit:
//                         once serially, once with its robots last first, each on a thread of
//                         its own (as forage run --threads may run them), so that a planner
//                         sharing state between its robots or keeping it per thread fails
//   ReachesOpenFieldGoal  two robots cross an empty field to their goals
//   StopsCleanlyInTrap    a U-shaped wall opens towards the robot across its way: the robot
//                         reaches the goal, or ends stuck or unreachable, declared before the
//                         time limit; it never collides and never runs into the timeout
// The planner must be registered when the tests run (register_planner() in main, or before
// RUN_ALL_TESTS). The functions below can be called alone for a test of one's own.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "forage/metrics/metrics.hpp"
#include "forage/planning/registry.hpp"
#include "forage/sim/simulation.hpp"
#include "forage/validation/validate.hpp"

namespace forage::conformance {

/// The planner of a variant text, as a scenario's `planner:` would give it.
inline PlannerConfig conformance_planner(const std::string& variant) {
  const PlannerVariant v = parse_planner_variant(variant, "planner");
  return {.name = v.name, .params = v.params};
}

/// Two robots, 40 m apart from their goals, across an empty 60 m field (the reference robot).
inline Scenario open_field(const std::string& planner, std::uint64_t seed = 1) {
  Scenario s;
  s.name = "conformance-open-field";
  s.bounds = {{-30.0, -30.0}, {30.0, 30.0}};
  s.robots = {{.name = "r1", .start = {-20.0, -3.0}, .yaw = {}, .goal = Vec2{20.0, -3.0}},
              {.name = "r2", .start = {-20.0, 3.0}, .yaw = {}, .goal = Vec2{20.0, 3.0}}};
  s.planner = conformance_planner(planner);
  s.sim.max_time = 120.0;
  s.sim.seed = seed;
  validate(s);
  return s;
}

/// A U-shaped wall, 12 m wide and 8 m deep, open towards the robot, between it and the goal.
inline Scenario trap(const std::string& planner, std::uint64_t seed = 1) {
  Scenario s;
  s.name = "conformance-trap";
  s.bounds = {{-30.0, -30.0}, {30.0, 30.0}};
  s.goal = Vec2{0.0, 20.0};
  s.obstacles = {Obstacle{.shape = Wall{.points = {{-6.0, 0.0}, {-6.0, 8.0}, {6.0, 8.0}, {6.0, 0.0}},
                                        .thickness = 1.0}, .velocity = {}}};
  s.robots = {{.name = "r1", .start = {0.0, -15.0}, .yaw = {}, .goal = {}}};
  s.planner = conformance_planner(planner);
  s.sim.max_time = 300.0;
  s.sim.seed = seed;
  validate(s);
  return s;
}

/// Adds a failure for every physical violation and every collision in a run of s.
inline void expect_physically_valid(const Scenario& s, const World& world, const Trace& trace) {
  const std::string run = s.name + " " + s.planner.name + " seed " + std::to_string(s.sim.seed);
  for (const Violation& v : check_physical_validity(s, world, trace)) {
    ADD_FAILURE() << run << ": " << v.robot << " at t=" << v.t << ": " << v.what;
  }
  for (const RobotTrace& r : trace.robots) EXPECT_NE(r.status, RobotStatus::Collided) << run << " " << r.name;
}

/// Runs s and checks it as above.
inline void expect_physically_valid(const Scenario& s) {
  Simulation sim(s);
  expect_physically_valid(s, sim.world(), sim.run());
}

/// Runs each robot's work on a thread of its own, one after another, the last robot first: any
/// executor may run robots in any order and on any thread, so a planner whose robots share
/// state (a static counter, a global generator) or that keeps it per thread gives another trace
/// under it, every time, not only when a race happens to go the other way.
class ReversedThreadsExecutor final : public Executor {
 public:
  void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) override {
    for (std::size_t i = n; i-- > 0;) {
      std::exception_ptr error;
      std::thread([&] {
        try {
          body(i, i + 1);
        } catch (...) {
          error = std::current_exception();
        }
      }).join();
      if (error) std::rethrow_exception(error);
    }
  }
};

/// Runs s twice, serially and under ReversedThreadsExecutor, and adds a failure where the two
/// traces differ.
inline void expect_deterministic(const Scenario& s) {
  ReversedThreadsExecutor reversed;
  Simulation first(s);
  Simulation second(s, nullptr, {.executor = &reversed});
  const Trace& a = first.run();
  const Trace& b = second.run();
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const RobotTrace& x = a.robots[i];
    const RobotTrace& y = b.robots[i];
    EXPECT_EQ(to_string(x.status), to_string(y.status)) << s.name << " " << x.name;
    EXPECT_EQ(x.end_time, y.end_time) << s.name << " " << x.name;
    ASSERT_EQ(x.samples.size(), y.samples.size()) << s.name << " " << x.name;
    for (std::size_t k = 0; k < x.samples.size(); ++k) {
      const Sample& p = x.samples[k];
      const Sample& q = y.samples[k];
      const bool same = p.t == q.t && p.pose.position.x == q.pose.position.x && p.pose.position.y == q.pose.position.y &&
                        p.pose.yaw == q.pose.yaw && p.v_left == q.v_left && p.v_right == q.v_right && p.mode == q.mode;
      if (!same) {
        ADD_FAILURE() << s.name << " " << x.name << ": the runs part at t=" << p.t
                      << " (the second ran the robots last first, each on a thread of its own: do they share state?)";
        return;
      }
    }
  }
  EXPECT_EQ(a.virtual_obstacles.size(), b.virtual_obstacles.size()) << s.name;
}

/// Adds a failure for every robot of s that does not reach its goal.
inline void expect_reaches_goal(const Scenario& s) {
  Simulation sim(s);
  for (const RobotTrace& r : sim.run().robots) {
    EXPECT_EQ(to_string(r.status), "reached") << s.name << " " << s.planner.name << " " << r.name;
  }
}

/// Adds a failure for every robot of s that collides or runs into the time limit.
inline void expect_clean_stop(const Scenario& s) {
  Simulation sim(s);
  for (const RobotTrace& r : sim.run().robots) {
    EXPECT_TRUE(r.status == RobotStatus::Reached || r.status == RobotStatus::Stuck ||
                r.status == RobotStatus::Unreachable)
        << s.name << " " << s.planner.name << " " << r.name << ": " << to_string(r.status);
    EXPECT_LT(r.end_time, s.sim.max_time) << s.name << " " << s.planner.name << " " << r.name;
  }
}

/// A test name from a variant: its letters and digits, '_' for the rest.
inline std::string conformance_test_name(const std::string& variant) {
  std::string n = variant;
  for (char& c : n) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
  }
  return n;
}

}  // namespace forage::conformance

/// The four conformance tests (above) for each planner variant given, as test suite Suite.
#define FORAGE_PLANNER_CONFORMANCE(Suite, ...)                                                              \
  class Suite : public ::testing::TestWithParam<std::string> {};                                           \
  TEST_P(Suite, PhysicallyValid) {                                                                         \
    ::forage::conformance::expect_physically_valid(::forage::conformance::open_field(GetParam()));                 \
    ::forage::conformance::expect_physically_valid(::forage::conformance::trap(GetParam()));                       \
  }                                                                                                        \
  TEST_P(Suite, Deterministic) {                                                                           \
    ::forage::conformance::expect_deterministic(::forage::conformance::open_field(GetParam(), 7));                 \
    ::forage::conformance::expect_deterministic(::forage::conformance::trap(GetParam(), 7));                       \
  }                                                                                                        \
  TEST_P(Suite, ReachesOpenFieldGoal) {                                                                    \
    ::forage::conformance::expect_reaches_goal(::forage::conformance::open_field(GetParam()));                     \
  }                                                                                                        \
  TEST_P(Suite, StopsCleanlyInTrap) { ::forage::conformance::expect_clean_stop(::forage::conformance::trap(GetParam())); } \
  INSTANTIATE_TEST_SUITE_P(Planners, Suite, ::testing::Values(__VA_ARGS__),                                \
                           [](const ::testing::TestParamInfo<std::string>& param_info) {                         \
                             return ::forage::conformance::conformance_test_name(param_info.param);                  \
                           })
