#pragma once
// Differential-drive kinematics in the REP 103 convention (x forward, yaw counter-clockwise),
// after the thesis's model (eqs. 3.29-3.48); docs/kinematics.md says where we differ.
//
//   v = (v_r + v_l) / 2,   omega = (v_r - v_l) / L
//   x' = v cos(yaw),  y' = v sin(yaw),  yaw' = omega
//
// Wheel speeds first move towards the command within max_wheel_accel*dt, are clamped to
// max_wheel_speed, and are then held for the step, which is integrated exactly (an arc about
// the instantaneous centre of curvature).

#include "forage/geometry/pose.hpp"
#include "forage/robot/robot_params.hpp"

namespace forage {

struct DiffDriveState {
  Pose pose;
  double v_left = 0.0;   ///< left wheel speed [m/s]
  double v_right = 0.0;  ///< right wheel speed [m/s]

  double linear_speed() const { return 0.5 * (v_left + v_right); }
};

struct WheelCommand {
  double v_left = 0.0;   ///< [m/s]
  double v_right = 0.0;  ///< [m/s]
};

inline double angular_speed(const DiffDriveState& s, double wheel_base) {
  return (s.v_right - s.v_left) / wheel_base;
}

/// One step of dt [s]: apply the acceleration and speed limits to the command, then
/// integrate the pose exactly with the resulting wheel speeds.
DiffDriveState integrate(const DiffDriveState& state, WheelCommand command, const RobotParams& robot,
                         double dt);

/// The pose a fraction f in [0, 1] of the way along the step integrate() drove from start to
/// next (next's wheel speeds held for dt [s]): the same exact arc, cut at time f·dt.
Pose pose_along_step(const Pose& start, const DiffDriveState& next, double wheel_base, double dt, double f);

}  // namespace forage
