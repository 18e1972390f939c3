#pragma once
// Bug2 (planner `bug2`), after Lumelsky & Stepanov, "Path-planning strategies for a point mobile
// automaton moving amidst unknown obstacles of arbitrary shape", Algorithmica 2, 1987.
//
// The robot drives along the m-line, the segment from its start to its goal. When an obstacle
// blocks the way it follows the obstacle's boundary, keeping it on its right at
// `follow_distance`, until it meets the m-line again closer to the goal than where it left it
// and the way to the goal is free; then it drives along the m-line again. For a point robot
// that follows one boundary exactly it is complete in unknown worlds, at the price of long paths
// round long obstacles.
//
// Departures from the paper: the robot is a disc, so it follows the boundary of the obstacles
// grown by its radius and `follow_distance`, read off a range scan of them (follow_ray), and
// "meets the m-line" within `leave_tolerance`. Grown obstacles that touch are one boundary, so a
// cluster of posts is followed as one obstacle and a gap narrower than the grown margins is
// closed. The boundary is what the sensor returns, which changes as the robot moves, so the
// paper's "back at the hit point: unreachable" test is not sound here and is left out. Other
// robots above this one's index are waited for, those below are obstacles (no waiting cycles).

#include "forage/planning/params.hpp"
#include "forage/planning/planner.hpp"
#include "forage/planning/range_scan.hpp"
#include "forage/planning/safety.hpp"
#include "forage/planning/scan_memory.hpp"

namespace forage {

struct Bug2Params {
  double step = 1.0;              ///< lookahead of the target [m], > 0; default one body diameter
  /// Clearance kept from the followed boundary [m], > 0; default 0.2 body diameters. Gaps
  /// narrower than 2 (radius + follow_distance) are closed to the boundary follower.
  double follow_distance = 0.2;
  double leave_tolerance = 0.5;   ///< distance to the m-line that counts as on it [m], > 0; default one radius
  double rays = 360;              ///< rays of the range scan that boundary following reads, 8..3600 (rounded)
};

inline constexpr ParamSpec<Bug2Params> kBug2ParamTable[] = {
    {"step", &Bug2Params::step, 0.0, kNoLimit, true, "m", "lookahead of the target", "2·radius",
     [](const Scale& s) { return s.body(); }},
    {"follow_distance", &Bug2Params::follow_distance, 0.0, kNoLimit, true, "m",
     "clearance kept from the followed boundary", "0.2·(2·radius)", [](const Scale& s) { return 0.2 * s.body(); }},
    {"leave_tolerance", &Bug2Params::leave_tolerance, 0.0, kNoLimit, true, "m",
     "distance to the m-line that counts as on it", "radius", [](const Scale& s) { return s.radius; }},
    {"rays", &Bug2Params::rays, 8.0, 3600.0, false, "-", "rays of the range scan boundary following reads"},
};

/// Distance from p to the segment [a, b] (the m-line).
double m_line_distance(Vec2 p, Vec2 a, Vec2 b);

/// One step of boundary following on a range scan of the obstacles grown by the radius and
/// follow_distance, with the boundary on the right: from the nearest blocked ray that is not
/// on the left of `heading` [rad] (by more than 15 degrees), the first ray counter-clockwise
/// that is free for `length` [m]. The robot hugs the grown boundary, turns left at a concave
/// corner and right round a convex one.
struct FollowRay {
  bool lost = false;  ///< no ray is blocked on that side: there is no boundary to follow
  int ray = -1;       ///< the ray to go along; -1: every ray is blocked within length
};
FollowRay follow_ray(const RangeScan& scan, double heading, double length);

class Bug2Planner final : public LocalPlanner {
 public:
  Bug2Planner(const Bug2Params& params, const PlannerContext& context);
  std::string_view name() const override { return "bug2"; }
  PlanStep step(const Observation& obs) override;

 private:
  PlanStep plan(const Observation& obs);  // the step before the guard
  /// The step towards target, or a wait where a robot this one gives way to is in the way.
  PlanStep drive(const Observation& obs, Vec2 target, std::string_view mode, PlanStep out) const;

  Bug2Params params_;
  PlannerContext context_;
  StepGuard guard_;
  ScanMemory scan_memory_;
  bool started_ = false;
  Vec2 m_start_;
  bool following_ = false;
  Vec2 hit_point_;
  double hit_goal_distance_ = 0.0;
  Vec2 heading_;  // the last boundary-following direction
};

}  // namespace forage
