#include "forage/planning/bug2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "forage/planning/regulation.hpp"

namespace forage {

double m_line_distance(Vec2 p, Vec2 a, Vec2 b) { return segment_distance(p, a, b); }

Vec2 follow_direction(Vec2 p, Vec2 c, double clearance, double wanted, double gain) {
  const Vec2 n = normalized(p - c);       // from the boundary towards the robot
  const Vec2 tangent{n.y, -n.x};          // the boundary on the right
  const double bend = std::clamp(gain * (clearance - wanted), -1.0, 1.0);  // > 0: too far off
  return normalized(tangent - n * bend);
}

namespace {

/// The clearance of the body at q to the sensed obstacles of the given kinds.
double clearance_at(const Observation& obs, Vec2 q, bool robots) {
  double c = std::numeric_limits<double>::infinity();
  for (const SensedObstacle& o : obs.obstacles) {
    if (!robots && o.kind == SensedKind::Robot) continue;
    c = std::min(c, surface_distance(o, q) - obs.robot_radius);
  }
  return c;
}

Vec2 rotate(Vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace

Bug2Planner::Bug2Planner(const Bug2Params& params, const PlannerContext& context)
    : params_(params), context_(context) {}

PlanStep Bug2Planner::step(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  if (!started_) {
    started_ = true;
    m_start_ = p;
  }
  PlanStep out;
  out.max_speed = regulated_speed(obs, context_.scale);
  const double keep = 0.5 * params_.follow_distance;  // the least clearance a target may have
  const Vec2 to_goal = normalized(obs.goal - p);
  const double goal_distance = distance(p, obs.goal);

  if (following_) {
    const bool on_m_line = m_line_distance(p, m_start_, obs.goal) < params_.leave_tolerance;
    const bool way_free = clearance_at(obs, p + to_goal * params_.step, true) > params_.follow_distance;
    if (on_m_line && goal_distance < hit_goal_distance_ - params_.leave_tolerance && way_free) {
      following_ = false;  // Bug2's leave point
    }
    // Bug2 would declare the goal unreachable on coming back to the hit point. Following "the
    // closest sensed surface" can jump to the facing wall of a corridor, so the robot may come
    // back without having gone round one obstacle: that test is not sound here, and is left out
    // (the robot follows on, and a run that cannot end ends at max_time).
  }

  if (!following_) {
    const Vec2 ahead = p + to_goal * params_.step;
    if (clearance_at(obs, ahead, false) > params_.follow_distance) {
      if (clearance_at(obs, ahead, true) < keep) {
        out.target = p;  // a robot in the way: let it pass
        out.mode = "wait";
        return out;
      }
      out.target = ahead;
      out.mode = "m-line";
      return out;
    }
    following_ = true;
    hit_point_ = p;
    hit_goal_distance_ = goal_distance;
  }

  // Follow the closest static boundary, turning left where it closes in ahead (a concave corner).
  const SensedObstacle* nearest = nullptr;
  for (const SensedObstacle& o : obs.obstacles) {
    if (o.kind == SensedKind::Robot) continue;
    if (nearest == nullptr || o.surface.distance < nearest->surface.distance) nearest = &o;
  }
  out.mode = "follow";
  if (nearest == nullptr) {  // lost it (a moving obstacle that left): back to the m-line
    following_ = false;
    out.target = p + to_goal * params_.step;
    return out;
  }
  const double clearance = nearest->surface.distance - obs.robot_radius;
  Vec2 dir = follow_direction(p, nearest->surface.point, clearance, params_.follow_distance, params_.follow_gain);
  for (int k = 0; k < 8 && clearance_at(obs, p + dir * params_.step, false) < keep; ++k) dir = rotate(dir, 0.3927);
  if (clearance_at(obs, p + dir * params_.step, true) < keep) {
    out.target = p;
    out.mode = "wait";
    return out;
  }
  out.target = p + dir * params_.step;
  return out;
}

}  // namespace forage
