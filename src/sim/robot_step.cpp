#include "forage/sim/robot_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "forage/planning/registry.hpp"
#include "forage/robot/tracking_controller.hpp"

namespace forage {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// SplitMix64 (Steele, Lea & Flood 2014): decorrelates the per-robot seeds of one scenario seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A stream of its own for each robot's lidar (noise and dropouts), apart from its planner's:
/// mixed with this constant, omni runs, which draw nothing, keep every byte they had.
constexpr std::uint64_t kSensorStream = 0x6c69646172ULL;  // "lidar"

/// A standard normal deviate (Box-Muller), from the run's own generator: the same seed gives the
/// same noise with any library.
double gaussian(Rng& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]: log() stays finite
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace

std::span<const std::uint32_t> NeighbourList::around(const World& world, Vec2 p, double range) {
  // A hair inside the skin: the world's query box has a margin that grows with |p| (1e-9).
  const double keep = skin_ * (1.0 - 1e-6);
  if (range != range_ || !(distance2(p, centre_) <= keep * keep)) {
    world.static_near(p, range + skin_, statics_);
    centre_ = p;
    range_ = range;
    ++rebuilds_;
  }
  return statics_;
}

std::optional<std::span<const std::uint32_t>> NeighbourList::covering(Vec2 p, double reach) const {
  // The list holds what lies within range + skin of its centre (a hair less, as above).
  if (range_ < 0.0 || !(distance(p, centre_) + reach <= (range_ + skin_) * (1.0 - 1e-6))) return std::nullopt;
  return std::span<const std::uint32_t>(statics_);
}

std::span<const std::uint32_t> RobotNeighbourList::around(const RobotBodies& bodies, Vec2 p, double range) {
  // Both ends may have moved: this robot from the centre, the other by the drift at most.
  const double keep = skin_ * (1.0 - 1e-6);
  if (range != range_ || bodies.epoch != epoch_ || !(distance(p, centre_) + (bodies.drift - drift_at_) <= keep)) {
    // The bodies whose box comes within range + skin: a robot that can reach within range of
    // p before the list is taken again was that near when it was taken.
    bodies.index.query_disc(p, range + skin_, robots_);
    if (!bodies.robots.empty()) {
      std::sort(robots_.begin(), robots_.end(),
                [&](std::uint32_t a, std::uint32_t b) { return bodies.robots[a] < bodies.robots[b]; });
    }
    centre_ = p;
    range_ = range;
    drift_at_ = bodies.drift;
    epoch_ = bodies.epoch;
    ++rebuilds_;
  }
  return robots_;
}

void VirtualObstacleList::around(const VirtualObstacleBoard& board, std::uint32_t robot, Vec2 p, double range,
                                 std::vector<VirtualObstacle>& out) {
  const std::uint64_t count = board.known_count(robot);
  if (!(skin_ > 0.0) || count == VirtualObstacleBoard::kUnknown) {
    board.query(robot, p, range, out);
    return;
  }
  // A hair inside the skin, so that rounding cannot drop one the board would give.
  const double keep = skin_ * (1.0 - 1e-6);
  if (count < count_ || range != range_ || !(distance(p, centre_) <= keep)) {
    board.query(robot, p, range + skin_, list_);
    centre_ = p;
    range_ = range;
    ++rebuilds_;
  } else if (count > count_) {
    // Learnt since: after all the list holds in the board's order; the board's test at the
    // list's centre, as the query that took it.
    const auto known = board.known_by(robot);
    for (std::size_t k = count_; k < count; ++k) {
      if (distance(centre_, known[k].center) - known[k].radius <= range_ + skin_) list_.push_back(known[k]);
    }
  }
  count_ = count;
  out.clear();
  // The board's test (VirtualObstacleBoard::query), in its order.
  for (const VirtualObstacle& v : list_) {
    if (distance(p, v.center) - v.radius <= range) out.push_back(v);
  }
}

double neighbour_skin(const Scenario& scenario) {
  return std::max(0.1 * scenario.sensor.range, 2.0 * scenario.robot.radius);
}

RobotAgent make_robot_agent(const Scenario& scenario, std::size_t i, bool with_planner) {
  RobotAgent a;
  a.neighbours = NeighbourList(neighbour_skin(scenario));
  a.robot_neighbours = RobotNeighbourList(neighbour_skin(scenario));
  a.known_vos = VirtualObstacleList(neighbour_skin(scenario));
  a.goal = scenario.goal_of(i);
  a.state.pose = {scenario.robots[i].start, wrap_angle(scenario.yaw_of(i))};
  if (!with_planner) return a;
  // The planner's and the sensor's streams are seeded alike wherever the robot runs (Simulation
  // or its DDS agent), so both see the same noise.
  a.sensor_rng = Rng(mix_seed(scenario.sim.seed ^ kSensorStream, i));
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
  boxes_.clear();
  bool joined = last_.size() != discs.size();
  if (joined) {
    last_.assign(discs.size(), Vec2{});
    radii_.assign(discs.size(), 0.0);
    last_in_world_.assign(discs.size(), 0);
  }
  double moved = 0.0;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    if (!in_world[i]) {
      last_in_world_[i] = 0;
      continue;
    }
    running.push_back(static_cast<std::uint32_t>(i));
    boxes_.push_back(bounding_box(discs[i]));
    const Circle& disc = std::get<Circle>(discs[i]);
    const Vec2 c = disc.center;
    if (last_in_world_[i]) {
      moved = std::max(moved, distance(c, last_[i]));
    } else {
      joined = true;
    }
    last_[i] = c;
    radii_[i] = disc.radius;
    last_in_world_[i] = 1;
  }
  // A NaN centre (never from the simulator; a DDS sample is checked before) voids every list.
  if (!(moved < std::numeric_limits<double>::infinity())) joined = true;
  drift += moved;
  if (joined) ++epoch;
  index.assign(boxes_, std::max(scenario.sensor.range, 4.0 * scenario.robot.radius), 64, running);
}

void sense(const World& world, const std::array<Shape, 4>& boundary, const RobotBodies& bodies, std::uint32_t i,
           Vec2 p, double range, double t, NeighbourList& neighbours, RobotNeighbourList& robots,
           std::vector<SensedObstacle>& out) {
  out.clear();
  thread_local std::vector<ObstacleHit> hits;
  world.query_among(p, range, t, neighbours.around(world, p, range), hits);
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
  // Other robots are moving discs to the sensor: closest_point(bodies.discs[j], p) to the bit,
  // from the packed centres and radii, without a load of their shapes.
  for (const std::uint32_t j : robots.around(bodies, p, range)) {
    if (j == i || !bodies.in_world[j]) continue;
    const SurfacePoint s = closest_point_on_circle(bodies.centres()[j], bodies.radii()[j], p);
    if (s.distance > range) continue;
    out.push_back({SensedKind::Robot, bodies.robot_of(j), &bodies.discs[j], {}, bodies.velocities[j], s});
  }
}

LaserScan lidar_geometry(const SensorParams& s) {
  constexpr double kTwoPi = 6.283185307179586;
  // All round, the last ray stops an increment short of the first; otherwise both edges of the
  // field of view are rays (LaserScan's angle_max = angle_min + (n - 1) angle_increment).
  const bool all_round = s.fov >= kTwoPi - 1e-9;
  const double increment = s.rays < 2 ? 0.0 : s.fov / (all_round ? s.rays : s.rays - 1);
  return {.angle_min = s.rays < 2 ? 0.0 : -0.5 * s.fov,
          .angle_increment = increment,
          .range_min = s.range_min,
          .range_max = s.range,
          .noise = s.noise};
}

LaserScan scan(RobotAgent& a, std::uint32_t i, const Scenario& scenario, const World& world, const RobotBodies& bodies,
               double t, std::vector<SensedObstacle>& out) {
  const SensorParams& s = scenario.sensor;
  const Vec2 p = a.state.pose.position;
  const Aabb& b = world.bounds();
  const LaserScan laser = lidar_geometry(s);
  a.scan_pose = a.state.pose;
  const auto rays = static_cast<std::size_t>(s.rays);
  a.ranges.assign(rays, 0.0);
  a.hit_points.clear();
  a.hit_discs.clear();
  out.clear();
  for (std::size_t k = 0; k < rays; ++k) {
    const Vec2 u = from_angle(a.state.pose.yaw + laser.angle(k));
    const RayHit hit = world.ray_cast(p, u, s.range, t);
    double d = hit.distance;
    SensedObstacle met{.kind = SensedKind::Obstacle, .id = hit.index};
    if (std::isfinite(d)) met.velocity = world.obstacles()[hit.index].velocity;
    // The arena's edges are walls too: the ray leaves the bounds where it meets one.
    const double exits[4] = {u.y < 0.0 ? (b.min.y - p.y) / u.y : kInfinity, u.x > 0.0 ? (b.max.x - p.x) / u.x : kInfinity,
                             u.y > 0.0 ? (b.max.y - p.y) / u.y : kInfinity, u.x < 0.0 ? (b.min.x - p.x) / u.x : kInfinity};
    for (std::uint32_t e = 0; e < 4; ++e) {
      if (exits[e] < d && exits[e] <= s.range) {
        d = std::max(exits[e], 0.0);
        met = {.kind = SensedKind::Boundary, .id = e};
      }
    }
    bodies.index.walk_ray(p, u, std::min(d, s.range), [&](std::uint32_t j) {
      if (j == i) return d;
      const Circle& c = std::get<Circle>(bodies.discs[j]);
      const double hit_at = ray_capsule(p, u, {c.center, c.center, c.radius});
      // Of two robots met at one distance, the lower robot index, whatever the slots' order.
      const std::uint32_t robot = bodies.robot_of(j);
      const bool tie = hit_at == d && met.kind == SensedKind::Robot && robot < met.id;
      if ((hit_at < d || tie) && hit_at <= s.range) {
        d = hit_at;
        met = {.kind = SensedKind::Robot, .id = robot, .velocity = bodies.velocities[j]};
      }
      return d;
    });
    // The draws do not depend on what the ray met, so a robot's noise stream is fixed by the
    // seed and the tick alone.
    const bool dropped = s.dropout > 0.0 && a.sensor_rng.uniform() < s.dropout;
    const double noise = s.noise > 0.0 ? s.noise * gaussian(a.sensor_rng) : 0.0;
    double range = kInfinity;
    if (std::isfinite(d) && !dropped) {
      range = d + noise;
      if (range > s.range) range = kInfinity;
      else if (range < s.range_min) range = -kInfinity;
    }
    a.ranges[k] = range;
    if (!std::isfinite(range)) continue;
    if (met.kind != SensedKind::Robot) met.id = static_cast<std::uint32_t>(k);
    const Vec2 point = p + u * range;
    met.surface = {point, range};
    a.hit_points.push_back(point);
    a.hit_discs.push_back(Circle{point, 0.0});
    out.push_back(met);
  }
  // The discs are all in place now: point at them.
  for (std::size_t k = 0; k < out.size(); ++k) out[k].shape = &a.hit_discs[k];
  LaserScan done = laser;
  done.ranges = a.ranges;
  return done;
}

void plan(RobotAgent& a, std::uint32_t i, const Scenario& scenario, const World& world,
          const std::array<Shape, 4>& boundary, const RobotBodies& bodies, const VirtualObstacleBoard& board, double t) {
  thread_local std::vector<SensedObstacle> sensed;
  thread_local std::vector<VirtualObstacle> virtual_obstacles;
  const bool lidar = scenario.sensor.model == SensorModel::Lidar;
  LaserScan laser;
  if (lidar) {
    laser = scan(a, i, scenario, world, bodies, t, sensed);
  } else {
    sense(world, boundary, bodies, i, a.state.pose.position, scenario.sensor.range, t, a.neighbours,
          a.robot_neighbours, sensed);
  }
  const std::uint32_t robot = bodies.robot_of(i);  // what the board knows it by
  a.known_vos.around(board, robot, a.state.pose.position, scenario.sensor.range, virtual_obstacles);
  // A virtual obstacle marks a local minimum of the cost towards its robot's goal: towards
  // another goal it is no trap, only a repulsion where there is nothing, which makes new minima
  // (on a 100-robot generated world, memory 0, 19 robots of 100 reached with every robot's, 59
  // with those of its own goal). A robot takes in those of the robots whose goal is its own,
  // within the goal tolerance; its own are among them.
  const double same_goal = scenario.goal_tolerance();
  std::erase_if(virtual_obstacles, [&](const VirtualObstacle& v) {
    return v.robot < scenario.robots.size() && distance(scenario.goal_of(v.robot), a.goal) > same_goal;
  });
  const Observation obs{.t = t,
                        .pose = a.state.pose,
                        .velocity = a.velocity(),
                        .wheel_speeds = {a.state.v_left, a.state.v_right},
                        .goal = a.goal,
                        .robot_radius = scenario.robot.radius,
                        .sensor_range = scenario.sensor.range,
                        .obstacles = sensed,
                        .scan = laser,
                        .hit_points = a.hit_points,
                        .virtual_obstacles = virtual_obstacles,
                        .shared_map = board.map_known_by(robot),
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
  if (lidar) {
    clearance = world.clearance(a.state.pose.position, clearance, t);  // the truth, not the scan
  } else {
    for (const SensedObstacle& o : sensed) {
      if (o.kind == SensedKind::Obstacle) clearance = std::min(clearance, o.surface.distance);
    }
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
    // The static obstacles from the robot's neighbour list when it covers the body there.
    const auto statics = a.neighbours.covering(pose.position, r);
    const double clear = statics ? world.clearance_among(pose.position, r, tk, *statics)
                                 : world.clearance(pose.position, r, tk);
    if (!contains(world.bounds(), pose.position) || clear < r) {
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

void record_outcome(RobotAgent& a, std::uint32_t i, Trace& trace, const Scenario& scenario, const World& world,
                    double t, double t_prev, std::uint64_t tick, std::size_t every) {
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
}

void record_virtual_obstacles(RobotAgent& a, std::uint32_t i, Trace& trace, double t) {
  for (VirtualObstacle& vo : a.proposed) {
    vo.robot = i;
    vo.t = t;
    trace.virtual_obstacles.push_back(vo);
    ++trace.robots[i].virtual_obstacles;
  }
}

void record_tick(RobotAgent& a, std::uint32_t i, Trace& trace, const Scenario& scenario, const World& world, double t,
                 double t_prev, std::uint64_t tick, std::size_t every) {
  record_outcome(a, i, trace, scenario, world, t, t_prev, tick, every);
  record_virtual_obstacles(a, i, trace, t);
}

}  // namespace forage
