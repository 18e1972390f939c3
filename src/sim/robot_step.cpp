#include "forage/sim/robot_step.hpp"

#include <algorithm>
#include <cmath>

#include "forage/planning/registry.hpp"
#include "forage/robot/tracking_controller.hpp"

namespace forage {

namespace {

/// SplitMix64 (Steele, Lea & Flood 2014): decorrelates the per-robot seeds of one scenario seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

RobotAgent make_robot_agent(const Scenario& scenario, std::size_t i, bool with_planner) {
  RobotAgent a;
  a.goal = scenario.goal_of(i);
  a.state.pose = {scenario.robots[i].start, wrap_angle(scenario.yaw_of(i))};
  if (!with_planner) return a;
  const PlannerContext context{.robot_index = static_cast<std::uint32_t>(i),
                               .scale = scale_of(scenario),
                               .seed = mix_seed(scenario.sim.seed, i),
                               .bounds = scenario.bounds};
  a.planner = make_planner(scenario.planner, context);
  return a;
}

RobotTrace start_trace(const Scenario& scenario, const World& world, const RobotAgent& a, std::size_t i) {
  RobotTrace rt;
  rt.name = scenario.robots[i].name;
  rt.goal = a.goal;
  rt.samples.push_back({0.0, a.state.pose, 0.0, 0.0, "start"});
  rt.last_sample = rt.samples.back();
  rt.min_clearance = world.clearance(a.state.pose.position, scenario.sensor.range, 0.0) - scenario.robot.radius;
  return rt;
}

std::array<Shape, 4> boundary_slabs(const Aabb& b) {
  constexpr double kDepth = 1.0;
  return {Polygon{{{b.min.x - kDepth, b.min.y - kDepth}, {b.max.x + kDepth, b.min.y - kDepth},
                   {b.max.x + kDepth, b.min.y}, {b.min.x - kDepth, b.min.y}}},
          Polygon{{{b.max.x, b.min.y - kDepth}, {b.max.x + kDepth, b.min.y - kDepth},
                   {b.max.x + kDepth, b.max.y + kDepth}, {b.max.x, b.max.y + kDepth}}},
          Polygon{{{b.min.x - kDepth, b.max.y}, {b.max.x + kDepth, b.max.y},
                   {b.max.x + kDepth, b.max.y + kDepth}, {b.min.x - kDepth, b.max.y + kDepth}}},
          Polygon{{{b.min.x - kDepth, b.min.y - kDepth}, {b.min.x, b.min.y - kDepth},
                   {b.min.x, b.max.y + kDepth}, {b.min.x - kDepth, b.max.y + kDepth}}}};
}

void RobotBodies::rebuild(const Scenario& scenario) {
  running.clear();
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    if (!in_world[i]) continue;
    running.push_back(static_cast<std::uint32_t>(i));
    boxes.push_back(bounding_box(discs[i]));
  }
  index = GridIndex(boxes, std::max(scenario.sensor.range, 4.0 * scenario.robot.radius));
}

void sense(const World& world, const std::array<Shape, 4>& boundary, const RobotBodies& bodies, std::uint32_t i,
           Vec2 p, double range, double t, std::vector<SensedObstacle>& out) {
  out.clear();
  thread_local std::vector<ObstacleHit> hits;
  world.query(p, range, t, hits);
  for (const ObstacleHit& h : hits) {
    const Obstacle& o = world.obstacles()[h.index];
    out.push_back({SensedKind::Obstacle, h.index, &o.shape, world.offset(h.index, t), o.velocity, h.surface});
  }
  // Each edge's slab is at least as far as the edge's line: most robots are far from every edge.
  const Aabb& b = world.bounds();
  const double edge_distance[4] = {p.y - b.min.y, b.max.x - p.x, b.max.y - p.y, p.x - b.min.x};
  for (std::uint32_t e = 0; e < boundary.size(); ++e) {
    if (edge_distance[e] > range) continue;
    const SurfacePoint s = closest_point(boundary[e], p);
    if (s.distance <= range) out.push_back({SensedKind::Boundary, e, &boundary[e], {}, {}, s});
  }
  // Other robots are moving discs to the sensor.
  thread_local std::vector<std::uint32_t> near;
  bodies.index.query(inflated(Aabb{p, p}, range), near);
  for (std::uint32_t k : near) {
    const std::uint32_t j = bodies.running[k];
    if (j == i) continue;
    const SurfacePoint s = closest_point(bodies.discs[j], p);
    if (s.distance > range) continue;
    out.push_back({SensedKind::Robot, j, &bodies.discs[j], {}, bodies.velocities[j], s});
  }
}

void plan(RobotAgent& a, std::uint32_t i, const Scenario& scenario, const World& world,
          const std::array<Shape, 4>& boundary, const RobotBodies& bodies, const VirtualObstacleBoard& board, double t) {
  thread_local std::vector<SensedObstacle> sensed;
  thread_local std::vector<VirtualObstacle> virtual_obstacles;
  sense(world, boundary, bodies, i, a.state.pose.position, scenario.sensor.range, t, sensed);
  board.query(i, a.state.pose.position, scenario.sensor.range, virtual_obstacles);
  const Observation obs{.t = t,
                        .pose = a.state.pose,
                        .velocity = a.velocity(),
                        .wheel_speeds = {a.state.v_left, a.state.v_right},
                        .goal = a.goal,
                        .robot_radius = scenario.robot.radius,
                        .sensor_range = scenario.sensor.range,
                        .obstacles = sensed,
                        .virtual_obstacles = virtual_obstacles,
                        .shared_map = board.map_known_by(i),
                        .swarm_map = board.map_layer()};
  PlanStep step = a.planner->step(obs);
  a.plan_status = step.status;
  a.mode = step.mode;
  a.local_minimum = step.local_minimum;
  a.proposed = std::move(step.proposed);
  a.mapped = std::move(step.mapped);
  a.command = step.wheel_speeds ? WheelCommand{step.wheel_speeds->x, step.wheel_speeds->y}
                                : track(a.state, step.target, step.max_speed, scenario.robot,
                                        TrackingParams::for_robot(scenario.robot));
  double clearance = scenario.sensor.range;
  for (const SensedObstacle& o : sensed) {
    if (o.kind == SensedKind::Obstacle) clearance = std::min(clearance, o.surface.distance);
  }
  a.clearance_at_t = clearance - scenario.robot.radius;
}

void advance(RobotAgent& a, const Scenario& scenario, const World& world, double t) {
  a.moved = false;
  a.collided = false;
  if (a.plan_status != PlanStatus::Moving) return;
  const Pose start = a.state.pose;
  const double dt = scenario.sim.dt;
  a.state = integrate(a.state, a.command, scenario.robot, dt);
  a.moved = true;
  // The body is tested along the swept arc, at points at most r/2 apart (so a wall of any
  // thickness cannot lie between two of them unseen), with moving obstacles where they are at
  // each point's time; a long step no longer tunnels. validate() bounds the points per step
  // (sim.dt against max_wheel_speed and radius). A robot that collides stops where it did.
  const double r = scenario.robot.radius;
  const double travel = std::abs(a.state.linear_speed()) * dt;
  const auto points = static_cast<int>(std::max(1.0, std::ceil(travel / (0.5 * r))));
  for (int k = 1; k <= points; ++k) {
    const double f = static_cast<double>(k) / points;
    const Pose pose = k == points ? a.state.pose : pose_along_step(start, a.state, scenario.robot.wheel_base, dt, f);
    const double tk = k == points ? t + dt : t + f * dt;
    if (!contains(world.bounds(), pose.position) || world.clearance(pose.position, r, tk) < r) {
      a.collided = true;
      a.state.pose = pose;
      return;
    }
  }
}

RobotStatus tick_outcome(const RobotAgent& a, const Scenario& scenario, double t) {
  if (!a.moved) return a.plan_status == PlanStatus::Stuck ? RobotStatus::Stuck : RobotStatus::Unreachable;
  if (a.collided) return RobotStatus::Collided;
  if (distance(a.state.pose.position, a.goal) <= scenario.goal_tolerance()) return RobotStatus::Reached;
  if (t >= scenario.sim.max_time - 1e-9 * scenario.sim.dt) return RobotStatus::Timeout;
  return RobotStatus::Running;
}

void record_tick(RobotAgent& a, std::uint32_t i, Trace& trace, const Scenario& scenario, const World& world, double t,
                 double t_prev, std::uint64_t tick, std::size_t every) {
  RobotTrace& rt = trace.robots[i];
  rt.min_clearance = std::min(rt.min_clearance, a.clearance_at_t);
  if (a.local_minimum) ++rt.local_minima;
  a.status = tick_outcome(a, scenario, t);
  if (!a.moved) {
    rt.end_time = t_prev;
    // The last sample is where the robot ended, recorded or not.
    if (rt.samples.back().t != t_prev) rt.samples.push_back(rt.last_sample);
  } else {
    const Sample sample{t, a.state.pose, a.state.v_left, a.state.v_right, a.mode};
    rt.path_length += distance(rt.last_sample.pose.position, sample.pose.position);
    ++rt.steps;
    const bool ended = a.status != RobotStatus::Running;
    if (ended || (every != 0 && tick % every == 0)) rt.samples.push_back(sample);
    rt.last_sample = sample;
    if (ended) {
      rt.end_time = t;
      rt.min_clearance = std::min(
          rt.min_clearance, world.clearance(a.state.pose.position, scenario.sensor.range, t) - scenario.robot.radius);
    }
  }
  rt.status = a.status;
  for (VirtualObstacle& vo : a.proposed) {
    vo.robot = i;
    vo.t = t;
    trace.virtual_obstacles.push_back(vo);
    ++rt.virtual_obstacles;
  }
}

}  // namespace forage
