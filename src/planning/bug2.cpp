#include "forage/planning/bug2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "forage/planning/range_scan.hpp"

namespace forage {

double m_line_distance(Vec2 p, Vec2 a, Vec2 b) { return segment_distance(p, a, b); }

FollowRay follow_ray(const RangeScan& scan, double heading, double length) {
  const int n = scan.size();
  int from = -1;
  for (int i = 0; i < n; ++i) {
    if (!scan.blocked(i)) continue;
    if (wrap_angle(scan.angle(i) - heading) > 0.26) continue;  // on the left: not the followed side
    if (from < 0 || scan.rho[i] < scan.rho[from]) from = i;
  }
  if (from < 0) return {.lost = true, .ray = -1};
  for (int k = 1; k < n; ++k) {
    const int i = (from + k) % n;
    if (scan.rho[i] >= std::min(length, scan.range)) return {.lost = false, .ray = i};
  }
  return {.lost = false, .ray = -1};
}


Bug2Planner::Bug2Planner(const Bug2Params& params, const PlannerContext& context)
    : params_(params),
      context_(context),
      guard_(context.scale),
      scan_memory_(kScanMemoryCell * context.scale.body(), kScanMemoryHorizon * context.scale.body_time()) {}

PlanStep Bug2Planner::step(const Observation& observed) {
  return step_from_scan(observed, scan_memory_, guard_, [this](const Observation& obs) { return plan(obs); });
}

PlanStep Bug2Planner::plan(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  if (!started_) {
    started_ = true;
    m_start_ = p;
  }
  PlanStep out;
  const Vec2 to_goal = normalized(obs.goal - p);
  const double goal_distance = distance(p, obs.goal);
  // The scan of the obstacles grown by the radius and follow_distance, ray 0 towards the goal:
  // a ray free for `step` is a way that keeps follow_distance all along. Robots below this one
  // are obstacles, the others are waited for (so two robots never wait for each other).
  const double inflation = obs.robot_radius + params_.follow_distance;
  const double range = std::max(obs.sensor_range - inflation, 1e-3);
  const int rays = std::clamp(static_cast<int>(std::lround(params_.rays)), 8, 3600);
  const RangeScan scan = range_scan(p, obs.obstacles, inflation, rays, range, angle_of(to_goal), context_.robot_index);
  const double reach = std::min(params_.step, goal_distance);
  const bool goal_way_free = scan.rho[0] >= std::min(reach, scan.range);
  out.max_speed = ahead_speed(scan, obs.pose.yaw, context_.scale);  // the guard does the rest

  if (following_) {
    const bool on_m_line = m_line_distance(p, m_start_, obs.goal) < params_.leave_tolerance;
    if (on_m_line && goal_distance < hit_goal_distance_ - params_.leave_tolerance && goal_way_free) {
      following_ = false;  // Bug2's leave point
    }
    // Bug2 would declare the goal unreachable on coming back to the hit point. The followed
    // boundary is the grown obstacles' as the sensor shows them, which changes as the robot
    // moves (a gap opens to view, a moving obstacle passes): that test is not sound here, and
    // is left out (the robot follows on, and a run that cannot end ends at max_time).
  }

  if (!following_) {
    if (goal_way_free) return drive(obs, p + to_goal * reach, "m-line", out);
    following_ = true;
    hit_point_ = p;
    hit_goal_distance_ = goal_distance;
    heading_ = to_goal;
  }

  out.mode = "follow";
  const FollowRay f = follow_ray(scan, angle_of(heading_), params_.step);
  if (f.lost) {  // nothing on the right within range (a moving obstacle left): back to the m-line
    following_ = false;
    return drive(obs, p + to_goal * reach, "m-line", out);
  }
  if (f.ray < 0) {  // walled in within a step all round: wait for the way to clear
    out.target = p;
    out.mode = "wait";
    return out;
  }
  heading_ = scan.direction(f.ray);
  return drive(obs, p + heading_ * params_.step, "follow", out);
}

PlanStep Bug2Planner::drive(const Observation& obs, Vec2 target, std::string_view mode, PlanStep out) const {
  if (robot_clearance(obs, target, context_.robot_index) < 0.5 * params_.follow_distance) {
    out.target = obs.pose.position;  // another robot this one gives way to near the target: let it pass
    out.mode = "wait";
    return out;
  }
  out.target = target;
  out.mode = mode;
  return out;
}

}  // namespace forage
