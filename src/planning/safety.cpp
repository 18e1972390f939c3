#include "forage/planning/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "forage/robot/diff_drive.hpp"
#include "forage/robot/tracking_controller.hpp"

namespace forage {

namespace {

RobotParams robot_of(const Scale& s) {
  return {.radius = s.radius, .wheel_base = s.wheel_base, .max_wheel_speed = s.max_speed, .max_wheel_accel = s.max_accel};
}

}  // namespace

double predicted_clearance(const Observation& obs, Vec2 target, double max_speed, const Scale& scale,
                           double horizon) {
  const RobotParams robot = robot_of(scale);
  const double reach = scale.max_speed * horizon + scale.radius;
  thread_local std::vector<const SensedObstacle*> near;
  near.clear();
  for (const SensedObstacle& o : obs.obstacles) {
    if (o.surface.distance - obs.robot_radius < reach + norm(o.velocity) * horizon) near.push_back(&o);
  }
  double least = std::numeric_limits<double>::infinity();
  if (near.empty()) return least;
  DiffDriveState state{obs.pose, obs.wheel_speeds.x, obs.wheel_speeds.y};
  const TrackingParams tracking = TrackingParams::for_robot(robot);
  const int ticks = std::max(1, static_cast<int>(std::ceil(horizon / scale.dt)));
  for (int k = 1; k <= ticks; ++k) {
    state = integrate(state, track(state, target, max_speed, robot, tracking), robot, scale.dt);
    const double t = k * scale.dt;
    for (const SensedObstacle* o : near) {
      const Vec2 q = state.pose.position - o->velocity * t;  // in the obstacle's frame at the observation
      least = std::min(least, surface_distance(*o, q) - obs.robot_radius);
    }
  }
  return least;
}

Guard guarded_speed(const Observation& obs, Vec2 target, double max_speed, const Scale& scale, double keep) {
  double now = std::numeric_limits<double>::infinity();
  for (const SensedObstacle& o : obs.obstacles) now = std::min(now, o.surface.distance - obs.robot_radius);
  const double horizon = scale.max_speed / scale.max_accel + 2.0 * scale.dt;
  if (now > scale.max_speed * horizon + keep) return {max_speed, false};  // nothing within reach
  const double wanted = std::min(keep, now);
  double cap = std::min(max_speed, scale.max_speed);
  for (int k = 0; k < 5; ++k, cap *= 0.5) {
    if (predicted_clearance(obs, target, cap, scale, horizon) >= wanted) return {cap, false};
  }
  // A turn on the spot keeps the body where it is, but only once the wheels have braked the
  // forward speed they have: predicted like the others.
  if (predicted_clearance(obs, target, 0.0, scale, horizon) >= wanted) return {0.0, false};
  return {0.0, true};
}

void guard_step(const Observation& obs, const Scale& scale, PlanStep& out) {
  const Guard g = guarded_speed(obs, out.target, out.max_speed, scale, 0.1 * obs.robot_radius);
  out.max_speed = g.max_speed;
  if (g.stop) {
    out.target = obs.pose.position;
    out.mode = "brake";
  }
}

namespace {

/// The least clearance over [0, horizon] of a body that drives from p straight to c at speed,
/// then stands, to the moving obstacles, each moved on at its velocity.
double moving_clearance_on_way(const Observation& obs, Vec2 p, Vec2 c, double speed, double horizon) {
  constexpr int kSamples = 20;
  const double arrive = distance(p, c) / speed;
  double least = std::numeric_limits<double>::infinity();
  for (const SensedObstacle& o : obs.obstacles) {
    if (!is_moving(o)) continue;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = horizon * k / kSamples;
      const Vec2 q = arrive > 0.0 ? p + (c - p) * std::min(t / arrive, 1.0) : c;
      least = std::min(least, surface_distance(o, q - o.velocity * t) - obs.robot_radius);
    }
  }
  return least;
}

}  // namespace

double moving_threat(const Observation& obs, Vec2 p, double horizon) {
  return moving_clearance_on_way(obs, p, p, 1.0, horizon);
}

std::optional<Vec2> evade(const Observation& obs, double step, double keep, const Scale& scale) {
  const double horizon = 10.0 * scale.body_time();
  const Vec2 p = obs.pose.position;
  const double staying = moving_threat(obs, p, horizon);
  if (staying >= keep) return std::nullopt;
  constexpr int kDirections = 36;
  std::optional<Vec2> best;
  double best_clearance = staying;
  for (int k = 0; k < kDirections; ++k) {
    const Vec2 c = p + from_angle(2.0 * 3.14159265358979323846 * k / kDirections) * step;
    bool safe = true;
    for (const SensedObstacle& o : obs.obstacles) {
      if (!is_moving(o) && swept_surface_distance(o, p, c) < obs.robot_radius + keep) {
        safe = false;
        break;
      }
    }
    if (!safe) continue;
    const double clearance = moving_clearance_on_way(obs, p, c, scale.max_speed, horizon);
    if (clearance > best_clearance + 1e-9) {
      best = c;
      best_clearance = clearance;
    }
  }
  return best;
}

}  // namespace forage
