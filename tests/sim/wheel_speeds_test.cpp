// A PlanStep that carries wheel speeds drives the wheels itself, past the tracking controller,
// within the robot's acceleration and speed limits (the Python planners' way to return them).

#include <gtest/gtest.h>

#include <cmath>

#include "forage/planning/registry.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

/// Asks for the left wheel backwards and the right forwards, beyond the limit: a turn on the spot.
class SpinPlanner : public LocalPlanner {
 public:
  std::string_view name() const override { return "test-spin"; }
  PlanStep step(const Observation& obs) override {
    PlanStep s;
    s.target = obs.goal;  // ignored: the wheel speeds win
    s.wheel_speeds = Vec2{-10.0, 10.0};
    s.mode = "spin";
    return s;
  }
};

void register_spin_once() {
  static const bool done = [] {
    register_planner({.name = "test-spin",
                      .summary = "turns on the spot",
                      .describe = [](const PlannerConfig&, const Scale&) { return std::vector<ParamInfo>{}; },
                      .make = [](const PlannerConfig&, const PlannerContext&) -> std::unique_ptr<LocalPlanner> {
                        return std::make_unique<SpinPlanner>();
                      }});
    return true;
  }();
  (void)done;
}

TEST(WheelSpeeds, DriveTheWheelsWithinTheRobotsLimits) {
  register_spin_once();
  Scenario s = test::with_planner(test::thesis("s1-one-static"), "test-spin", 1);
  s.sim.max_time = 2.0;
  Simulation sim(s);
  const Trace& trace = sim.run();
  const RobotTrace& r = trace.robots[0];
  EXPECT_EQ(r.status, RobotStatus::Timeout);
  const double accel_step = s.robot.max_wheel_accel * s.sim.dt;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const Sample& a = r.samples[k - 1];
    const Sample& b = r.samples[k];
    EXPECT_DOUBLE_EQ(b.v_left, -b.v_right);  // on the spot, never forward
    EXPECT_LE(std::abs(b.v_right), s.robot.max_wheel_speed);
    EXPECT_LE(std::abs(b.v_right - a.v_right), accel_step + 1e-12);
    EXPECT_NEAR(b.pose.position.x, r.samples[0].pose.position.x, 1e-9);
    EXPECT_NEAR(b.pose.position.y, r.samples[0].pose.position.y, 1e-9);
    EXPECT_EQ(b.mode, "spin");
  }
  // Up to the speed limit within the acceleration limit, then held there.
  EXPECT_DOUBLE_EQ(r.samples.back().v_right, s.robot.max_wheel_speed);
  EXPECT_DOUBLE_EQ(r.samples[1].v_right, accel_step);
}

}  // namespace
}  // namespace forage
