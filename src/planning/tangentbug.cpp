#include "forage/planning/tangentbug.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

#include "forage/planning/regulation.hpp"
#include "forage/planning/safety.hpp"

namespace forage {

namespace {

// Loop tests of boundary following, in body diameters: coming back within kLoopRadius of where
// following began, heading the same way, after having been kLoopAway from it, closes a loop
// round the followed boundary; a local minimum within kRevisitRadius of an earlier one is the
// same one.
constexpr double kLoopRadius = 1.5;
constexpr double kLoopAway = 4.0;
constexpr double kRevisitRadius = 2.0;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// What identifies an obstacle from tick to tick (its index in the observation does not).
std::int64_t key_of(const SensedObstacle& o) {
  return (static_cast<std::int64_t>(o.kind) << 32) | static_cast<std::int64_t>(o.id);
}

Vec2 rotate(Vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// Whether two obstacles, grown by inflation, touch: then their grown boundaries are one
/// boundary of the free space, and following may pass from one to the other.
bool grown_touch(const SensedObstacle& x, const SensedObstacle& y, double inflation) {
  std::vector<Capsule> cx, cy;
  obstacle_capsules(x, inflation, cx);
  obstacle_capsules(y, inflation, cy);
  for (const Capsule& p : cx) {
    for (const Capsule& q : cy) {
      if (segments_distance(p.a, p.b, q.a, q.b) <= p.radius + q.radius) return true;
    }
  }
  return false;
}

}  // namespace

double graph_clearance(std::span<const SensedObstacle> obstacles, Vec2 p, std::uint32_t robots_below) {
  double c = kInf;
  for (const SensedObstacle& o : obstacles) {
    if (in_graph(o, robots_below)) c = std::min(c, surface_distance(o, p));
  }
  return c;
}

std::vector<Endpoint> find_endpoints(const RangeScan& scan, std::span<const SensedObstacle> obstacles,
                                     double body, std::uint32_t robots_below) {
  std::vector<Endpoint> out;
  const int n = scan.size();
  const double spacing = 2.0 * kPi / n;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const int near = scan.rho[i] < scan.rho[j] ? i : j;
    const int far = near == i ? j : i;
    const double rn = scan.rho[near], rf = scan.rho[far];
    if (rf - rn < 0.2 * body || rn <= 0.0) continue;
    if (scan.blocked(far)) {
      const Vec2 a = scan.point(near), b = scan.point(far);
      const double tolerance = 0.05 * body + rf * spacing;
      bool gap = false;
      for (const double f : {0.25, 0.5, 0.75}) {
        gap = gap || graph_clearance(obstacles, a + (b - a) * f, robots_below) - scan.inflation > tolerance;
      }
      if (!gap) continue;
    }
    // Ray indices grow counter-clockwise: a near ray clockwise of the far one leaves the edge
    // on the right of the way to the endpoint.
    out.push_back({scan.origin + scan.direction(far) * rn, near, far, near == i});
  }
  return out;
}

double heuristic_distance(Vec2 x, Vec2 o, Vec2 goal) { return distance(x, o) + distance(o, goal); }

Reach closest_visible_point(const RangeScan& scan, Vec2 goal) {
  Reach best{scan.origin, distance(scan.origin, goal), -1};
  for (int i = 0; i < scan.size(); ++i) {
    const Vec2 q = closest_point_on_segment(goal, scan.origin, scan.point(i));
    const double d = distance(q, goal);
    if (d < best.distance) best = {q, d, i};
  }
  return best;
}

Vec2 follow_direction_sided(Vec2 p, Vec2 c, double clearance, double wanted, double gain, bool obstacle_on_right) {
  const Vec2 n = normalized(p - c);  // from the boundary towards the robot
  const Vec2 tangent = obstacle_on_right ? Vec2{n.y, -n.x} : Vec2{-n.y, n.x};
  const double bend = std::clamp(gain * (clearance - wanted), -1.0, 1.0);  // > 0: too far off
  return normalized(tangent - n * bend);
}

TangentBugPlanner::TangentBugPlanner(const TangentBugParams& params, const PlannerContext& context)
    : params_(params),
      context_(context),
      guard_(context.scale),
      scan_memory_(kScanMemoryCell * context.scale.body(), kScanMemoryHorizon * context.scale.body_time()) {}

void TangentBugPlanner::start_following(const Observation& obs, const RangeScan& scan, bool obstacle_on_right) {
  const Vec2 p = obs.pose.position;
  // Start along the obstacle that blocks the way to the goal (the closest hit within 45
  // degrees of it; else the closest hit).
  int best = -1;
  for (int pass = 0; pass < 2 && best < 0; ++pass) {
    for (int i = 0; i < scan.size(); ++i) {
      if (!scan.blocked(i) || obs.obstacles[static_cast<std::size_t>(scan.hit[i])].kind == SensedKind::Robot) continue;
      if (pass == 0 && std::abs(wrap_angle(scan.angle(i) - scan.first_angle)) > 0.25 * kPi) continue;
      if (best < 0 || scan.rho[i] < scan.rho[best]) best = i;
    }
  }
  const Vec2 towards = best >= 0 ? scan.direction(best) : normalized(obs.goal - p);
  // Back where an earlier episode began: that side did not lead on, so take the other one
  // (Sankaranarayanan & Vidyasagar's Alg2 reverses at a stored hit point). This breaks the
  // cycles motion to goal and following can make between a few local minima.
  FollowStart* seen = nullptr;
  for (FollowStart& f : starts_) {
    if (distance(f.point, p) < kRevisitRadius * context_.scale.body() && (seen == nullptr || distance(f.point, p) < distance(seen->point, p))) {
      seen = &f;
    }
  }
  if (seen != nullptr) {
    obstacle_on_right = !seen->obstacle_on_right;
    seen->obstacle_on_right = obstacle_on_right;
    ++seen->visits;
  } else {
    starts_.push_back({p, obstacle_on_right, 1});
  }
  mode_ = Mode::Follow;
  obstacle_on_right_ = obstacle_on_right;
  // It cannot leave where it starts: d_followed begins at what it can reach from here.
  d_followed_ = closest_visible_point(scan, obs.goal).distance;
  d_boundary_ = kInf;
  followed_key_ = best >= 0 ? key_of(obs.obstacles[static_cast<std::size_t>(scan.hit[best])]) : -1;
  heading_ = obstacle_on_right ? perp(towards) : -perp(towards);
  follow_start_ = p;
  follow_start_heading_ = heading_;
  away_from_start_ = false;
}

std::optional<PlanStep> TangentBugPlanner::follow(const Observation& obs, const RangeScan& scan, PlanStep out) {
  const Vec2 p = obs.pose.position;
  // Round the whole boundary and back where following began without leaving: what this
  // point could reach is not to be had from that boundary, so fall back to the paper's
  // d_followed, the least distance to the goal of the boundary itself (an island, or a pocket
  // whose mouth it sees from its start, is then left at its best point, not circled for ever).
  const double from_start = distance(p, follow_start_);
  const double body = context_.scale.body();
  if (from_start > kLoopAway * body) away_from_start_ = true;
  if (away_from_start_ && from_start < kLoopRadius * body && dot(heading_, follow_start_heading_) > 0.5) {
    away_from_start_ = false;
    d_followed_ = d_boundary_;
  }
  // The followed boundary: the closest hit on the obstacle's side of the heading (up to 15
  // degrees over), so that the facing wall of a corridor is not taken for it; and of the
  // obstacle followed so far or one that touches it once grown, so that following keeps to
  // one boundary of the free space and does not jump to an island across a room.
  const double heading = angle_of(heading_);
  const SensedObstacle* current = nullptr;
  for (const SensedObstacle& o : obs.obstacles) {
    if (key_of(o) == followed_key_) current = &o;
  }
  std::vector<std::int8_t> joined(obs.obstacles.size(), -1);  // -1: not yet tested
  int best = -1, best_any = -1;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.blocked(i)) continue;
    const std::size_t k = static_cast<std::size_t>(scan.hit[i]);
    if (obs.obstacles[k].kind == SensedKind::Robot) continue;
    const double phi = wrap_angle(scan.angle(i) - heading);
    if (obstacle_on_right_ ? phi > 0.26 : phi < -0.26) continue;
    if (best_any < 0 || scan.rho[i] < scan.rho[best_any]) best_any = i;
    if (joined[k] < 0) {
      joined[k] = current == nullptr || &obs.obstacles[k] == current ||
                  grown_touch(obs.obstacles[k], *current, scan.inflation);
    }
    if (joined[k] != 0 && (best < 0 || scan.rho[i] < scan.rho[best])) best = i;
  }
  if (best < 0) best = best_any;
  if (best < 0) return std::nullopt;  // nothing on that side any more (it moved away)
  const SensedObstacle& followed = obs.obstacles[static_cast<std::size_t>(scan.hit[best])];
  const std::int64_t key = key_of(followed);
  followed_key_ = key;
  for (int i = 0; i < scan.size(); ++i) {
    if (scan.blocked(i) && key_of(obs.obstacles[static_cast<std::size_t>(scan.hit[i])]) == key) {
      const double d = distance(scan.point(i), obs.goal);
      d_followed_ = std::min(d_followed_, d);
      d_boundary_ = std::min(d_boundary_, d);
    }
  }
  const Reach reach = closest_visible_point(scan, obs.goal);
  if (reach.ray >= 0 && reach.distance < d_followed_ - params_.leave_tolerance) {
    mode_ = Mode::Leave;
    return drive(obs, p + scan.direction(reach.ray) * std::min(params_.step, distance(p, reach.point)), "leave",
                 out);
  }
  const Vec2 c = surface_point(followed, scan.point(best)).point;
  const double clearance = distance(p, c) - obs.robot_radius;
  Vec2 dir = follow_direction_sided(p, c, clearance, params_.follow_distance, params_.follow_gain, obstacle_on_right_);
  // A concave corner: turn away from the boundary while the step would come too close.
  const double keep = 0.5 * params_.follow_distance;
  auto too_close = [&](Vec2 d) {
    return std::min(graph_clearance(obs.obstacles, p + d * params_.step, yield_to()),
                    graph_clearance(obs.obstacles, p + d * (0.5 * params_.step), yield_to())) -
               obs.robot_radius <
           keep;
  };
  for (int k = 0; k < 8 && too_close(dir); ++k) dir = rotate(dir, obstacle_on_right_ ? 0.3927 : -0.3927);

  heading_ = dir;
  return drive(obs, p + dir * params_.step, "follow", out);
}

PlanStep TangentBugPlanner::drive(const Observation& obs, Vec2 target, std::string_view mode, PlanStep out) const {
  const Vec2 p = obs.pose.position;
  if (robot_clearance(obs, target, yield_to()) < 0.5 * params_.follow_distance) {
    out.target = p;  // a robot in the way: let it pass
    out.mode = "wait";
    return out;
  }
  // A guard under every mode: the body closer than half of follow_distance to a static
  // obstacle may not head further into it; the part of the way that does is taken off, and
  // very close the way is bent out. The modes keep their distance on their own; this catches
  // what a sampled boundary, a corner taken fast or a change of mode lets through.
  const double length = distance(p, target);
  if (length > 0.0) {
    const double guard = 0.5 * params_.follow_distance;
    Vec2 u = (target - p) / length;
    for (const SensedObstacle& o : obs.obstacles) {
      if (is_moving(o)) continue;
      const SurfacePoint c = surface_point(o, p);
      const double clearance = c.distance - obs.robot_radius;
      if (clearance >= guard || c.distance <= 0.0) continue;
      const Vec2 n = normalized(c.point - p);  // towards the obstacle
      const double into = dot(u, n);
      const double out_of = 0.5 * (1.0 - std::max(clearance, 0.0) / guard);  // 0 at the guard, 0.5 touching
      if (into > -out_of) u = normalized(u - n * (into + out_of));
    }
    target = p + u * length;
  }
  out.target = target;
  out.mode = mode;
  return out;
}

PlanStep TangentBugPlanner::step(const Observation& observed) {
  return step_from_scan(observed, scan_memory_, guard_, [this](const Observation& obs) { return plan(obs); });
}

PlanStep TangentBugPlanner::plan(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  const Vec2 goal = obs.goal;
  const double goal_distance = distance(p, goal);
  PlanStep out;
  out.max_speed = regulated_speed(obs, context_.scale);
  const double inflation = obs.robot_radius + params_.clearance;
  // Cut the rays where a grown obstacle could still be unsensed.
  const double range = std::max(obs.sensor_range - inflation, 1e-3);
  const int rays = std::clamp(static_cast<int>(std::lround(params_.rays)), 8, 3600);
  const RangeScan scan = range_scan(p, obs.obstacles, inflation, rays, range, angle_of(goal - p), yield_to());
  out.max_speed = std::min(out.max_speed, ahead_speed(scan, obs.pose.yaw, context_.scale));

  if (mode_ == Mode::Leave) {
    // Towards the point seen closer to the goal than the boundary, until nearer than d_followed.
    const Reach reach = closest_visible_point(scan, goal);
    if (goal_distance < d_followed_ || reach.ray < 0) {
      to_goal();
    } else {
      return drive(obs, p + scan.direction(reach.ray) * std::min(params_.step, distance(p, reach.point)), "leave",
                   out);
    }
  }
  if (mode_ == Mode::Follow) {
    if (std::optional<PlanStep> s = follow(obs, scan, out)) return *s;
    to_goal();
  }

  // Motion to goal over the local tangent graph.
  double h = goal_distance;
  Vec2 dir = normalized(goal - p);
  double free_length = std::min(scan.rho[0], goal_distance);
  std::string_view mode = "goal";
  const bool goal_free = scan.rho[0] >= std::min(goal_distance, scan.range) - 1e-9;
  if (!goal_free) {
    const std::vector<Endpoint> endpoints = find_endpoints(scan, obs.obstacles, context_.scale.body(), yield_to());
    const Endpoint* best = nullptr;
    h = kInf;
    for (const Endpoint& e : endpoints) {
      const double he = heuristic_distance(p, e.point, goal);
      if (he < h) {
        h = he;
        best = &e;
      }
    }
    if (best == nullptr) {  // walled in within the range: follow
      out.local_minimum = true;
      start_following(obs, scan, true);
      if (std::optional<PlanStep> s = follow(obs, scan, out)) return *s;
      // Nothing to follow but robots in the grown margin: out along the freest ray.
      to_goal();
      const int freest = static_cast<int>(std::max_element(scan.rho.begin(), scan.rho.end()) - scan.rho.begin());
      const double length = std::min(params_.step, scan.rho[static_cast<std::size_t>(freest)]);
      return drive(obs, p + scan.direction(freest) * length, "clear", out);
    }
    // A local minimum of the heuristic: it has risen, and no endpoint brings the robot nearer.
    if (h_min_ >= 0.0 && h > h_min_ + params_.min_tolerance && distance(best->point, goal) >= goal_distance) {
      out.local_minimum = true;
      start_following(obs, scan, best->obstacle_on_right);
      if (std::optional<PlanStep> s = follow(obs, scan, out)) return *s;
      to_goal();
    }
    dir = scan.direction(best->far);
    free_length = scan.rho[best->far];
    mode = "tangent";
  }
  h_min_ = h_min_ < 0.0 ? h : std::min(h_min_, h);
  return drive(obs, p + dir * std::min(params_.step, free_length), mode, out);
}

}  // namespace forage
