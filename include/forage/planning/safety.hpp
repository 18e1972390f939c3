#pragma once
// The last check between a planner's target and the wheels, shared by the planners that use it
// (Nav2's collision monitor, in the planner's own terms): the tracking controller's drive
// towards the target is predicted, tick by tick with the robot's acceleration limits, over the
// time the robot needs to stop, against what the sensor sees (moving obstacles moved on at their
// velocities; other robots anywhere between braking as hard as the body can and moving on, since
// each may brake at any moment). A target is checked as a segment when it is chosen; the robot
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
  bool stop = false;       ///< brake both wheels (target the robot's own position)
  bool kept = true;        ///< the drive keeps the clearance asked for; false: the least bad one
};

/// The largest speed cap of max_speed, max_speed/2, ... max_speed/16, then 0 (a turn on the
/// spot), at which the predicted drive keeps `keep` [m] of clearance, or does not come closer
/// than the robot is now when it is already within keep. The drive is predicted over the time
/// to stop from top speed plus two ticks, and also braked to a stop after one tick: so braking
/// stays a safe way out next tick. When no cap does, brake; and when braking does not keep it
/// either (an obstacle newly in view), the least bad of braking and the caps (kept = false).
Guard guarded_speed(const Observation& obs, Vec2 target, double max_speed, const Scale& scale, double keep);

/// The guard applied to a planner's step, what bfo, swbfo, bug2 and tangentbug do with every step:
/// its speed cap becomes guarded_speed's for keeping a tenth of the radius. When no cap of the
/// new target is safe, the drive the guard let through last tick goes on, if it still keeps
/// the clearance (a planner that changes its mind close to an obstacle is not left without a
/// safe way: the one checked a tick ago over the time to stop still is one, less a tick);
/// else the least bad of the caps and braking (mode `brake`, target the robot's own position).
class StepGuard {
 public:
  explicit StepGuard(const Scale& scale) : scale_(scale) {}
  void apply(const Observation& obs, PlanStep& out);

 private:
  Scale scale_;
  bool last_valid_ = false;
  Vec2 last_target_;
  double last_cap_ = 0.0;
};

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
