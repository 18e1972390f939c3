#include "forage/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "forage/planning/registry.hpp"
#include "forage/planning/rng.hpp"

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

/// Runs body(i) for i in [0, n) on the executor, or serially without one.
template <class Body>
void for_each_index(Executor* executor, std::size_t n, const Body& body) {
  if (executor == nullptr || n < 2) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  executor->parallel_for(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) body(i);
  });
}

}  // namespace

struct Simulation::Agent {
  DiffDriveState state;
  std::unique_ptr<LocalPlanner> planner;
  Vec2 goal;
  RobotStatus status = RobotStatus::Running;
  // Phase-1 results, consumed in phase 2.
  WheelCommand command;
  PlanStatus plan_status = PlanStatus::Moving;
  std::string_view mode = "start";
  std::vector<VirtualObstacle> proposed;
  std::vector<MapCell> mapped;
  bool local_minimum = false;
  double clearance_at_t = 0.0;  // to true obstacles, within the sensor range
  // The lidar's generator and its last scan (what the planner was given).
  Rng sensor_rng;
  std::vector<double> ranges;
  std::vector<Vec2> hit_points;
  std::vector<Shape> hit_discs;
  // Phase-2 results.
  bool moved = false;
  bool collided = false;

  Vec2 velocity() const { return from_angle(state.pose.yaw) * state.linear_speed(); }
};

Simulation::Simulation(Scenario scenario, std::unique_ptr<VirtualObstacleBoard> board, SimOptions options)
    : scenario_(std::move(scenario)), world_(make_world(scenario_)), board_(std::move(board)), options_(options) {
  if (!board_) board_ = std::make_unique<LocalBoard>(scenario_.swarm, scenario_.robots.size());
  trace_.dt = scenario_.sim.dt;
  const Aabb& b = scenario_.bounds;
  constexpr double kDepth = 1.0;
  boundary_ = {Polygon{{{b.min.x - kDepth, b.min.y - kDepth}, {b.max.x + kDepth, b.min.y - kDepth},
                        {b.max.x + kDepth, b.min.y}, {b.min.x - kDepth, b.min.y}}},
               Polygon{{{b.max.x, b.min.y - kDepth}, {b.max.x + kDepth, b.min.y - kDepth},
                        {b.max.x + kDepth, b.max.y + kDepth}, {b.max.x, b.max.y + kDepth}}},
               Polygon{{{b.min.x - kDepth, b.max.y}, {b.max.x + kDepth, b.max.y},
                        {b.max.x + kDepth, b.max.y + kDepth}, {b.min.x - kDepth, b.max.y + kDepth}}},
               Polygon{{{b.min.x - kDepth, b.min.y - kDepth}, {b.min.x, b.min.y - kDepth},
                        {b.min.x, b.max.y + kDepth}, {b.min.x - kDepth, b.max.y + kDepth}}}};
  const std::size_t n = scenario_.robots.size();
  agents_.resize(n);
  trace_.robots.resize(n);
  robot_discs_.resize(n);
  const double horizon = scenario_.sensor.range;
  for (std::size_t i = 0; i < n; ++i) {
    Agent& a = agents_[i];
    a.goal = scenario_.goal_of(i);
    a.state.pose = {scenario_.robots[i].start, wrap_angle(scenario_.yaw_of(i))};
    const PlannerContext context{.robot_index = static_cast<std::uint32_t>(i),
                                 .scale = scale_of(scenario_),
                                 .seed = mix_seed(scenario_.sim.seed, i),
                                 .bounds = scenario_.bounds};
    a.planner = make_planner(scenario_.planner, context);
    a.sensor_rng = Rng(mix_seed(scenario_.sim.seed ^ kSensorStream, i));
    RobotTrace& rt = trace_.robots[i];
    rt.name = scenario_.robots[i].name;
    rt.goal = a.goal;
    rt.samples.push_back({0.0, a.state.pose, 0.0, 0.0, "start"});
    rt.last_sample = rt.samples.back();
    rt.min_clearance = world_.clearance(a.state.pose.position, horizon, 0.0) - scenario_.robot.radius;
    robot_discs_[i] = Circle{a.state.pose.position, scenario_.robot.radius};
  }
  rebuild_robot_index();
}

Simulation::~Simulation() = default;

bool Simulation::done() const { return running_.empty(); }

void Simulation::rebuild_robot_index() {
  running_.clear();
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (agents_[i].status != RobotStatus::Running) continue;
    running_.push_back(static_cast<std::uint32_t>(i));
    boxes.push_back(bounding_box(robot_discs_[i]));
  }
  robot_index_ = GridIndex(boxes, std::max(scenario_.sensor.range, 4.0 * scenario_.robot.radius));
}

void Simulation::sense(std::size_t i, std::vector<SensedObstacle>& out) const {
  out.clear();
  const Vec2 p = agents_[i].state.pose.position;
  const double range = scenario_.sensor.range;
  thread_local std::vector<ObstacleHit> hits;
  world_.query(p, range, t_, hits);
  for (const ObstacleHit& h : hits) {
    const Obstacle& o = world_.obstacles()[h.index];
    out.push_back({SensedKind::Obstacle, h.index, &o.shape, world_.offset(h.index, t_), o.velocity, h.surface});
  }
  // Each edge's slab is at least as far as the edge's line: most robots are far from every edge.
  const Aabb& b = world_.bounds();
  const double edge_distance[4] = {p.y - b.min.y, b.max.x - p.x, b.max.y - p.y, p.x - b.min.x};
  for (std::uint32_t e = 0; e < boundary_.size(); ++e) {
    if (edge_distance[e] > range) continue;
    const SurfacePoint s = closest_point(boundary_[e], p);
    if (s.distance <= range) out.push_back({SensedKind::Boundary, e, &boundary_[e], {}, {}, s});
  }
  // Other robots are moving discs to the sensor. Docked and ended robots have left the world.
  thread_local std::vector<std::uint32_t> near;
  robot_index_.query(inflated(Aabb{p, p}, range), near);
  for (std::uint32_t k : near) {
    const std::uint32_t j = running_[k];
    if (j == i) continue;
    const SurfacePoint s = closest_point(robot_discs_[j], p);
    if (s.distance > range) continue;
    out.push_back({SensedKind::Robot, j, &robot_discs_[j], {}, agents_[j].velocity(), s});
  }
}

LaserScan Simulation::scan(std::size_t i, std::vector<SensedObstacle>& out) {
  Agent& a = agents_[i];
  const SensorParams& s = scenario_.sensor;
  const Vec2 p = a.state.pose.position;
  const Aabb& b = world_.bounds();
  constexpr double kTwoPi = 6.283185307179586;
  // All round, the last ray stops an increment short of the first; otherwise both edges of the
  // field of view are rays (LaserScan's angle_max = angle_min + (n - 1) angle_increment).
  const bool all_round = s.fov >= kTwoPi - 1e-9;
  const double increment = s.rays < 2 ? 0.0 : s.fov / (all_round ? s.rays : s.rays - 1);
  const LaserScan scan{.angle_min = s.rays < 2 ? 0.0 : -0.5 * s.fov,
                       .angle_increment = increment,
                       .range_min = s.range_min,
                       .range_max = s.range,
                       .noise = s.noise};
  const auto rays = static_cast<std::size_t>(s.rays);
  a.ranges.assign(rays, 0.0);
  a.hit_points.clear();
  a.hit_discs.clear();
  out.clear();
  for (std::size_t k = 0; k < rays; ++k) {
    const Vec2 u = from_angle(a.state.pose.yaw + scan.angle(k));
    const RayHit hit = world_.ray_cast(p, u, s.range, t_);
    double d = hit.distance;
    SensedObstacle met{.kind = SensedKind::Obstacle, .id = hit.index};
    if (std::isfinite(d)) met.velocity = world_.obstacles()[hit.index].velocity;
    // The arena's edges are walls too: the ray leaves the bounds where it meets one.
    const double exits[4] = {u.y < 0.0 ? (b.min.y - p.y) / u.y : kInfinity, u.x > 0.0 ? (b.max.x - p.x) / u.x : kInfinity,
                             u.y > 0.0 ? (b.max.y - p.y) / u.y : kInfinity, u.x < 0.0 ? (b.min.x - p.x) / u.x : kInfinity};
    for (std::uint32_t e = 0; e < 4; ++e) {
      if (exits[e] < d && exits[e] <= s.range) {
        d = std::max(exits[e], 0.0);
        met = {.kind = SensedKind::Boundary, .id = e};
      }
    }
    robot_index_.walk_ray(p, u, std::min(d, s.range), [&](std::uint32_t m) {
      const std::uint32_t j = running_[m];
      if (j == i) return d;
      const Circle& c = std::get<Circle>(robot_discs_[j]);
      const double t = ray_capsule(p, u, {c.center, c.center, c.radius});
      if (t < d && t <= s.range) {
        d = t;
        met = {.kind = SensedKind::Robot, .id = j, .velocity = agents_[j].velocity()};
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
  LaserScan done = scan;
  done.ranges = a.ranges;
  return done;
}

void Simulation::plan(std::size_t i) {
  Agent& a = agents_[i];
  thread_local std::vector<SensedObstacle> sensed;
  thread_local std::vector<VirtualObstacle> virtual_obstacles;
  const bool lidar = scenario_.sensor.model == SensorModel::Lidar;
  LaserScan laser;
  if (lidar) laser = scan(i, sensed);
  else sense(i, sensed);
  board_->query(static_cast<std::uint32_t>(i), a.state.pose.position, scenario_.sensor.range, virtual_obstacles);
  const Observation obs{.t = t_,
                        .pose = a.state.pose,
                        .velocity = a.velocity(),
                        .wheel_speeds = {a.state.v_left, a.state.v_right},
                        .goal = a.goal,
                        .robot_radius = scenario_.robot.radius,
                        .sensor_range = scenario_.sensor.range,
                        .obstacles = sensed,
                        .scan = laser,
                        .hit_points = a.hit_points,
                        .virtual_obstacles = virtual_obstacles,
                        .shared_map = board_->map_known_by(static_cast<std::uint32_t>(i))};
  PlanStep plan = a.planner->step(obs);
  a.plan_status = plan.status;
  a.mode = plan.mode;
  a.local_minimum = plan.local_minimum;
  a.proposed = std::move(plan.proposed);
  a.mapped = std::move(plan.mapped);
  a.command = track(a.state, plan.target, plan.max_speed, scenario_.robot, TrackingParams::for_robot(scenario_.robot));
  double clearance = scenario_.sensor.range;
  if (lidar) {
    clearance = world_.clearance(a.state.pose.position, clearance, t_);  // the truth, not the scan
  } else {
    for (const SensedObstacle& o : sensed) {
      if (o.kind == SensedKind::Obstacle) clearance = std::min(clearance, o.surface.distance);
    }
  }
  a.clearance_at_t = clearance - scenario_.robot.radius;
}

void Simulation::advance(std::size_t i) {
  Agent& a = agents_[i];
  a.moved = false;
  a.collided = false;
  if (a.plan_status != PlanStatus::Moving) return;
  const Pose start = a.state.pose;
  const double dt = scenario_.sim.dt;
  a.state = integrate(a.state, a.command, scenario_.robot, dt);
  a.moved = true;
  // The body is tested along the swept arc, at points at most r/2 apart (so a wall of any
  // thickness cannot lie between two of them unseen), with moving obstacles where they are at
  // each point's time; a long step no longer tunnels. validate() bounds the points per step
  // (sim.dt against max_wheel_speed and radius). A robot that collides stops where it did.
  const double r = scenario_.robot.radius;
  const double travel = std::abs(a.state.linear_speed()) * dt;
  const auto points = static_cast<int>(std::max(1.0, std::ceil(travel / (0.5 * r))));
  for (int k = 1; k <= points; ++k) {
    const double f = static_cast<double>(k) / points;
    const Pose pose = k == points ? a.state.pose : pose_along_step(start, a.state, scenario_.robot.wheel_base, dt, f);
    const double t = k == points ? t_ + dt : t_ + f * dt;
    if (!contains(world_.bounds(), pose.position) || world_.clearance(pose.position, r, t) < r) {
      a.collided = true;
      a.state.pose = pose;
      return;
    }
  }
}

bool Simulation::step() {
  if (done()) return false;
  const double dt = scenario_.sim.dt;
  const double r = scenario_.robot.radius;

  // Phase 1: sense, plan and command from the state at t only.
  for_each_index(options_.executor, running_.size(), [&](std::size_t k) { plan(running_[k]); });

  // Phase 2: integrate everyone and test each against the world at t + dt...
  for_each_index(options_.executor, running_.size(), [&](std::size_t k) { advance(running_[k]); });
  ++tick_;
  const double t_prev = t_;
  t_ = static_cast<double>(tick_) * dt;
  for (std::uint32_t i : running_) {
    if (agents_[i].moved) robot_discs_[i] = Circle{agents_[i].state.pose.position, r};
  }
  // ...and against each other: a pair of bodies that overlap has collided.
  std::vector<Aabb> boxes;
  boxes.reserve(running_.size());
  for (std::uint32_t i : running_) boxes.push_back(bounding_box(robot_discs_[i]));
  const GridIndex moved_index(boxes, std::max(4.0 * r, 1.0));
  for_each_index(options_.executor, running_.size(), [&](std::size_t k) {
    thread_local std::vector<std::uint32_t> near;
    const std::uint32_t i = running_[k];
    moved_index.query(boxes[k], near);
    for (std::uint32_t m : near) {
      const std::uint32_t j = running_[m];
      if (j != i && distance2(agents_[i].state.pose.position, agents_[j].state.pose.position) < 4.0 * r * r) {
        agents_[i].collided = true;  // each robot marks only itself: the pair is symmetric
      }
    }
  });

  // Outcomes, samples and virtual obstacles, in robot order.
  const std::size_t every = options_.record_every;
  for (std::uint32_t i : running_) {
    Agent& a = agents_[i];
    RobotTrace& rt = trace_.robots[i];
    rt.min_clearance = std::min(rt.min_clearance, a.clearance_at_t);
    if (a.local_minimum) ++rt.local_minima;
    if (!a.moved) {
      a.status = a.plan_status == PlanStatus::Stuck ? RobotStatus::Stuck : RobotStatus::Unreachable;
      rt.end_time = t_prev;
      // The last sample is where the robot ended, recorded or not.
      if (rt.samples.back().t != t_prev) rt.samples.push_back(rt.last_sample);
    } else {
      const Sample sample{t_, a.state.pose, a.state.v_left, a.state.v_right, a.mode};
      rt.path_length += distance(rt.last_sample.pose.position, sample.pose.position);
      ++rt.steps;
      if (a.collided) {
        a.status = RobotStatus::Collided;
      } else if (distance(a.state.pose.position, a.goal) <= scenario_.goal_tolerance()) {
        a.status = RobotStatus::Reached;
      } else if (t_ >= scenario_.sim.max_time - 1e-9 * dt) {
        a.status = RobotStatus::Timeout;
      }
      const bool ended = a.status != RobotStatus::Running;
      if (ended || (every != 0 && tick_ % every == 0)) rt.samples.push_back(sample);
      rt.last_sample = sample;
      if (ended) {
        rt.end_time = t_;
        rt.min_clearance = std::min(rt.min_clearance,
                                    world_.clearance(a.state.pose.position, scenario_.sensor.range, t_) - r);
      }
    }
    rt.status = a.status;
    for (VirtualObstacle& vo : a.proposed) {
      vo.robot = i;
      vo.t = t_;
      trace_.virtual_obstacles.push_back(vo);
      ++rt.virtual_obstacles;
    }
  }
  // Virtual obstacles join the board in robot order; the communication model then delivers
  // what it can at t.
  std::vector<Vec2> positions(agents_.size());
  std::vector<std::uint8_t> in_world(agents_.size(), 0);
  for (std::uint32_t i : running_) {
    Agent& a = agents_[i];
    board_->publish(a.proposed);
    a.proposed.clear();
    for (MapCell& c : a.mapped) {
      c.robot = i;
      c.t = t_;
    }
    board_->publish_map(a.mapped);
    a.mapped.clear();
    positions[i] = a.state.pose.position;
    in_world[i] = a.status == RobotStatus::Running ? 1 : 0;
  }
  board_->exchange(t_, positions, in_world);
  rebuild_robot_index();
  return !done();
}

const Trace& Simulation::run() {
  while (step()) {
  }
  return trace_;
}

}  // namespace forage
