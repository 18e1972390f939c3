#pragma once
// The only loop in the library. A fixed step of sim.dt; each tick has two phases (RVO2's doStep):
//   1. every running robot senses the world at t, its planner steps, and the tracking
//      controller turns the target into a wheel command; nothing is written yet;
//   2. every robot is integrated to t + dt, obstacles move, outcomes are decided
//      (collided, reached, stuck, timeout), and proposed virtual obstacles are merged in
//      robot order.
// Phase 1 reads only state from time t, so results never depend on robot order.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "forage/sim/executor.hpp"
#include "forage/sim/robot_step.hpp"
#include "forage/sim/trace.hpp"
#include "forage/swarm/board.hpp"
#include "forage/world/scenario.hpp"
#include "forage/world/world.hpp"

namespace forage {

struct SimOptions {
  /// Runs the per-robot work; none = serially on the calling thread. Not owned.
  Executor* executor = nullptr;
  /// Keep one sample every this many ticks (the start and every robot's last sample are always
  /// kept); 0 keeps only those two; none, the default, default_record_every(scenario): every
  /// tick unless the swarm's trace would pass kDefaultMaxSamples. So memory is bounded for any
  /// swarm size. path_length, min_clearance and steps are counted over every tick whatever this is.
  std::optional<std::size_t> record_every;
  /// Under the lidar, keep the robots' scan every this many ticks, and each robot's last
  /// (RobotTrace::scans); 0, the default, keeps none. A 720-ray scan is 2.9 KB in memory.
  std::size_t scan_every = 0;
};

/// The samples default_record_every() keeps a run's trace within: 4 million, 256 MB of samples
/// (64 bytes each) and a trajectory.csv of about 250 MB.
inline constexpr std::size_t kDefaultMaxSamples = 4000000;

/// The least SimOptions::record_every that keeps the scenario's trace within max_samples,
/// counting every robot running until sim.max_time: 1, every tick, for all but a large swarm
/// (the largest shipped scenario, warehouse-fleet, would keep 240,000), more for one (10,000
/// robots for 1,930 s: every 97th tick), and 0, the start and end alone, when even those fill
/// the budget. What a Simulation records unless SimOptions::record_every says otherwise.
std::size_t default_record_every(const Scenario& scenario, std::size_t max_samples = kDefaultMaxSamples);

class Simulation {
 public:
  /// scenario must be validated (validate()); the simulation keeps a copy. board: where the
  /// virtual obstacles are shared; none = a LocalBoard with the scenario's swarm parameters.
  explicit Simulation(Scenario scenario, std::unique_ptr<VirtualObstacleBoard> board = nullptr,
                      SimOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one tick. Returns false once every robot has ended.
  bool step();
  /// Steps until every robot has ended, and returns the trace.
  const Trace& run();

  double time() const { return t_; }
  bool done() const;
  const Trace& trace() const { return trace_; }
  const World& world() const { return world_; }
  const Scenario& scenario() const { return scenario_; }
  /// The ticks between two recorded samples (SimOptions::record_every, or its default).
  std::size_t record_every() const { return record_every_; }
  /// What each robot whose planner has a memory map believes now, in robot order (none for
  /// planners without one): at the end of a run, what it believed then.
  std::vector<RobotMemory> memories() const;
  /// The bytes every robot's planner holds (LocalPlanner::memory_bytes), summed.
  std::size_t planner_memory_bytes() const;

 private:
  void rebuild_robot_index();

  Scenario scenario_;
  World world_;
  std::unique_ptr<VirtualObstacleBoard> board_;
  std::vector<RobotAgent> agents_;  // by slot (RobotBodies::robots)
  std::vector<std::uint32_t> slot_of_;  // by robot
  SimOptions options_;
  std::size_t record_every_ = 1;  // options_.record_every, resolved
  RobotBodies bodies_;  // each robot's body at t, what the others sense; bodies_.running: the running robots
  std::array<Shape, 4> boundary_;   // 1 m deep slabs just outside the bounds, sensed as walls
  Trace trace_;
  // Phase 2's exchange, by robot, kept from tick to tick: positions, in-world flags, and whether
  // the robot has virtual obstacles or map cells to publish.
  std::vector<Vec2> exchange_positions_;
  std::vector<std::uint8_t> exchange_in_world_;
  std::vector<std::uint8_t> has_news_;
  double t_ = 0.0;
  std::uint64_t tick_ = 0;
};

}  // namespace forage
