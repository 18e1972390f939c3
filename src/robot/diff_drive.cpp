#include "forage/robot/diff_drive.hpp"

#include <algorithm>
#include <cmath>

namespace forage {

namespace {

/// One wheel's speed after a step: towards the command by at most accel*dt, within +-v_max.
double limited_wheel_speed(double current, double wanted, const RobotParams& robot, double dt) {
  const double v_max = robot.max_wheel_speed;
  const double dv_max = robot.max_wheel_accel * dt;
  wanted = std::clamp(wanted, -v_max, v_max);
  const double next = current + std::clamp(wanted - current, -dv_max, dv_max);
  return std::clamp(next, -v_max, v_max);
}

}  // namespace

DiffDriveState integrate(const DiffDriveState& state, WheelCommand command, const RobotParams& robot,
                         double dt) {
  DiffDriveState next = state;
  next.v_left = limited_wheel_speed(state.v_left, command.v_left, robot, dt);
  next.v_right = limited_wheel_speed(state.v_right, command.v_right, robot, dt);

  const double v = next.linear_speed();
  const double omega = angular_speed(next, robot.wheel_base);
  const double yaw = state.pose.yaw;
  const double dyaw = omega * dt;
  // The exact arc about the instantaneous centre of curvature (thesis eqs. 3.40-3.41, signs as
  // in REP 103), written as its chord: length v*dt*sinc(dyaw/2) along the mid-step heading.
  // Unlike R*(sin(yaw + dyaw) - sin(yaw)) with R = v/omega, this form has no cancellation as
  // omega -> 0 and needs no straight-line special case.
  const double half = 0.5 * dyaw;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  next.pose.position += from_angle(yaw + half) * (v * dt * sinc);
  next.pose.yaw = wrap_angle(yaw + dyaw);
  return next;
}

Pose pose_along_step(const Pose& start, const DiffDriveState& next, double wheel_base, double dt, double f) {
  const double tau = f * dt;
  const double half = 0.5 * angular_speed(next, wheel_base) * tau;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  return {start.position + from_angle(start.yaw + half) * (next.linear_speed() * tau * sinc),
          wrap_angle(start.yaw + 2.0 * half)};
}

}  // namespace forage
