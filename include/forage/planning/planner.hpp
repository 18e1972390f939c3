#pragma once
// The one planner interface (OMPL-style: small, and every planner passes one conformance
// suite). A planner is called every tick with an Observation and returns where to go next.
// The tracking controller (robot/) decides how to drive there.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "forage/planning/scale.hpp"
#include "forage/sensing/observation.hpp"

namespace forage {

class MemoryMap;  // planning/memory_map.hpp

enum class PlanStatus : std::uint8_t {
  Moving,       ///< keep going towards target
  Stuck,        ///< the planner knows it is trapped and gives up
  Unreachable,  ///< the planner has shown that the goal cannot be reached
};

struct PlanStep {
  Vec2 target;                     ///< point to drive towards [m]
  double max_speed = 1e9;          ///< forward speed cap for the controller [m/s]
  /// Wheel speeds to command instead of tracking target: left (x), right (y) [m/s]. The
  /// robot's acceleration and speed limits still apply. For planners that drive the wheels
  /// themselves (a Python planner may return wheel speeds); the built-ins leave it empty.
  std::optional<Vec2> wheel_speeds;
  PlanStatus status = PlanStatus::Moving;
  std::string_view mode = "move";  ///< what the planner is doing, a static string (CSV column)
  bool local_minimum = false;      ///< a local minimum was detected at this step (counted per robot)
  std::vector<VirtualObstacle> proposed;  ///< new virtual obstacles, for the swarm board
  std::vector<MapCell> mapped;            ///< newly learnt map cells to share, for the swarm board
};

/// Everything a planner is built from besides its parameters.
struct PlannerContext {
  std::uint32_t robot_index = 0;
  Scale scale;                    ///< the robot, its sensor and the tick, which defaults derive from
  std::uint64_t seed = 1;         ///< already mixed with the robot index
  Aabb bounds{{-1e3, -1e3}, {1e3, 1e3}};  ///< the arena, which robots may not leave [m]
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual std::string_view name() const = 0;
  virtual PlanStep step(const Observation& obs) = 0;
  /// The planner's map of what it has sensed, for a run to record what the robot believed
  /// (forage plot --memory); none for a planner without one.
  virtual const MemoryMap* memory() const { return nullptr; }
  /// The bytes the planner holds beyond its own object (maps, fields), for the benchmarks.
  virtual std::size_t memory_bytes() const { return 0; }
  /// Called once, when the robot's run has ended (reached, stuck, collided, ...): step() is not
  /// called again. A planner may free what only planning needs; memory() must still answer.
  /// In a swarm that runs on, a robot that has arrived should not hold its fields to the end.
  virtual void finished() {}
};

}  // namespace forage
