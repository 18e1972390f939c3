#include "straight_planner.hpp"

#include <algorithm>
#include <span>

namespace custom {

StraightPlanner::StraightPlanner(StraightParams params, const forage::PlannerContext& context)
    : params_(params), scale_(context.scale) {}

forage::PlanStep StraightPlanner::step(const forage::Observation& obs) {
  const forage::Vec2 p = obs.pose.position;
  const forage::Vec2 to_goal = obs.goal - p;
  const double d = forage::norm(to_goal);
  forage::PlanStep plan{.target = obs.goal, .max_speed = params_.speed};
  if (d <= 0.0) return plan;
  // Look as far ahead as the robot needs to stop from its speed, plus the clearance, and never
  // past the goal.
  const double ahead = std::min(d, params_.clearance + scale_.stopping_distance() + params_.speed * scale_.dt);
  const forage::Vec2 end = p + to_goal * (ahead / d);
  for (const forage::SensedObstacle& o : obs.obstacles) {
    if (forage::swept_surface_distance(o, p, end) - obs.robot_radius < params_.clearance) {
      plan.target = p;
      plan.status = forage::PlanStatus::Stuck;
      plan.mode = "blocked";
      return plan;
    }
  }
  return plan;
}

forage::PlannerRegistration straight_registration() {
  return forage::planner_registration<StraightParams, StraightPlanner>(
      "straight", "straight at the goal, stopping before anything in the way (examples/custom_planner)",
      std::span(kStraightParamTable));
}

}  // namespace custom
