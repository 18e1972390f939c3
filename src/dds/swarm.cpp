#include "forage/dds/swarm.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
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

/// A robot as its state says it is after its tick, before its outcome is decided.
void apply_state(RobotAgent& a, const StateMsg& s) {
  a.state.pose = s.pose;
  a.state.v_left = s.v_left;
  a.state.v_right = s.v_right;
  a.plan_status = s.plan_status;
  a.moved = s.moved;
  a.collided = s.collided;
  a.local_minimum = s.local_minimum;
  a.clearance_at_t = s.clearance;
  a.mode = intern_mode(s.mode);
}

/// Lockstep: every robot's state and items of the ticks still open, from the bus. Only the
/// ticks `floor` and `floor + 1` can be open (the clock moves on only once a tick is complete),
/// so memory is bounded by robots x two ticks x the per-tick bounds.
class TickInbox {
 public:
  explicit TickInbox(std::size_t robots) : ticks_(robots), heard_(robots, Clock::now()) {}

  void pull(Bus& bus) {
    states_.clear();
    vos_.clear();
    cells_.clear();
    bus.take(states_);
    bus.take(vos_);
    bus.take(cells_);
    const auto now = Clock::now();
    for (StateMsg& s : states_) {
      heard_[s.robot] = now;  // a resent state of a closed tick still says its agent is alive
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
      apply_state(robots[j], *s.state);
      robots[j].proposed = s.vos;
      robots[j].mapped = s.cells;
    }
    for (std::uint32_t i : members) {
      for (std::uint32_t j : members) {
        if (i != j && bodies_overlap(robots[i].state.pose.position, robots[j].state.pose.position, radius)) {
          robots[i].collided = true;
        }
      }
    }
  }

  /// What is missing of robot j's tick k, for the one line that says why it was lost.
  std::string missing(std::uint32_t j, std::uint64_t k) const {
    const auto it = ticks_[j].find(k);
    if (it == ticks_[j].end() || !it->second.state) return "no state";
    const Slot& s = it->second;
    return std::to_string(s.vos.size()) + "/" + std::to_string(s.state->virtual_obstacles) + " virtual obstacles, " +
           std::to_string(s.cells.size()) + "/" + std::to_string(s.state->map_cells) + " map cells";
  }

  /// Seconds since any state of robot j last arrived (or since the inbox began).
  double silent_for(std::uint32_t j) const { return seconds_since(heard_[j]); }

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
  std::vector<Clock::time_point> heard_;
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

/// The recorder gives robot j up: it ends lost where it was last heard of, and everyone is told.
void mark_lost(Recording& rec, RobotAgent& a, std::uint32_t j, Bus& bus) {
  RobotTrace& rt = rec.trace.robots[j];
  rt.status = a.status = RobotStatus::Lost;
  rt.end_time = rt.last_sample.t;
  if (rt.samples.back().t != rt.last_sample.t) rt.samples.push_back(rt.last_sample);
  rec.lost.push_back(rt.name);
  bus.write(StatusMsg{j, RobotStatus::Lost}, rt.end_time);
}

/// What the recorder holds under either clock: the bus, the world, every robot as the states
/// say (without planners), and the recording, its trace started.
struct RecorderSide {
  RecorderSide(const Scenario& s, const DdsOptions& opt) : bus(s, opt.domain, false), world(make_world(s)) {
    rec.trace.dt = s.sim.dt;
    for (std::size_t j = 0; j < s.robots.size(); ++j) {
      robots.push_back(make_robot_agent(s, j, false));
      rec.trace.robots.push_back(start_trace(s, world, robots.back(), j));
    }
  }
  /// After the stop: it is reliable and transient-local, but the agents must still be there to
  /// read it.
  Recording finish() {
    const auto t0 = Clock::now();
    while (seconds_since(t0) < 0.5) bus.wait(0.05);
    rec.dropped = bus.dropped();
    return std::move(rec);
  }
  Bus bus;
  World world;
  std::vector<RobotAgent> robots;
  Recording rec;
};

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

/// What an agent holds under either clock: the bus, its own copy of the world, the board, every
/// robot as it knows it (only its own with a planner), and their bodies for its sensor.
struct AgentSide {
  AgentSide(const Scenario& s, std::uint32_t self, const DdsOptions& opt)
      : bus(s, opt.domain, true), world(make_world(s)), boundary(boundary_slabs(s.bounds)), board(s.swarm, s.robots.size()),
        bodies(s.robots.size()) {
    for (std::size_t j = 0; j < s.robots.size(); ++j) robots.push_back(make_robot_agent(s, j, j == self));
  }
  Bus bus;
  World world;
  std::array<Shape, 4> boundary;
  LocalBoard board;
  std::vector<RobotAgent> robots;
  RobotBodies bodies;
};

void run_lockstep_agent(const Scenario& s, std::uint32_t self, const DdsOptions& opt) {
  const std::size_t n = s.robots.size();
  const double dt = s.sim.dt;
  AgentSide side(s, self, opt);
  auto& [bus, world, boundary, board, robots, bodies] = side;
  RobotAgent& me = robots[self];
  std::vector<std::uint8_t> lost(n, 0);
  TickInbox inbox(n);

  StateMsg mine = state_of(me, self, 0);
  std::optional<StateMsg> previous;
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
        // Poses are best-effort. A robot may still wait for our previous tick while we wait for
        // the next clock (the recorder had it, that robot lost it): both go again.
        if (previous) bus.write(*previous, dt);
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
    const auto waiting = Clock::now();
    bool told = false;
    auto complete_or_tell = [&] {
      if (complete()) return true;
      if (!told && seconds_since(waiting) > 0.5 * opt.lost_timeout) {
        told = true;  // once: a robot about to be lost says what it misses
        for (std::uint32_t j : members) {
          if (!lost[j] && !inbox.complete(j, prev)) {
            std::fprintf(stderr, "forage agent %s: waiting for %s's tick %llu: %s\n", s.robots[self].name.c_str(),
                         s.robots[j].name.c_str(), static_cast<unsigned long long>(prev), inbox.missing(j, prev).c_str());
          }
        }
      }
      return false;
    };
    if (!wait_until(complete_or_tell)) return;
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
    previous = std::move(mine);
    mine = state_of(me, self, k);
    bus.write(mine, dt);
    sent = Clock::now();
  }
}

Recording run_lockstep_recorder(const Scenario& s, const DdsOptions& opt) {
  const std::size_t n = s.robots.size();
  const double dt = s.sim.dt;
  RecorderSide side(s, opt);
  auto& [bus, world, robots, rec] = side;
  std::vector<std::uint8_t> lost(n, 0);
  TickInbox inbox(n);
  auto lost_list = [&] {
    std::vector<std::uint32_t> out;
    for (std::size_t j = 0; j < n; ++j) {
      if (lost[j]) out.push_back(static_cast<std::uint32_t>(j));
    }
    return out;
  };
  for (std::uint64_t k = 0;; ++k) {
    const std::vector<std::uint32_t> members = members_of(robots, lost);
    auto t0 = Clock::now();
    const double timeout = k == 0 ? opt.join_timeout : opt.lost_timeout;
    for (;;) {
      inbox.pull(bus);
      const bool all =
          std::all_of(members.begin(), members.end(), [&](std::uint32_t j) { return lost[j] || inbox.complete(j, k); });
      if (all) break;
      if (seconds_since(t0) > timeout) {
        // Lost are the silent ones. An agent that still resends its state is alive, and waits,
        // most likely, for a state of the silent one that reached us but not it: it goes on once
        // it hears that one is lost. Only when every late agent still speaks are they all lost.
        std::vector<std::uint32_t> late;
        for (std::uint32_t j : members) {
          if (!lost[j] && !inbox.complete(j, k)) late.push_back(j);
        }
        std::vector<std::uint32_t> silent;
        for (std::uint32_t j : late) {
          if (inbox.silent_for(j) > timeout) silent.push_back(j);
        }
        const bool all_late = silent.empty();
        for (std::uint32_t j : all_late ? late : silent) {
          lost[j] = 1;
          std::fprintf(stderr, "forage recorder: %s lost at tick %llu: %s\n", s.robots[j].name.c_str(),
                       static_cast<unsigned long long>(k), inbox.missing(j, k).c_str());
          mark_lost(rec, robots[j], j, bus);
        }
        if (all_late) break;
        // The same tick again, now with the lost: the survivors stop waiting for them.
        if (k >= 1) bus.write(ClockMsg{k, false, lost_list()}, dt);
        t0 = Clock::now();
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
    ClockMsg clock{k + 1, false, lost_list()};
    clock.stop = members_of(robots, lost).empty();
    bus.write(clock, dt);
    if (clock.stop) break;
  }
  return side.finish();
}

/// Wall-clock latencies of shared items from other robots, from writing to taking.
struct LatencyStats {
  std::uint64_t count = 0;
  double sum = 0.0, max = 0.0;
  void add(double age, std::size_t items) {
    count += items;
    sum += age * static_cast<double>(items);
    max = std::max(max, age);
  }
};

/// Realtime: every tick at its wall time, from the newest state of each robot received by then.
/// A robot is sensed while its agent is heard from within lost_timeout.
void run_realtime_agent(const Scenario& s, std::uint32_t self, const DdsOptions& opt) {
  const std::size_t n = s.robots.size();
  const double dt = s.sim.dt;
  AgentSide side(s, self, opt);
  auto& [bus, world, boundary, board, robots, bodies] = side;
  RobotAgent& me = robots[self];
  std::vector<std::int64_t> newest(n, -1);  // tick of the newest state of each robot
  std::vector<Clock::time_point> heard(n, Clock::now());
  LatencyStats latency;
  std::vector<StateMsg> states;
  std::vector<ItemsMsg<VirtualObstacle>> vos;
  std::vector<ItemsMsg<MapCell>> cells;
  std::vector<ClockMsg> clocks;
  bool stop = false;
  auto drain = [&] {
    states.clear();
    vos.clear();
    cells.clear();
    clocks.clear();
    bus.take(states);
    bus.take(vos);
    bus.take(cells);
    bus.take(clocks);
    for (const ClockMsg& c : clocks) stop = stop || c.stop;
    for (const StateMsg& m : states) {
      if (m.robot == self || static_cast<std::int64_t>(m.tick) <= newest[m.robot]) continue;
      newest[m.robot] = static_cast<std::int64_t>(m.tick);
      heard[m.robot] = Clock::now();
      apply_state(robots[m.robot], m);
      robots[m.robot].status = m.status;
    }
    // Our own come back too: the board learns them as the others do.
    for (const auto& m : vos) {
      if (m.robot != self) latency.add(m.age, m.items.size());
      board.publish(m.items);
    }
    for (const auto& m : cells) board.publish_map(m.items);
  };
  // The swarm starts together: once the recorder has every robot's first state (its clock says
  // so) and we have heard from every robot, or after join_timeout. Until then our state goes out
  // every 100 ms, for the others to discover us.
  const auto joining = Clock::now();
  bool started = false;
  while (!started && seconds_since(joining) < opt.join_timeout) {
    bus.write(state_of(me, self, 0), dt);
    const auto sent = Clock::now();
    while (seconds_since(sent) < kResend) {
      bus.wait(kResend);
      clocks.clear();
      bus.take(clocks);
      started = started || !clocks.empty();
      drain();
    }
    newest[self] = 0;
    started = started && std::all_of(newest.begin(), newest.end(), [](std::int64_t t) { return t >= 0; });
  }
  const auto start = Clock::now();
  for (std::uint64_t tick = 0; me.status == RobotStatus::Running; ++tick) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(static_cast<double>(tick) * dt));
    // Taking samples as they come keeps the wait a wait: a reader with data wakes the waitset.
    do {
      drain();
      if (stop) return;
      bus.wait(std::max(0.0, std::chrono::duration<double>(due - Clock::now()).count()));
    } while (Clock::now() < due);
    drain();
    const double t = static_cast<double>(tick) * dt;
    std::vector<Vec2> positions(n);
    for (std::size_t j = 0; j < n; ++j) {
      const bool fresh = j == self || (newest[j] >= 0 && seconds_since(heard[j]) <= opt.lost_timeout);
      bodies.in_world[j] = fresh && robots[j].status == RobotStatus::Running ? 1 : 0;
      bodies.discs[j] = Circle{robots[j].state.pose.position, s.robot.radius};
      bodies.velocities[j] = robots[j].velocity();
      positions[j] = robots[j].state.pose.position;
    }
    board.exchange(t, positions, bodies.in_world);
    bodies.rebuild(s);
    plan(me, self, s, world, boundary, bodies, board, t);
    advance(me, s, world, t);
    for (std::uint32_t j : bodies.running) {
      if (j != self && bodies_overlap(me.state.pose.position, robots[j].state.pose.position, s.robot.radius)) {
        me.collided = true;
      }
    }
    me.status = tick_outcome(me, s, t + dt);
    bus.write_virtual_obstacles(self, tick + 1, dt, me.proposed);
    bus.write_map_cells(self, tick + 1, dt, me.mapped);
    bus.write(state_of(me, self, tick + 1), dt);
  }
  bus.write(StatusMsg{self, me.status}, 0.0);
  // Stay until the stop, so that what we published stays available to late readers.
  const auto ended = Clock::now();
  while (!stop && seconds_since(ended) < opt.clock_timeout) {
    bus.wait(0.05);
    drain();
  }
  if (latency.count > 0) {
    std::fprintf(stderr, "agent %s: %llu virtual obstacles received, latency mean %.3f ms max %.3f ms\n",
                 s.robots[self].name.c_str(), static_cast<unsigned long long>(latency.count),
                 1e3 * latency.sum / static_cast<double>(latency.count), 1e3 * latency.max);
  }
}

Recording run_realtime_recorder(const Scenario& s, const DdsOptions& opt) {
  const std::size_t n = s.robots.size();
  const double dt = s.sim.dt;
  RecorderSide side(s, opt);
  auto& [bus, world, robots, rec] = side;
  std::vector<std::int64_t> newest(n, 0);
  std::vector<Clock::time_point> heard(n, Clock::now());
  std::vector<std::uint8_t> joined(n, 0);
  std::vector<StateMsg> states;
  std::vector<ItemsMsg<VirtualObstacle>> vos;
  std::vector<ItemsMsg<MapCell>> cells;
  auto running = [&] {
    return std::any_of(robots.begin(), robots.end(), [](const RobotAgent& a) { return a.status == RobotStatus::Running; });
  };
  bool started = false;
  const auto joining = Clock::now();
  while (running()) {
    if (!started && (std::all_of(joined.begin(), joined.end(), [](std::uint8_t j) { return j != 0; }) ||
                     seconds_since(joining) > opt.join_timeout)) {
      bus.write(ClockMsg{1, false, {}}, dt);  // the start
      started = true;
    }
    bus.wait(0.05);
    states.clear();
    vos.clear();
    cells.clear();
    bus.take(states);
    bus.take(vos);
    bus.take(cells);
    std::sort(states.begin(), states.end(), [](const StateMsg& a, const StateMsg& b) { return a.tick < b.tick; });
    for (const StateMsg& m : states) {
      RobotAgent& a = robots[m.robot];
      heard[m.robot] = Clock::now();
      joined[m.robot] = 1;
      if (a.status != RobotStatus::Running || static_cast<std::int64_t>(m.tick) <= newest[m.robot]) continue;
      newest[m.robot] = static_cast<std::int64_t>(m.tick);
      apply_state(a, m);
      a.proposed.clear();
      const double t = static_cast<double>(m.tick) * dt;
      record_tick(a, m.robot, rec.trace, s, world, t, t - dt, m.tick, 1);
    }
    for (const auto& m : vos) {
      for (const VirtualObstacle& v : m.items) {
        rec.trace.virtual_obstacles.push_back(v);
        ++rec.trace.robots[m.robot].virtual_obstacles;
      }
    }
    for (std::size_t j = 0; j < n; ++j) {
      const double timeout = joined[j] ? opt.lost_timeout : opt.join_timeout;
      if (robots[j].status != RobotStatus::Running || seconds_since(heard[j]) <= timeout) continue;
      mark_lost(rec, robots[j], static_cast<std::uint32_t>(j), bus);
    }
  }
  bus.write(ClockMsg{0, true, {}}, dt);
  return side.finish();
}

}  // namespace

void run_agent(const Scenario& scenario, std::size_t robot, const DdsOptions& options) {
  if (robot >= scenario.robots.size()) throw std::out_of_range("run_agent: no such robot");
  if (options.clock == ClockMode::Lockstep) {
    run_lockstep_agent(scenario, static_cast<std::uint32_t>(robot), options);
  } else {
    run_realtime_agent(scenario, static_cast<std::uint32_t>(robot), options);
  }
}

Recording run_recorder(const Scenario& scenario, const DdsOptions& options) {
  if (options.clock == ClockMode::Lockstep) return run_lockstep_recorder(scenario, options);
  return run_realtime_recorder(scenario, options);
}

}  // namespace forage::dds
