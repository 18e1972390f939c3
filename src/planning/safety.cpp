#include "forage/planning/safety.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "forage/robot/diff_drive.hpp"
#include "forage/robot/tracking_controller.hpp"

namespace forage {

namespace {

RobotParams robot_of(const Scale& s) {
  return {.radius = s.radius, .wheel_base = s.wheel_base, .max_wheel_speed = s.max_speed, .max_wheel_accel = s.max_accel};
}

/// The sensed obstacles that a drive of `horizon` seconds can come near.
void near_obstacles(const Observation& obs, const Scale& scale, double horizon,
                    std::vector<const SensedObstacle*>& near) {
  const double reach = scale.max_speed * horizon + scale.radius;
  near.clear();
  for (const SensedObstacle& o : obs.obstacles) {
    if (o.surface.distance - obs.robot_radius < reach + norm(o.velocity) * horizon) near.push_back(&o);
  }
}

/// Ticks to brake from top speed to a stop, and one.
int brake_ticks(const Scale& scale) {
  return static_cast<int>(std::ceil(scale.max_speed / scale.max_accel / scale.dt)) + 1;
}

/// Lowers least to the body's clearance at t from each of the near obstacles, each moved on at
/// its velocity (in the obstacle's frame at the observation). Another robot may brake at any
/// moment, as this one may: it is taken to be anywhere between where braking as hard as the
/// body can (scale.max_accel) from now would stop it and where its velocity would take it.
/// Without that, a robot that drove on behind another, or beside one turning away, judged its own
/// braking safe against the other's moving on, and met it when the other braked (two robots of
/// a dense swarm did).
void lower_to_clearance(const Observation& obs, const Scale& scale, const std::vector<const SensedObstacle*>& near,
                        const DiffDriveState& state, double t, double& least) {
  const Vec2 p = state.pose.position;
  for (const SensedObstacle* o : near) {
    const Vec2 on = o->velocity * t;
    double c = 0.0;
    const double v = o->kind == SensedKind::Robot ? norm(o->velocity) : 0.0;
    if (v > 0.0) {
      // Braking at a from speed v covers v tb - a tb^2 / 2 in tb = min(t, v / a).
      const double tb = std::min(t, v / scale.max_accel);
      const Vec2 braked = o->velocity * (tb - 0.5 * scale.max_accel * tb * tb / v);
      c = swept_surface_distance(*o, p - on, p - braked);
    } else {
      c = surface_distance(*o, p - on);
    }
    least = std::min(least, c - obs.robot_radius);
  }
}

/// The least clearance of the body over a predicted drive: `drive_ticks` ticks of tracking
/// target at the cap, then, with `then_brake`, both wheels braked to a stop (the zero command,
/// which is what a target at the robot's own position gives).
double predicted_drive(const Observation& obs, Vec2 target, double max_speed, const Scale& scale, int drive_ticks,
                       bool then_brake) {
  const int braking = then_brake ? brake_ticks(scale) : 0;
  thread_local std::vector<const SensedObstacle*> near;
  near_obstacles(obs, scale, (drive_ticks + braking) * scale.dt, near);
  double least = std::numeric_limits<double>::infinity();
  if (near.empty()) return least;
  const RobotParams robot = robot_of(scale);
  const TrackingParams tracking = TrackingParams::for_robot(robot);
  DiffDriveState state{obs.pose, obs.wheel_speeds.x, obs.wheel_speeds.y};
  for (int k = 1; k <= drive_ticks + braking; ++k) {
    const WheelCommand command = k <= drive_ticks ? track(state, target, max_speed, robot, tracking) : WheelCommand{};
    state = integrate(state, command, robot, scale.dt);
    lower_to_clearance(obs, scale, near, state, k * scale.dt, least);
    if (k > drive_ticks && state.v_left == 0.0 && state.v_right == 0.0) break;
  }
  return least;
}

/// The horizon of the guard: the time to stop from top speed, and two ticks.
double guard_horizon(const Scale& scale) { return scale.max_speed / scale.max_accel + 2.0 * scale.dt; }

/// What a drive keeps: the least of its clearance over the horizon and of its clearance when
/// it brakes after one tick. The second makes braking a safe way out at the next tick, so that
/// the guard never lets the robot into a state from which no command is safe.
/// It is predicted_drive(..., ticks, false) and predicted_drive(..., 1, true) in one pass, with
/// the same bits: both begin with the same tick of tracking, predicted once.
double drive_clearance(const Observation& obs, Vec2 target, double max_speed, const Scale& scale) {
  const int ticks = std::max(1, static_cast<int>(std::ceil(guard_horizon(scale) / scale.dt)));
  const int braking = brake_ticks(scale);
  thread_local std::vector<const SensedObstacle*> near_drive, near_brake;
  near_obstacles(obs, scale, ticks * scale.dt, near_drive);
  near_obstacles(obs, scale, (1 + braking) * scale.dt, near_brake);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (near_drive.empty() && near_brake.empty()) return kInf;
  const RobotParams robot = robot_of(scale);
  const TrackingParams tracking = TrackingParams::for_robot(robot);
  const DiffDriveState start{obs.pose, obs.wheel_speeds.x, obs.wheel_speeds.y};
  const DiffDriveState first = integrate(start, track(start, target, max_speed, robot, tracking), robot, scale.dt);
  double drive = kInf, brake = kInf;
  if (!near_drive.empty()) {
    DiffDriveState state = first;
    lower_to_clearance(obs, scale, near_drive, state, scale.dt, drive);
    for (int k = 2; k <= ticks; ++k) {
      state = integrate(state, track(state, target, max_speed, robot, tracking), robot, scale.dt);
      lower_to_clearance(obs, scale, near_drive, state, k * scale.dt, drive);
    }
  }
  if (!near_brake.empty()) {
    DiffDriveState state = first;
    lower_to_clearance(obs, scale, near_brake, state, scale.dt, brake);
    for (int k = 2; k <= 1 + braking; ++k) {
      state = integrate(state, WheelCommand{}, robot, scale.dt);
      lower_to_clearance(obs, scale, near_brake, state, k * scale.dt, brake);
      if (state.v_left == 0.0 && state.v_right == 0.0) break;
    }
  }
  return std::min(drive, brake);
}

}  // namespace

double predicted_clearance(const Observation& obs, Vec2 target, double max_speed, const Scale& scale,
                           double horizon) {
  const int ticks = std::max(1, static_cast<int>(std::ceil(horizon / scale.dt)));
  return predicted_drive(obs, target, max_speed, scale, ticks, false);
}

Guard guarded_speed(const Observation& obs, Vec2 target, double max_speed, const Scale& scale, double keep) {
  double now = std::numeric_limits<double>::infinity();
  for (const SensedObstacle& o : obs.obstacles) now = std::min(now, o.surface.distance - obs.robot_radius);
  const double horizon = guard_horizon(scale);
  if (now > scale.max_speed * horizon + keep) return {max_speed, false};  // nothing within reach
  const double wanted = std::min(keep, now);
  // When no cap keeps `wanted`, the robot brakes, which the last tick's check made safe; if it
  // is not (something new came into view), the least bad of braking and the caps is taken.
  // Braking's clearance is wanted only when the first cap does not keep `wanted`.
  Guard best{0.0, true, false};
  double best_clearance = 0.0;
  double cap = std::min(max_speed, scale.max_speed);
  for (int k = 0; k < 5; ++k, cap *= 0.5) {
    const double c = drive_clearance(obs, target, cap, scale);
    if (c >= wanted) return {cap, false};
    if (k == 0) best_clearance = predicted_drive(obs, obs.pose.position, 0.0, scale, 0, true);
    if (c > best_clearance) best = {cap, false, false}, best_clearance = c;
  }
  // A turn on the spot keeps the body where it is, but only once the wheels have braked the
  // forward speed they have: predicted like the others.
  const double turn = drive_clearance(obs, target, 0.0, scale);
  if (turn >= wanted) return {0.0, false};
  if (turn > best_clearance) best = {0.0, false, false}, best_clearance = turn;
  best.kept = best.stop && best_clearance >= wanted;  // braking, made safe by the last tick's check
  return best;
}

void StepGuard::apply(const Observation& obs, PlanStep& out) {
  const double keep = 0.1 * obs.robot_radius;
  const Guard g = guarded_speed(obs, out.target, out.max_speed, scale_, keep);
  const bool safe = g.kept && !g.stop;
  if (!safe && last_valid_) {
    if (drive_clearance(obs, last_target_, last_cap_, scale_) >= keep) {
      out.target = last_target_;
      out.max_speed = last_cap_;
      out.mode = "guard";
      return;  // the remembered drive stays the one to go on with
    }
  }
  out.max_speed = g.max_speed;
  if (g.stop) {
    out.target = obs.pose.position;
    out.mode = "brake";
  }
  last_valid_ = safe;
  last_target_ = out.target;
  last_cap_ = out.max_speed;
}

namespace {

/// The moving obstacles of obs, nearest first: the order in which a least clearance is found
/// soonest, so that a caller that wants only more than a floor stops soonest, and far ones are
/// passed by the least so far. (A least is the same in any order: min is exact.)
void movers_nearest_first(const Observation& obs, std::vector<const SensedObstacle*>& out) {
  out.clear();
  for (const SensedObstacle& o : obs.obstacles)
    if (is_moving(o)) out.push_back(&o);
  // A NaN distance sorts last (the order must be strict and weak).
  auto key = [](const SensedObstacle* o) {
    return o->surface.distance == o->surface.distance ? o->surface.distance : std::numeric_limits<double>::infinity();
  };
  std::stable_sort(out.begin(), out.end(), [&](const SensedObstacle* a, const SensedObstacle* b) { return key(a) < key(b); });
}

/// The least clearance over [0, horizon] of a body that drives from p straight to c at speed,
/// then stands, to the moving obstacles (movers_nearest_first()), each moved on at its velocity.
/// Once it is at most floor, some value at most floor: the caller wants only more. At least
/// ceiling, some value at least ceiling: the caller wants to know only that.
double moving_clearance_on_way(const Observation& obs, std::span<const SensedObstacle* const> movers, Vec2 p,
                               Vec2 c, double speed, double horizon,
                               double floor = -std::numeric_limits<double>::infinity(),
                               double ceiling = std::numeric_limits<double>::infinity()) {
  constexpr int kSamples = 20;
  const double arrive = distance(p, c) / speed;
  // The farthest the body gets on the way from where the obstacles' surfaces were measured.
  const double reach = distance(obs.pose.position, p) + distance(p, c);
  // The body's samples on the way, the same for every obstacle.
  std::array<double, kSamples + 1> at;
  std::array<Vec2, kSamples + 1> body;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = horizon * k / kSamples;
    at[k] = t;
    body[k] = arrive > 0.0 ? p + (c - p) * std::min(t / arrive, 1.0) : c;
  }
  double least = std::numeric_limits<double>::infinity();
  for (const SensedObstacle* o : movers) {
    // On the way, the body is at most `reach` from the robot's centre and the obstacle moves at
    // most |v| horizon: in its frame, the body stays within both of where it was measured. What
    // cannot come within the least so far (or the ceiling) cannot change the least below it.
    if (!may_come_within(*o, reach + norm(o->velocity) * horizon, std::min(least, ceiling) + obs.robot_radius)) continue;
    for (int k = 0; k <= kSamples; ++k) {
      least = std::min(least, surface_distance(*o, body[k] - o->velocity * at[k]) - obs.robot_radius);
      if (least <= floor) return least;
    }
  }
  return least;
}

}  // namespace

double moving_threat(const Observation& obs, Vec2 p, double horizon) {
  thread_local std::vector<const SensedObstacle*> movers;
  movers_nearest_first(obs, movers);
  return moving_clearance_on_way(obs, movers, p, p, 1.0, horizon);
}

std::optional<Vec2> evade(const Observation& obs, double step, double keep, const Scale& scale) {
  const double horizon = 10.0 * scale.body_time();
  const Vec2 p = obs.pose.position;
  thread_local std::vector<const SensedObstacle*> movers;
  movers_nearest_first(obs, movers);
  // moving_threat() where it is below keep; at least keep where it is not.
  const double staying = moving_clearance_on_way(obs, movers, p, p, 1.0, horizon, -std::numeric_limits<double>::infinity(), keep);
  if (staying >= keep) return std::nullopt;
  constexpr int kDirections = 36;
  std::optional<Vec2> best;
  double best_clearance = staying;
  // The static obstacles a step may come within keep of.
  thread_local std::vector<const SensedObstacle*> statics;
  statics.clear();
  for (const SensedObstacle& o : obs.obstacles) {
    if (!is_moving(o) && may_come_within(o, step, obs.robot_radius + keep)) statics.push_back(&o);
  }
  for (int k = 0; k < kDirections; ++k) {
    const Vec2 c = p + from_angle(2.0 * 3.14159265358979323846 * k / kDirections) * step;
    bool safe = true;
    for (const SensedObstacle* o : statics) {
      if (swept_surface_distance(*o, p, c) < obs.robot_radius + keep) {
        safe = false;
        break;
      }
    }
    if (!safe) continue;
    const double clearance = moving_clearance_on_way(obs, movers, p, c, scale.max_speed, horizon, best_clearance + 1e-9);
    if (clearance > best_clearance + 1e-9) {
      best = c;
      best_clearance = clearance;
    }
  }
  return best;
}

}  // namespace forage
