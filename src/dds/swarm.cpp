#include "forage/dds/swarm.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "bus.hpp"
#include "forage/sim/robot_step.hpp"
#include "forage/swarm/board.hpp"

namespace forage::dds {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Most items one robot may add in one tick; beyond them the tick's items are dropped. Far above
/// what any planner learns in a tick (a fresh sensor disc of 15 m at 0.25 m cells is 11,000 cells).
constexpr std::size_t kMaxVirtualObstaclesPerTick = 4096;
constexpr std::size_t kMaxMapCellsPerTick = 1 << 18;
/// An agent resends its latest state this often while it waits: poses are best-effort.
constexpr double kResend = 0.1;  // [s]

/// A received planner mode as a string that lives as long as the process: the trace's modes are
/// string_views. Planners have a handful of modes; a sender that makes up more gets "other".
std::string_view intern_mode(const std::string& mode) {
  static std::set<std::string> modes;
  if (modes.size() >= 256 && !modes.contains(mode)) return "other";
  return *modes.insert(mode).first;
}

/// Lockstep: every robot's state and items of the ticks still open, from the bus. Only the
/// ticks `floor` and `floor + 1` can be open (the clock moves on only once a tick is complete),
/// so memory is bounded by robots x two ticks x the per-tick bounds.
class TickInbox {
 public:
  explicit TickInbox(std::size_t robots) : ticks_(robots) {}

  void pull(Bus& bus) {
    states_.clear();
    vos_.clear();
    cells_.clear();
    bus.take(states_);
    bus.take(vos_);
    bus.take(cells_);
    for (StateMsg& s : states_) {
      if (Slot* slot = slot_of(bus, s.robot, s.tick)) slot->state = std::move(s);
    }
    for (auto& m : vos_) add(bus, m, &Slot::vos, kMaxVirtualObstaclesPerTick);
    for (auto& m : cells_) add(bus, m, &Slot::cells, kMaxMapCellsPerTick);
  }

  /// Robot j's state of tick k and every item it announced have arrived.
  bool complete(std::uint32_t j, std::uint64_t k) const {
    const auto it = ticks_[j].find(k);
    if (it == ticks_[j].end() || !it->second.state) return false;
    const Slot& s = it->second;
    return s.vos.size() == s.state->virtual_obstacles && s.cells.size() == s.state->map_cells;
  }

  /// Fills robots[j], j in members, from their (complete) tick-k states, as Simulation's phase 2
  /// leaves them before outcomes are decided, pair collisions included.
  void apply(std::vector<RobotAgent>& robots, std::span<const std::uint32_t> members, std::uint64_t k,
             double radius) {
    for (std::uint32_t j : members) {
      const Slot& s = ticks_[j].at(k);
      RobotAgent& a = robots[j];
      a.state.pose = s.state->pose;
      a.state.v_left = s.state->v_left;
      a.state.v_right = s.state->v_right;
      a.plan_status = s.state->plan_status;
      a.moved = s.state->moved;
      a.collided = s.state->collided;
      a.local_minimum = s.state->local_minimum;
      a.clearance_at_t = s.state->clearance;
      a.mode = intern_mode(s.state->mode);
      a.proposed = s.vos;
      a.mapped = s.cells;
    }
    for (std::uint32_t i : members) {
      for (std::uint32_t j : members) {
        if (i != j && bodies_overlap(robots[i].state.pose.position, robots[j].state.pose.position, radius)) {
          robots[i].collided = true;
        }
      }
    }
  }

  /// Tick k is done: its slots and every older one go, and their late samples are stale.
  void close(std::uint64_t k) {
    floor_ = k + 1;
    for (auto& t : ticks_) t.erase(t.begin(), t.upper_bound(k));
  }

 private:
  struct Slot {
    std::optional<StateMsg> state;
    std::vector<VirtualObstacle> vos;
    std::vector<MapCell> cells;
  };

  Slot* slot_of(Bus& bus, std::uint32_t robot, std::uint64_t tick) {
    if (tick < floor_) return nullptr;  // a resent state of a closed tick: no harm, not counted
    if (tick > floor_ + 1) {
      bus.guard().drop("bad_tick");
      return nullptr;
    }
    return &ticks_[robot][tick];
  }

  template <class T>
  void add(Bus& bus, ItemsMsg<T>& m, std::vector<T> Slot::*field, std::size_t limit) {
    if (m.tick < floor_) {
      bus.guard().drop("stale");  // reliable delivery sends each once: this one came too late
      return;
    }
    Slot* slot = slot_of(bus, m.robot, m.tick);
    if (slot == nullptr) return;
    std::vector<T>& items = slot->*field;
    if (items.size() + m.items.size() > limit) {
      bus.guard().drop("too_many", m.items.size());
      return;
    }
    items.insert(items.end(), m.items.begin(), m.items.end());
  }

  std::vector<std::map<std::uint64_t, Slot>> ticks_;
  std::uint64_t floor_ = 0;
  std::vector<StateMsg> states_;
  std::vector<ItemsMsg<VirtualObstacle>> vos_;
  std::vector<ItemsMsg<MapCell>> cells_;
};

/// The robots still in the world and not lost, in robot order.
std::vector<std::uint32_t> members_of(const std::vector<RobotAgent>& robots, const std::vector<std::uint8_t>& lost) {
  std::vector<std::uint32_t> out;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (robots[j].status == RobotStatus::Running && !lost[j]) out.push_back(static_cast<std::uint32_t>(j));
  }
  return out;
}

/// Phase 2's last step, as Simulation does it: the tick's items join the board in robot order,
/// then the communication model delivers what it can at t.
void share(LocalBoard& board, std::vector<RobotAgent>& robots, std::span<const std::uint32_t> members, double t) {
  std::vector<Vec2> positions(robots.size());
  std::vector<std::uint8_t> in_world(robots.size(), 0);
  for (std::uint32_t j : members) {
    board.publish(robots[j].proposed);
    board.publish_map(robots[j].mapped);
    positions[j] = robots[j].state.pose.position;
    in_world[j] = robots[j].status == RobotStatus::Running ? 1 : 0;
  }
  board.exchange(t, positions, in_world);
}

StateMsg state_of(const RobotAgent& a, std::uint32_t robot, std::uint64_t tick) {
  return {.robot = robot,
          .tick = tick,
          .pose = a.state.pose,
          .v_left = a.state.v_left,
          .v_right = a.state.v_right,
          .status = a.status,
          .plan_status = a.plan_status,
          .moved = a.moved,
          .collided = a.collided,
          .local_minimum = a.local_minimum,
          .clearance = a.clearance_at_t,
          .mode = std::string(a.mode),
          .virtual_obstacles = static_cast<std::uint32_t>(a.proposed.size()),
          .map_cells = static_cast<std::uint32_t>(a.mapped.size())};
}

void run_lockstep_agent(const Scenario& s, std::uint32_t self, const DdsOptions& opt) {
  const std::size_t n = s.robots.size();
  const double dt = s.sim.dt;
  Bus bus(s, opt.domain);
  const World world = make_world(s);
  const auto boundary = boundary_slabs(s.bounds);
  LocalBoard board(s.swarm, n);
  // Every robot as this agent knows it; only its own has a planner.
  std::vector<RobotAgent> robots;
  for (std::size_t j = 0; j < n; ++j) robots.push_back(make_robot_agent(s, j, j == self));
  RobotAgent& me = robots[self];
  std::vector<std::uint8_t> lost(n, 0);
  RobotBodies bodies(n);
  TickInbox inbox(n);

  StateMsg mine = state_of(me, self, 0);
  bus.write(mine, dt);
  auto sent = Clock::now();
  std::uint64_t computed = 0;  // the tick of our latest state
  ClockMsg clock;
  auto heard = Clock::now();
  // Waits, resending our state and following the clock, until done() or the clock stops.
  auto wait_until = [&](auto done) {
    for (;;) {
      std::vector<ClockMsg> clocks;
      bus.take(clocks);
      for (const ClockMsg& c : clocks) {
        if (c.tick >= clock.tick) clock = c;
        heard = Clock::now();
      }
      if (clock.stop) return false;
      for (std::uint32_t j : clock.lost) lost[j] = 1;
      inbox.pull(bus);
      if (done()) return true;
      if (seconds_since(sent) > kResend) {
        bus.write(mine, dt);
        sent = Clock::now();
      }
      if (seconds_since(heard) > opt.clock_timeout) throw std::runtime_error("no clock from the recorder");
      bus.wait(0.02);
    }
  };
  for (;;) {
    if (!wait_until([&] { return clock.tick == computed + 1 || lost[self]; })) return;
    if (lost[self]) throw std::runtime_error("the recorder marked this robot lost");
    const std::uint64_t k = clock.tick;
    const std::uint64_t prev = k - 1;
    const double t_prev = static_cast<double>(prev) * dt;
    const std::vector<std::uint32_t> members = members_of(robots, lost);
    auto complete = [&] {
      return std::all_of(members.begin(), members.end(), [&](std::uint32_t j) { return lost[j] || inbox.complete(j, prev); });
    };
    if (!wait_until(complete)) return;
    std::vector<std::uint32_t> present;
    for (std::uint32_t j : members) {
      if (!lost[j]) present.push_back(j);
    }
    // Our own state came back through the bus like everyone's; our planner's state is ours.
    const DiffDriveState own = me.state;
    inbox.apply(robots, present, prev, s.robot.radius);
    me.state = own;
    if (prev >= 1) {
      for (std::uint32_t j : present) robots[j].status = tick_outcome(robots[j], s, t_prev);
      share(board, robots, present, t_prev);
    }
    inbox.close(prev);
    computed = k;
    if (me.status != RobotStatus::Running) {
      // Ended: stay until the stop, so that what we published stays available to late readers.
      bus.write(StatusMsg{self, me.status}, t_prev);
      wait_until([] { return false; });
      return;
    }
    for (std::size_t j = 0; j < n; ++j) {
      bodies.in_world[j] = robots[j].status == RobotStatus::Running && !lost[j] ? 1 : 0;
      bodies.discs[j] = Circle{robots[j].state.pose.position, s.robot.radius};
      bodies.velocities[j] = robots[j].velocity();
    }
    bodies.rebuild(s);
    plan(me, self, s, world, boundary, bodies, board, t_prev);
    advance(me, s, world, t_prev);
    bus.write_virtual_obstacles(self, k, dt, me.proposed);
    bus.write_map_cells(self, k, dt, me.mapped);
    mine = state_of(me, self, k);
    bus.write(mine, dt);
    sent = Clock::now();
  }
}

Recording run_lockstep_recorder(const Scenario& s, const DdsOptions& opt) {
  const std::size_t n = s.robots.size();
  const double dt = s.sim.dt;
  Bus bus(s, opt.domain);
  const World world = make_world(s);
  std::vector<RobotAgent> robots;
  Recording rec;
  rec.trace.dt = dt;
  for (std::size_t j = 0; j < n; ++j) {
    robots.push_back(make_robot_agent(s, j, false));
    rec.trace.robots.push_back(start_trace(s, world, robots.back(), j));
  }
  std::vector<std::uint8_t> lost(n, 0);
  TickInbox inbox(n);
  for (std::uint64_t k = 0;; ++k) {
    const std::vector<std::uint32_t> members = members_of(robots, lost);
    const auto t0 = Clock::now();
    const double timeout = k == 0 ? opt.join_timeout : opt.lost_timeout;
    for (;;) {
      inbox.pull(bus);
      const bool all = std::all_of(members.begin(), members.end(), [&](std::uint32_t j) { return inbox.complete(j, k); });
      if (all) break;
      if (seconds_since(t0) > timeout) {
        for (std::uint32_t j : members) {
          if (inbox.complete(j, k)) continue;
          lost[j] = 1;
          RobotTrace& rt = rec.trace.robots[j];
          rt.status = robots[j].status = RobotStatus::Lost;
          rt.end_time = k == 0 ? 0.0 : static_cast<double>(k - 1) * dt;
          if (rt.samples.back().t != rt.last_sample.t) rt.samples.push_back(rt.last_sample);
          rec.lost.push_back(rt.name);
          bus.write(StatusMsg{j, RobotStatus::Lost}, rt.end_time);
        }
        break;
      }
      bus.wait(0.02);
    }
    const double t = static_cast<double>(k) * dt;
    std::vector<std::uint32_t> present;
    for (std::uint32_t j : members) {
      if (!lost[j]) present.push_back(j);
    }
    inbox.apply(robots, present, k, s.robot.radius);
    if (k >= 1) {
      for (std::uint32_t j : present) record_tick(robots[j], j, rec.trace, s, world, t, t - dt, k, 1);
    }
    inbox.close(k);
    ClockMsg clock{k + 1, false, {}};
    for (std::size_t j = 0; j < n; ++j) {
      if (lost[j]) clock.lost.push_back(static_cast<std::uint32_t>(j));
    }
    clock.stop = members_of(robots, lost).empty();
    bus.write(clock, dt);
    if (clock.stop) break;
  }
  // The stop is reliable and transient-local, but the agents must still be there to read it.
  const auto t0 = Clock::now();
  while (seconds_since(t0) < 0.5) bus.wait(0.05);
  rec.dropped = bus.guard().dropped();
  return rec;
}

}  // namespace

void run_agent(const Scenario& scenario, std::size_t robot, const DdsOptions& options) {
  if (robot >= scenario.robots.size()) throw std::out_of_range("run_agent: no such robot");
  if (options.clock == ClockMode::Lockstep) {
    run_lockstep_agent(scenario, static_cast<std::uint32_t>(robot), options);
  } else {
    throw std::runtime_error("realtime: not yet");
  }
}

Recording run_recorder(const Scenario& scenario, const DdsOptions& options) {
  if (options.clock == ClockMode::Lockstep) return run_lockstep_recorder(scenario, options);
  throw std::runtime_error("realtime: not yet");
}

}  // namespace forage::dds
