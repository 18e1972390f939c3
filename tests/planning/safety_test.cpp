// The guard and the escape from moving obstacles (planning/safety.hpp), on hand-made cases.

#include "forage/planning/safety.hpp"

#include <gtest/gtest.h>

#include "forage/metrics/metrics.hpp"
#include "forage/sim/simulation.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

struct OneShape {
  Shape shape;
  SensedObstacle sensed;
  Observation obs;

  OneShape(Pose pose, Vec2 wheels, Shape s, Vec2 velocity = {}) : shape(std::move(s)) {
    sensed.shape = &shape;
    sensed.velocity = velocity;
    sensed.surface = closest_point(shape, pose.position);
    obs.pose = pose;
    obs.wheel_speeds = wheels;
    obs.velocity = from_angle(pose.yaw) * (0.5 * (wheels.x + wheels.y));
    obs.robot_radius = 0.25;
    obs.obstacles = {&sensed, 1};
  }
};

const Scale kJackal{.radius = 0.25, .wheel_base = 0.37, .max_speed = 2.0, .max_accel = 4.0, .sensor_range = 5.0, .dt = 0.05};

TEST(Guard, FreeSpaceKeepsTheSpeed) {
  OneShape w({{0.0, 0.0}, 0.0}, {2.0, 2.0}, Circle{{0.0, 20.0}, 1.0});
  const Guard g = guarded_speed(w.obs, {1.0, 0.0}, 2.0, kJackal, 0.025);
  EXPECT_EQ(g.max_speed, 2.0);
  EXPECT_FALSE(g.stop);
}

TEST(Guard, AnArcThatWouldGrazeAPostIsSlowedOrStopped) {
  // Driving at 1.5 m/s past a post whose surface is 0.05 m beside the body's way, towards a
  // target round it: at full speed the arc would cut into it.
  OneShape w({{0.0, 0.0}, 0.0}, {1.5, 1.5}, Circle{{0.6, 0.42}, 0.075});
  const double horizon = kJackal.max_speed / kJackal.max_accel + 2 * kJackal.dt;
  const Vec2 target{0.5, 0.5};
  ASSERT_LT(predicted_clearance(w.obs, target, 2.0, kJackal, horizon), 0.0);
  const Guard g = guarded_speed(w.obs, target, 2.0, kJackal, 0.025);
  if (!g.stop) {
    EXPECT_GE(predicted_clearance(w.obs, target, g.max_speed, kJackal, horizon), 0.025 - 1e-12);
  }
  EXPECT_LT(g.max_speed, 2.0);
}

// Following another robot 0.08 m behind, both at 1.5 m/s: if the other brakes now, this one,
// braking a tick later, closes 0.075 m. So it must not drive on, though a moving obstacle, which
// follows its path and does not brake, at the same place and speed lets it. (Without this rule
// two robots of the 1,000-robot swarm world met: the one in front, turning away, braked.)
TEST(Guard, ARobotAheadMayBrakeAtAnyMoment) {
  OneShape w({{0.0, 0.0}, 0.0}, {1.5, 1.5}, Circle{{0.58, 0.0}, 0.25}, {1.5, 0.0});
  const Vec2 target{10.0, 0.0};
  const Guard scripted = guarded_speed(w.obs, target, 1.5, kJackal, 0.025);
  EXPECT_FALSE(scripted.stop);
  EXPECT_EQ(scripted.max_speed, 1.5);
  w.sensed.kind = SensedKind::Robot;
  const Guard robot = guarded_speed(w.obs, target, 1.5, kJackal, 0.025);
  EXPECT_TRUE(robot.stop || robot.max_speed < 0.5) << robot.max_speed;  // slows down at once
  EXPECT_TRUE(robot.kept);
}

TEST(Evade, AStandingRobotGivesWayToADiscDrivingAtIt) {
  // A disc 1 m off, coming at 0.5 m/s straight at the robot: standing, it is hit within 2 s,
  // inside the 2.5 s horizon (ten body times).
  OneShape w({{0.0, 0.0}, 0.0}, {0.0, 0.0}, Circle{{1.5, 0.0}, 0.25}, {-0.5, 0.0});
  const Scale s = kJackal;
  ASSERT_LT(moving_threat(w.obs, {0.0, 0.0}, 10.0 * s.body_time()), 0.0);
  const auto away = evade(w.obs, s.body(), 0.05, s);
  ASSERT_TRUE(away);
  EXPECT_GT(moving_threat(w.obs, *away, 0.0), 0.0);
  // Sideways or back, never towards it.
  EXPECT_LE(away->x, 1e-9);
  // Nothing moving: nothing to evade.
  OneShape still({{0.0, 0.0}, 0.0}, {0.0, 0.0}, Circle{{2.0, 0.0}, 0.25});
  EXPECT_FALSE(evade(still.obs, s.body(), 0.05, s));
}

TEST(Evade, TheThesisMovingDiscHitsNoWaitingRobot) {
  // Issue 10: s1-one-moving at seed 50 ended collided while the robot waited for the disc.
  for (std::uint64_t seed : {50u, 1u, 2u, 3u}) {
    const Scenario s = test::with_planner(test::thesis("s1-one-moving"), "swbfo", seed);
    Simulation sim(s);
    const Trace& t = sim.run();
    EXPECT_NE(t.robots[0].status, RobotStatus::Collided) << "seed " << seed;
  }
}

}  // namespace
}  // namespace forage
