#pragma once
// Turns a target point into wheel commands (planning is split from tracking, as in Nav2).
// A unicycle law: turn rate proportional to the heading error, forward speed scaled by
// cos(heading error) so the robot turns on the spot when the target is behind it, and capped so
// it can stop within the remaining distance. The command is then mapped to wheel speeds with
// the turn rate kept and the forward speed reduced if a wheel would exceed its limit.

#include "forage/robot/diff_drive.hpp"

namespace forage {

struct TrackingParams {
  /// Turn rate per radian of heading error [1/s], > 0. for_robot() makes it max_wheel_speed /
  /// radius (4/s for the 0.5 m, 2 m/s robot): the heading settles in the time the robot drives
  /// about a body diameter, so a small fast robot turns as fast, relative to its size, as a
  /// large one and does not circle round targets a step away.
  double heading_gain = 4.0;
  /// Heading error beyond which the robot stops advancing and turns on the spot [rad].
  double turn_in_place = 1.2;

  static TrackingParams for_robot(const RobotParams& robot) {
    return {.heading_gain = robot.max_wheel_speed / robot.radius};
  }
};

WheelCommand track(const DiffDriveState& state, Vec2 target, double max_speed, const RobotParams& robot,
                   const TrackingParams& params = {});

}  // namespace forage
