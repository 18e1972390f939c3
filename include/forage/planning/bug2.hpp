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
// Departures from the paper: the robot is a disc, so it follows the boundary at a clearance and
// "meets the m-line" within `leave_tolerance`; the boundary is what the sensor returns (the
// closest sensed surface point), which in a corridor can jump to the facing wall, so the
// paper's "back at the hit point: unreachable" test is not sound here and is left out; other
// robots are not followed but waited for.

#include "forage/planning/params.hpp"
#include "forage/planning/planner.hpp"

namespace forage {

struct Bug2Params {
  double step = 1.0;              ///< lookahead of the target [m], > 0; default one body diameter
  double follow_distance = 1.5;   ///< clearance kept from the followed boundary [m], > 0; default 1.5 body diameters
  double leave_tolerance = 0.5;   ///< distance to the m-line that counts as on it [m], > 0; default one radius
  double follow_gain = 1.0;       ///< how hard the robot steers back to follow_distance [1/m], > 0; default 1 / body diameter
};

inline constexpr ParamSpec<Bug2Params> kBug2ParamTable[] = {
    {"step", &Bug2Params::step, 0.0, kNoLimit, true, "m", "lookahead of the target", "2·radius",
     [](const Scale& s) { return s.body(); }},
    {"follow_distance", &Bug2Params::follow_distance, 0.0, kNoLimit, true, "m",
     "clearance kept from the followed boundary", "1.5·(2·radius)", [](const Scale& s) { return 1.5 * s.body(); }},
    {"leave_tolerance", &Bug2Params::leave_tolerance, 0.0, kNoLimit, true, "m",
     "distance to the m-line that counts as on it", "radius", [](const Scale& s) { return s.radius; }},
    {"follow_gain", &Bug2Params::follow_gain, 0.0, kNoLimit, true, "1/m", "steering gain back to follow_distance",
     "1 / (2·radius)", [](const Scale& s) { return 1.0 / s.body(); }},
};

/// Distance from p to the segment [a, b] (the m-line).
double m_line_distance(Vec2 p, Vec2 a, Vec2 b);

/// The boundary-following direction at p with the boundary's closest point c on the robot's
/// right: the tangent, bent towards or away from the boundary in proportion to the clearance
/// error (clearance - wanted) and limited to 45 degrees either way.
Vec2 follow_direction(Vec2 p, Vec2 c, double clearance, double wanted, double gain);

class Bug2Planner final : public LocalPlanner {
 public:
  Bug2Planner(const Bug2Params& params, const PlannerContext& context);
  std::string_view name() const override { return "bug2"; }
  PlanStep step(const Observation& obs) override;

 private:
  Bug2Params params_;
  PlannerContext context_;
  bool started_ = false;
  Vec2 m_start_;
  bool following_ = false;
  Vec2 hit_point_;
  double hit_goal_distance_ = 0.0;
};

}  // namespace forage
