#include "forage/robot/tracking_controller.hpp"

#include <algorithm>
#include <cmath>

namespace forage {

WheelCommand track(const DiffDriveState& state, Vec2 target, double max_speed, const RobotParams& robot,
                   const TrackingParams& params) {
  const Vec2 to_target = target - state.pose.position;
  const double dist = norm(to_target);
  if (dist < 1e-9) return {};

  const double v_max = robot.max_wheel_speed;
  const double alpha = wrap_angle(angle_of(to_target) - state.pose.yaw);
  // The turn rate: proportional to the heading error, but never faster than the wheels can
  // brake the turn within the error that is left (half their angular deceleration, for the
  // tick of delay), or the heading overshoots and a small, quick robot circles its target.
  const double turn_decel = 2.0 * robot.max_wheel_accel / robot.wheel_base;  // [rad/s^2]
  const double turn_cap = std::sqrt(turn_decel * std::abs(alpha));
  const double omega = std::clamp(params.heading_gain * alpha, -turn_cap, turn_cap);
  // Half the wheel-speed difference that the turn rate needs; a wheel can give at most v_max.
  const double half_turn = std::clamp(omega * 0.5 * robot.wheel_base, -v_max, v_max);

  double v = 0.0;
  if (std::abs(alpha) < params.turn_in_place) {
    v = std::min(max_speed, v_max) * std::cos(alpha);
    // Arrive, do not overshoot: the speed from which the wheels can still stop within dist.
    v = std::min(v, std::sqrt(2.0 * robot.max_wheel_accel * dist));
    // Keep the turn rate; give up forward speed when a wheel would exceed its limit.
    v = std::clamp(v, 0.0, v_max - std::abs(half_turn));
  }
  return {v - half_turn, v + half_turn};
}

}  // namespace forage
