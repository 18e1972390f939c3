// Issue 11.4: a long time step must not let a robot drive through a wall, and the number of
// ticks and of collision points per step are bounded at validation.
#include <gtest/gtest.h>

#include "forage/error.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

// A 0.5 m wall across the whole arena closes the way to the goal; a step of dt 10 s drives 20 m.
Scenario walled_off(const std::string& planner) {
  Scenario s;
  s.name = "walled-off";
  s.bounds = {{-50.0, -50.0}, {50.0, 50.0}};
  s.goal = Vec2{0.0, 15.0};
  s.obstacles = {Obstacle{.shape = Wall{.points = {{-60.0, 0.0}, {60.0, 0.0}}, .thickness = 0.5}, .velocity = {}}};
  s.robots = {{.name = "r1", .start = {0.0, -15.0}}};
  s.planner.name = planner;
  s.sim.dt = 10.0;
  s.sim.max_time = 200.0;
  validate(s);
  return s;
}

TEST(LongStep, NoPlannerTunnelsThroughAWall) {
  for (const char* planner : {"apf", "bug2", "bfo", "swbfo", "tangentbug"}) {
    Simulation sim(walled_off(planner));
    const Trace& t = sim.run();
    const RobotTrace& r = t.robots[0];
    EXPECT_NE(r.status, RobotStatus::Reached) << planner;
    for (const Sample& s : r.samples) {
      EXPECT_LT(s.pose.position.y, 0.25 + 0.5) << planner << " at t = " << s.t;
    }
  }
}

TEST(LongStep, ACollisionStopsTheBodyWhereItHit) {
  Simulation sim(walled_off("apf"));
  const RobotTrace& r = sim.run().robots[0];
  ASSERT_EQ(r.status, RobotStatus::Collided);
  // Stopped at the first swept point whose body overlaps the wall: within r/2 of contact.
  EXPECT_GT(r.samples.back().pose.position.y, -0.75 - 0.25 - 1e-9);
  EXPECT_LT(r.samples.back().pose.position.y, -0.25);
}

std::string error_of(const Scenario& s) {
  try {
    validate(s);
    return "accepted";
  } catch (const InputError& e) {
    return e.field() + ": " + e.what();
  }
}

TEST(LongStep, TicksAreBounded) {
  Scenario s = walled_off("apf");
  s.sim.dt = 1e-308;
  EXPECT_EQ(error_of(s), "sim.dt: too small: a run may last at most 1000000 ticks, and sim.max_time / sim.dt = inf");
  s.sim.dt = 1e-4;
  EXPECT_EQ(error_of(s), "sim.dt: too small: a run may last at most 1000000 ticks, and sim.max_time / sim.dt = 2e+06");
  s.sim.dt = 2e-4;
  EXPECT_EQ(error_of(s), "accepted");
}

TEST(LongStep, OneStepDrivesAtMostAHundredRadii) {
  Scenario s = walled_off("apf");
  s.sim.dt = 25.0;  // 2 m/s for 25 s = 50 m = 100 radii: the limit
  EXPECT_EQ(error_of(s), "accepted");
  s.sim.dt = 30.0;
  EXPECT_EQ(error_of(s),
            "sim.dt: too long for the body: one step may drive robot.max_wheel_speed * sim.dt = 60 m, at most 100 "
            "robot radii (50 m)");
  s.sim.dt = 0.05;
  s.robot.max_wheel_speed = 1e300;
  EXPECT_NE(error_of(s), "accepted");
}

}  // namespace
}  // namespace forage
