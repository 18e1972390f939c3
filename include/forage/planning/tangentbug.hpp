#pragma once
// TangentBug (planner `tangentbug`), after Kamon, Rivlin & Rimon, "TangentBug: a range-sensor-
// based navigation algorithm", International Journal of Robotics Research 17(9), 1998.
//
// The robot casts rays round itself against what its sensor sees, and reads the local tangent
// graph off the range scan: the goal, if the way to it is free, and otherwise the endpoints
// where the scan jumps (the edges of the obstacles that block the view). It heads for the
// endpoint O that minimises the heuristic distance d(x, O) + d(O, goal). At a local minimum of
// that heuristic it follows the blocking obstacle's boundary, on the side of the best endpoint,
// recording d_followed, the least distance to the goal of the boundary seen on the way; it
// leaves when it sees a free point closer to the goal than that (d_reach < d_followed). With an
// exact boundary follower and an exact range sensor it is complete, by paths that use what it
// sees: usually far shorter than Bug2's.
//
// Departures from the paper: the robot is a disc, so the scan is of the obstacles grown by the
// robot's radius plus `clearance` (the configuration space with a margin) and the boundary is
// followed at `follow_distance`; the scan has `rays` rays; the local minimum is declared when
// the heuristic has risen by `min_tolerance` and no endpoint brings the robot nearer the goal
// (so a newly seen obstacle, which makes the heuristic jump, is gone round and not followed);
// d_followed starts at the d_reach of the point where following begins (so it cannot leave
// where it started); after leaving, the robot drives towards the point it saw until it is
// nearer the goal than d_followed, as in the paper. The paper's "back at the start of the
// boundary: unreachable" is not declared (see docs/algorithms/tangentbug.md); instead, back at
// the start of an episode heading the same way, d_followed falls back to the paper's (the
// boundary's own least distance), and a local minimum where an earlier episode began is
// followed on the other side (Sankaranarayanan & Vidyasagar's stored hit points). Following
// keeps to obstacles that touch the followed one once grown, and a guard in every mode keeps
// the body from heading into an obstacle closer than follow_distance / 2. Other robots:
// robot i waits for those above it and treats those below it as obstacles of the graph, so
// two robots never wait for each other. An occupancy grid is one sensed obstacle: its rays are
// cast against the cells themselves within the range (ray_grid, geometry/shapes.hpp), and as it
// has no capsules it touches no other obstacle for following's purposes.

#include <optional>
#include <span>
#include <vector>

#include "forage/planning/params.hpp"
#include "forage/planning/planner.hpp"
#include "forage/planning/range_scan.hpp"
#include "forage/planning/safety.hpp"
#include "forage/planning/scan_memory.hpp"

namespace forage {

struct TangentBugParams {
  double step = 1.0;             ///< lookahead of the target [m], > 0; default one body diameter
  /// Margin of the tangent graph beyond the robot's radius [m], > 0; default 0.2 body
  /// diameters. Larger passes obstacles wider; gaps narrower than 2 (radius + clearance) are
  /// closed to the graph (1.4 diameters by default). Below follow_distance.
  double clearance = 0.2;
  double follow_distance = 0.6;  ///< clearance kept from the followed boundary [m], > 0; default 0.6 body diameters
  double follow_gain = 1.0;      ///< how hard the robot steers back to follow_distance [1/m], > 0; default 1 / body diameter
  double rays = 360;             ///< rays of the range scan, 8..3600 (rounded); more resolves smaller gaps, costs more
  /// Rise of the heuristic distance over its least value that counts as a local minimum [m],
  /// >= 0; default a quarter body diameter. Larger rides out the scan's quantisation; smaller
  /// follows sooner.
  double min_tolerance = 0.25;
  double leave_tolerance = 0.25;  ///< d_reach must be this much below d_followed to leave [m], >= 0; default a quarter body diameter
};

inline constexpr ParamSpec<TangentBugParams> kTangentBugParamTable[] = {
    {"step", &TangentBugParams::step, 0.0, kNoLimit, true, "m", "lookahead of the target", "2·radius",
     [](const Scale& s) { return s.body(); }},
    {"clearance", &TangentBugParams::clearance, 0.0, kNoLimit, true, "m",
     "margin of the tangent graph beyond the radius", "0.2·(2·radius)",
     [](const Scale& s) { return 0.2 * s.body(); }},
    {"follow_distance", &TangentBugParams::follow_distance, 0.0, kNoLimit, true, "m",
     "clearance kept from the followed boundary", "0.6·(2·radius)", [](const Scale& s) { return 0.6 * s.body(); }},
    {"follow_gain", &TangentBugParams::follow_gain, 0.0, kNoLimit, true, "1/m",
     "steering gain back to follow_distance", "1 / (2·radius)", [](const Scale& s) { return 1.0 / s.body(); }},
    {"rays", &TangentBugParams::rays, 8.0, 3600.0, false, "-", "rays of the range scan"},
    {"min_tolerance", &TangentBugParams::min_tolerance, 0.0, kNoLimit, false, "m",
     "rise of the heuristic that counts as a local minimum", "0.25·(2·radius)",
     [](const Scale& s) { return 0.25 * s.body(); }},
    {"leave_tolerance", &TangentBugParams::leave_tolerance, 0.0, kNoLimit, false, "m",
     "how far d_reach must be below d_followed to leave", "0.25·(2·radius)",
     [](const Scale& s) { return 0.25 * s.body(); }},
};

/// One node of the local tangent graph: where the scan jumps between rays `near` and `far`,
/// the point at the near ray's length along the far ray (just clear of the blocking edge).
struct Endpoint {
  Vec2 point;                      ///< [m]
  int near = 0;                    ///< the ray that hit the edge
  int far = 0;                     ///< its neighbour, which sees past it
  bool obstacle_on_right = false;  ///< heading for the point passes the edge on the right
};

/// The signed distance from p to the nearest of the graph's obstacles [m].
double graph_clearance(std::span<const SensedObstacle> obstacles, Vec2 p, std::uint32_t robots_below = 0);

/// The endpoints of a scan. Neighbouring rays are continuous when they differ by less than a
/// fifth of `body` (the robot's diameter [m]), or when both hit and the chord between their
/// hits stays on the grown obstacles (no sample of it more than body / 20 + the rays' spacing
/// outside): a flat wall seen at a grazing angle is one surface, not a row of gaps.
std::vector<Endpoint> find_endpoints(const RangeScan& scan, std::span<const SensedObstacle> obstacles,
                                     double body, std::uint32_t robots_below = 0);

/// TangentBug's heuristic distance d(x, O) + d(O, goal).
double heuristic_distance(Vec2 x, Vec2 o, Vec2 goal);

/// d_reach: the point of the scan's free rays closest to the goal, and its distance to it.
struct Reach {
  Vec2 point;
  double distance = 0.0;  ///< [m]
  int ray = 0;
};
Reach closest_visible_point(const RangeScan& scan, Vec2 goal);

/// The boundary-following direction at p with the boundary's closest point c on the robot's
/// right (or left): the tangent, bent towards or away from the boundary in proportion to the
/// clearance error and limited to 45 degrees either way (as Bug2's follow_direction).
Vec2 follow_direction_sided(Vec2 p, Vec2 c, double clearance, double wanted, double gain, bool obstacle_on_right);

class TangentBugPlanner final : public LocalPlanner {
 public:
  TangentBugPlanner(const TangentBugParams& params, const PlannerContext& context);
  std::string_view name() const override { return "tangentbug"; }
  PlanStep step(const Observation& obs) override;

 private:
  enum class Mode { ToGoal, Follow, Leave };

  /// The step before the guard.
  PlanStep plan(const Observation& obs);

  /// One boundary-following step; none when nothing is left on the followed side.
  std::optional<PlanStep> follow(const Observation& obs, const RangeScan& scan, PlanStep out);
  /// Begins an episode with the boundary on the given side (the other one at a stored start).
  void start_following(const Observation& obs, const RangeScan& scan, bool obstacle_on_right);
  /// The step towards target, or a wait where another robot is in the way.
  PlanStep drive(const Observation& obs, Vec2 target, std::string_view mode, PlanStep out) const;
  /// Robots below this index are obstacles of the graph; the others are waited for. So robot
  /// i waits only for robots above it, and waiting never goes round in a circle.
  std::uint32_t yield_to() const { return context_.robot_index; }
  void to_goal() {
    mode_ = Mode::ToGoal;
    h_min_ = -1.0;
  }
  /// Where a boundary-following episode began, the side it kept the boundary on, and how many
  /// episodes have begun there (Sankaranarayanan & Vidyasagar's stored hit points).
  struct FollowStart {
    Vec2 point;
    bool obstacle_on_right = true;
    int visits = 1;
  };

  TangentBugParams params_;
  PlannerContext context_;
  StepGuard guard_;
  ScanMemory scan_memory_;
  Mode mode_ = Mode::ToGoal;
  double h_min_ = -1.0;       // least heuristic distance since motion-to-goal began; < 0: none yet
  bool obstacle_on_right_ = true;
  Vec2 heading_;              // last boundary-following direction
  double d_followed_ = 0.0;
  double d_boundary_ = 0.0;   // least |hit - goal| of the followed boundary this episode (the paper's d_followed)
  std::int64_t followed_key_ = -1;  // the obstacle followed last tick; -1: none yet
  Vec2 follow_start_;          // where this episode began, and the heading there
  Vec2 follow_start_heading_;
  bool away_from_start_ = false;  // has been far enough from follow_start_ to come back to it
  std::vector<FollowStart> starts_;
};

}  // namespace forage
