#include "forage/planning/apf.hpp"

#include <algorithm>

namespace forage {

Vec2 apf_attractive_force(Vec2 q, Vec2 goal, double k_att) { return (goal - q) * k_att; }

Vec2 apf_repulsive_force(Vec2 q, Vec2 closest, double body, double k_rep, double d0) {
  const Vec2 away = q - closest;
  const double centre_distance = norm(away);
  const double rho = centre_distance - body;
  if (rho > d0 || centre_distance <= 0.0) return {};
  // Below a millimetre the force is already far beyond any attraction; the floor keeps it finite.
  const double r = std::max(rho, 1e-3);
  const double magnitude = k_rep * (1.0 / r - 1.0 / d0) / (r * r);
  return away * (magnitude / centre_distance);
}

ApfPlanner::ApfPlanner(const ApfParams& params, const PlannerContext& context)
    : params_(params),
      context_(context),
      monitor_(params.stuck_window, params.stuck_distance, context.scale.dt) {}

PlanStep ApfPlanner::step(const Observation& obs) {
  const Vec2 q = obs.pose.position;
  Vec2 force = apf_attractive_force(q, obs.goal, params_.k_att);
  for (const SensedObstacle& o : obs.obstacles) {
    Vec2 closest = o.surface.point;
    if (o.surface.distance < 0.0) closest = q + (q - closest);  // inside: push out, not further in
    force += apf_repulsive_force(q, closest, obs.robot_radius, params_.k_rep, params_.d0);
  }
  for (const VirtualObstacle& v : obs.virtual_obstacles) {
    const Vec2 closest = v.center + normalized(q - v.center) * v.radius;
    force += apf_repulsive_force(q, closest, obs.robot_radius, params_.k_rep, params_.d0);
  }

  PlanStep out;
  out.mode = "descend";
  out.target = q + normalized(force) * params_.step;
  if (monitor_.update(q)) {
    out.status = PlanStatus::Stuck;
    out.mode = "stuck";
  }
  return out;
}

}  // namespace forage
