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

namespace forage {

struct TangentBugParams {
  double step = 1.0;             ///< lookahead of the target [m], > 0; default one body diameter
  /// Margin of the tangent graph beyond the robot's radius [m], > 0; default 0.75 body
  /// diameters. Larger passes obstacles wider; gaps narrower than 2 (radius + clearance) are
  /// closed to the graph. Below follow_distance.
  double clearance = 0.75;
  double follow_distance = 1.5;  ///< clearance kept from the followed boundary [m], > 0; default 1.5 body diameters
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
     "margin of the tangent graph beyond the radius", "0.75·(2·radius)",
     [](const Scale& s) { return 0.75 * s.body(); }},
    {"follow_distance", &TangentBugParams::follow_distance, 0.0, kNoLimit, true, "m",
     "clearance kept from the followed boundary", "1.5·(2·radius)", [](const Scale& s) { return 1.5 * s.body(); }},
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

/// A circle of `radius` swept along the segment [a, b] (a == b: a circle): every obstacle
/// shape, grown by the scan's inflation, is a union of these.
struct Capsule {
  Vec2 a;
  Vec2 b;
  double radius = 0.0;  ///< [m]
};

/// Distance along the unit direction u from o to the capsule; infinity if the ray misses. From
/// inside the capsule a ray that heads deeper in (towards the core segment) is blocked at 0 and
/// one that heads out is free, so a robot that has come too close still sees the way out.
double ray_capsule(Vec2 o, Vec2 u, const Capsule& c);

/// The capsules of a sensed obstacle grown by `inflation` [m]: a circle is one, a wall one per
/// segment, a polygon one per edge (its interior is not needed: a ray from outside enters
/// through an edge).
void obstacle_capsules(const SensedObstacle& o, double inflation, std::vector<Capsule>& out);

/// Whether a sensed obstacle is one of the tangent graph's: every true obstacle and edge of the
/// bounds, and the robots whose index is below robots_below (those this robot gives way to).
bool in_graph(const SensedObstacle& o, std::uint32_t robots_below);

/// The range scan of the graph's obstacles grown by inflation: rays counter-clockwise from
/// first_angle, each cut at range.
struct RangeScan {
  Vec2 origin;                 ///< [m]
  double first_angle = 0.0;    ///< direction of ray 0 [rad]
  double range = 0.0;          ///< [m]
  double inflation = 0.0;      ///< [m]
  std::vector<double> rho;     ///< free length of each ray [m]; == range: nothing in range
  std::vector<int> hit;        ///< index in the observation's obstacles of what each ray hit; -1: none

  int size() const { return static_cast<int>(rho.size()); }
  double angle(int i) const;
  Vec2 direction(int i) const;
  Vec2 point(int i) const { return origin + direction(i) * rho[static_cast<std::size_t>(i)]; }
  bool blocked(int i) const { return hit[static_cast<std::size_t>(i)] >= 0; }
};

RangeScan range_scan(Vec2 origin, std::span<const SensedObstacle> obstacles, double inflation, int rays,
                     double range, double first_angle, std::uint32_t robots_below = 0);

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
