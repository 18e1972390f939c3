#pragma once
// What every scale-derived default is derived from: the robot's body and drive, its sensor and
// the tick. A planner parameter that is a length, a time or a speed has a rule in its table
// (planning/params.hpp) that turns a Scale into its default, so that a world of any size needs no
// tuning. The reference robot (radius 0.5 m, 2 m/s, 15 m sensor: the thesis's) gives every default
// the value it had when the thesis's 200 m worlds were the only ones.

#include <algorithm>

namespace forage {

struct Scale {
  double radius = 0.5;         ///< body radius [m]
  double wheel_base = 0.5;     ///< distance between the wheels [m]
  double max_speed = 2.0;      ///< top speed, the wheels' speed limit [m/s]
  double max_accel = 4.0;      ///< wheel acceleration limit [m/s^2]
  double sensor_range = 15.0;  ///< [m]
  double dt = 0.05;            ///< tick [s]

  /// One body diameter [m]: the length unit of the defaults.
  constexpr double body() const { return 2.0 * radius; }
  /// The time to drive one body diameter at top speed [s]: the time unit of the defaults.
  constexpr double body_time() const { return body() / max_speed; }
  /// The distance in which the robot stops from top speed [m].
  constexpr double stopping_distance() const { return max_speed * max_speed / (2.0 * max_accel); }
};

}  // namespace forage
