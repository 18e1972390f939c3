#include "forage/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "forage/planning/memory_map.hpp"


namespace forage {

namespace {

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

/// The index along a Hilbert curve over a 2^16 x 2^16 grid of cell (x, y) (Hilbert 1891; the
/// iterative form of Warren, Hacker's Delight, 2nd ed., 16-2): cells near on the curve are
/// near in the plane.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  constexpr std::uint32_t kSide = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = kSide / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = kSide - 1 - x;
        y = kSide - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

/// The robots by the Hilbert index of their starts over the bounds, ties in robot order:
/// Simulation's slots (RobotBodies::robots).
std::vector<std::uint32_t> slots_by_start(const Scenario& scenario) {
  const std::size_t n = scenario.robots.size();
  const Aabb& b = scenario.bounds;
  auto cell = [](double v, double lo, double hi) {
    const double f = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    return static_cast<std::uint32_t>(std::clamp(f, 0.0, 1.0) * 65535.0);  // NaN: validate() refuses it
  };
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = scenario.robots[i].start;
    key[i] = hilbert_index(cell(p.x, b.min.x, b.max.x), cell(p.y, b.min.y, b.max.y));
  }
  std::vector<std::uint32_t> robots(n);
  for (std::size_t i = 0; i < n; ++i) robots[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(robots.begin(), robots.end(), [&](std::uint32_t a, std::uint32_t c) { return key[a] < key[c]; });
  return robots;
}

}  // namespace

std::size_t default_record_every(const Scenario& scenario, std::size_t max_samples) {
  // A robot keeps its start, its end, and a sample every `every` ticks between.
  const double robots = static_cast<double>(std::max<std::size_t>(1, scenario.robots.size()));
  const double ticks = std::ceil(scenario.sim.max_time / scenario.sim.dt);
  const double room = static_cast<double>(max_samples) / robots - 2.0;
  if (!(room >= 1.0)) return 0;
  return static_cast<std::size_t>(std::max(1.0, std::ceil(ticks / room)));
}

Simulation::Simulation(Scenario scenario, std::unique_ptr<VirtualObstacleBoard> board, SimOptions options)
    : scenario_(std::move(scenario)),
      world_(make_world(scenario_)),
      board_(std::move(board)),
      options_(options),
      record_every_(options.record_every.value_or(default_record_every(scenario_))) {
  if (!board_) board_ = std::make_unique<LocalBoard>(scenario_.swarm, scenario_.robots.size());
  trace_.dt = scenario_.sim.dt;
  boundary_ = boundary_slabs(scenario_.bounds);
  const std::size_t n = scenario_.robots.size();
  agents_.reserve(n);
  trace_.robots.resize(n);
  bodies_ = RobotBodies(n);
  // Robots that start near each other get nearby slots, and their agents (and planners) are
  // made in slot order: a robot's neighbours' bodies, and the next robot's state, then lie
  // near in memory (PERFORMANCE.md, "Issue 14, eleventh pass"). Outputs stay in robot order.
  bodies_.robots = slots_by_start(scenario_);
  slot_of_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t i = bodies_.robots[s];
    slot_of_[i] = static_cast<std::uint32_t>(s);
    const RobotAgent& a = agents_.emplace_back(make_robot_agent(scenario_, i));
    trace_.robots[i] = start_trace(scenario_, world_, a, i);
    bodies_.discs[s] = Circle{a.state.pose.position, scenario_.robot.radius};
  }
  rebuild_robot_index();
}

Simulation::~Simulation() = default;

bool Simulation::done() const { return bodies_.running.empty(); }

std::size_t Simulation::planner_memory_bytes() const {
  std::size_t bytes = 0;
  for (const RobotAgent& a : agents_) bytes += a.planner ? a.planner->memory_bytes() : 0;
  return bytes;
}

void Simulation::rebuild_robot_index() {
  for_each_index(options_.executor, agents_.size(), [&](std::size_t i) {
    bodies_.in_world[i] = agents_[i].status == RobotStatus::Running ? 1 : 0;
    bodies_.velocities[i] = agents_[i].velocity();
  });
  bodies_.rebuild(scenario_);
}

bool Simulation::step() {
  if (done()) return false;
  const double dt = scenario_.sim.dt;
  const double r = scenario_.robot.radius;
  const std::vector<std::uint32_t>& running = bodies_.running;

  // Phase 1: sense, plan and command from the state at t only. (running holds slots.)
  for_each_index(options_.executor, running.size(), [&](std::size_t k) {
    plan(agents_[running[k]], running[k], scenario_, world_, boundary_, bodies_, *board_, t_);
  });

  // Phase 2: integrate everyone and test each against the world at t + dt...
  for_each_index(options_.executor, running.size(),
                 [&](std::size_t k) { advance(agents_[running[k]], scenario_, world_, t_); });
  ++tick_;
  const double t_prev = t_;
  t_ = static_cast<double>(tick_) * dt;
  double largest_step = 0.0;
  for (std::uint32_t i : running) {
    if (!agents_[i].moved) continue;
    bodies_.discs[i] = Circle{agents_[i].state.pose.position, r};
    largest_step = std::max(largest_step, distance(agents_[i].state.pose.position, bodies_.centres()[i]));
  }
  // ...and against each other: a pair of bodies that overlap has collided. The robots' index
  // still holds the bodies where they were at t, each since moved by at most largest_step: a
  // body that overlaps robot i's now was within that much more of it then.
  const double grow = 1.000001 * (r + largest_step);  // and rounding
  for_each_index(options_.executor, running.size(), [&](std::size_t k) {
    thread_local std::vector<std::uint32_t> near;
    const std::uint32_t i = running[k];
    const Vec2 c = agents_[i].state.pose.position;
    bodies_.index.query({{c.x - grow, c.y - grow}, {c.x + grow, c.y + grow}}, near);
    for (const std::uint32_t j : near) {
      if (j != i && bodies_overlap(agents_[i].state.pose.position, agents_[j].state.pose.position, r)) {
        agents_[i].collided = true;  // each robot marks only itself: the pair is symmetric
      }
    }
  });

  // Outcomes and samples, each robot's own.
  const bool keep_scans = options_.scan_every != 0 && scenario_.sensor.model == SensorModel::Lidar;
  for_each_index(options_.executor, running.size(), [&](std::size_t k) {
    // The agents lie in slot order, the trace in robot order: ask for a later robot's trace
    // while this one's is written, so that its misses overlap (the trace is read and written
    // nowhere else in this loop).
    constexpr std::size_t kAhead = 8;
    if (k + kAhead < running.size()) {
      const auto* ahead = reinterpret_cast<const char*>(&trace_.robots[bodies_.robot_of(running[k + kAhead])]);
      for (std::size_t line = 0; line < sizeof(RobotTrace); line += 64) __builtin_prefetch(ahead + line, 1);
    }
    RobotAgent& a = agents_[running[k]];
    const std::uint32_t i = bodies_.robot_of(running[k]);
    record_outcome(a, i, trace_, scenario_, world_, t_, t_prev, tick_, record_every_);
    // Its run has ended: its planner may free what only planning needs (a swarm runs on).
    if (a.status != RobotStatus::Running && a.planner) a.planner->finished();
    // The scan this tick was planned from, cast at t_prev: on the period from t = 0, and the
    // robot's last.
    if (keep_scans && ((tick_ - 1) % options_.scan_every == 0 || a.status != RobotStatus::Running)) {
      trace_.robots[i].scans.push_back({t_prev, a.scan_pose, std::vector<float>(a.ranges.begin(), a.ranges.end())});
    }
  });
  // Virtual obstacles join the trace and the board in robot order; the communication model
  // then delivers what it can at t. Every robot's position and flag are gathered in slot order,
  // as the agents lie; only the robots with something to publish are then visited in robot
  // order (with memory 0, a few a tick).
  const std::size_t n = agents_.size();
  exchange_positions_.assign(n, Vec2{});
  exchange_in_world_.assign(n, 0);
  has_news_.assign(n, 0);
  for (std::uint32_t s = 0; s < n; ++s) {
    if (!bodies_.in_world[s]) continue;  // as at t: the index is rebuilt below
    const RobotAgent& a = agents_[s];
    const std::uint32_t i = bodies_.robot_of(s);
    exchange_positions_[i] = a.state.pose.position;
    exchange_in_world_[i] = a.status == RobotStatus::Running ? 1 : 0;
    has_news_[i] = !a.proposed.empty() || !a.mapped.empty() ? 1 : 0;
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!has_news_[i]) continue;
    RobotAgent& a = agents_[slot_of_[i]];
    record_virtual_obstacles(a, i, trace_, t_);
    board_->publish(a.proposed);
    a.proposed.clear();
    for (MapCell& c : a.mapped) {
      c.robot = i;
      c.t = t_;
    }
    board_->publish_map(a.mapped);
    a.mapped.clear();
  }
  board_->exchange(t_, exchange_positions_, exchange_in_world_);
  rebuild_robot_index();
  return !done();
}

std::vector<RobotMemory> Simulation::memories() const {
  std::vector<RobotMemory> out;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const RobotAgent& a = agents_[slot_of_[i]];
    const MemoryMap* map = a.planner ? a.planner->memory() : nullptr;
    if (map == nullptr) continue;
    RobotMemory m{.robot = scenario_.robots[i].name, .origin = scenario_.bounds.min, .resolution = map->resolution()};
    for (const MapCell& c : map->cells()) m.cells.push_back({c.ix, c.iy, c.flags, map->log_odds(c.ix, c.iy)});
    out.push_back(std::move(m));
  }
  return out;
}

const Trace& Simulation::run() {
  while (step()) {
  }
  return trace_;
}

}  // namespace forage
