#pragma once
// The last check between a planner's target and the wheels, shared by the planners that use it
// (Nav2's collision monitor, in the planner's own terms): the tracking controller's drive
// towards the target is predicted, tick by tick with the robot's acceleration limits, over the
// time the robot needs to stop, against what the sensor sees (moving obstacles and other robots
// moved on at their velocities). A target is checked as a segment when it is chosen; the robot
// drives an arc to it, and an arc bulges. This catches the bulge.

#include <optional>

#include "forage/geometry/vec2.hpp"
#include "forage/planning/planner.hpp"
#include "forage/planning/scale.hpp"
#include "forage/sensing/observation.hpp"

namespace forage {

/// The least clearance (signed distance of the body's surface) to the sensed obstacles along
/// the robot's predicted drive towards target with the speed cap max_speed, over horizon
/// seconds in ticks of scale.dt [m]. Obstacles further than the drive can reach are not looked at.
double predicted_clearance(const Observation& obs, Vec2 target, double max_speed, const Scale& scale,
                           double horizon);

struct Guard {
  double max_speed = 0.0;  ///< the speed cap to drive towards the target with [m/s]
  bool stop = false;       ///< no cap is safe: brake both wheels (target the robot's own position)
};

/// The largest speed cap of max_speed, max_speed/2, ... max_speed/16, then 0 (a turn on the
/// spot), at which the predicted drive keeps `keep` [m] of clearance, or does not come closer
/// than the robot is now when it is already within keep; stop when none does. The horizon is
/// the time to stop from top speed plus two ticks.
Guard guarded_speed(const Observation& obs, Vec2 target, double max_speed, const Scale& scale, double keep);

/// The guard applied to a planner's step: its speed cap becomes guarded_speed's for keeping a
/// tenth of the radius, and when no cap is safe its target becomes the robot's own position
/// (mode `brake`). What bfo and swbfo do with every step.
void guard_step(const Observation& obs, const Scale& scale, PlanStep& out);

/// The least clearance of the body standing at p to the moving obstacles (other robots
/// among them) over the next horizon seconds, each moved on at its velocity [m].
double moving_threat(const Observation& obs, Vec2 p, double horizon);

/// Getting out of the way: when a moving obstacle or robot will come within `keep` [m] of the
/// body within the horizon (ten body times) while the robot stands still, the point of the
/// circle of radius `step` round it, in 36 directions, that the body can reach straight and
/// safely (keeping `keep` from every static obstacle all the way) and that stays clearest of
/// the moving ones over the horizon, driving there at top speed; none when nothing threatens,
/// or when no such point is clearer than standing still.
std::optional<Vec2> evade(const Observation& obs, double step, double keep, const Scale& scale);

}  // namespace forage
