#pragma once
// Free functions over a trace: what a run achieved, per robot.

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"
#include "forage/world/world.hpp"

namespace forage {

/// Sum of the distances between consecutive samples [m].
double path_length(std::span<const Sample> samples);

struct RobotSummary {
  std::string name;
  RobotStatus status = RobotStatus::Running;
  double time = 0.0;          ///< when the run of this robot ended [s]
  double path_length = 0.0;   ///< [m]
  double min_clearance = 0.0; ///< [m]
  std::uint32_t local_minima = 0;
  std::uint32_t virtual_obstacles = 0;
};

struct RunSummary {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 0;
  double dt = 0.0;
  std::vector<RobotSummary> robots;
  std::vector<VirtualObstacle> virtual_obstacles;
  double cpu_seconds = 0.0;
  /// A run over DDS (dds/swarm.hpp): the received samples the recorder dropped, by reason;
  /// none for an in-process run.
  std::optional<std::map<std::string, std::uint64_t>> dds_dropped;
};

/// The summary of a run: per robot its outcome and the measures the trace counted over every tick.
RunSummary summarize(const Scenario& scenario, const Trace& trace, double cpu_seconds);

}  // namespace forage

namespace forage {

/// One breach of physical validity found in a trace.
struct Violation {
  std::string robot;
  double t = 0.0;
  std::string what;
};

/// Checks that every robot's trajectory is physically possible for the scenario's robot:
/// every sample inside the bounds and clear of every true obstacle at its time, no step longer
/// than max_wheel_speed*dt, no sideways slip (each step's chord along the mid-step heading, as
/// an arc of the kinematic model gives), and turn rate within 2*max_wheel_speed/wheel_base.
/// A trace kept every n ticks (SimOptions::record_every) is held to n times those limits between
/// its samples, and to no slip only where they are one tick apart.
/// tolerance [m] absorbs rounding (1e-9 for an in-memory trace; about 1e-5 for one read back
/// from the CSV's 6 decimals). Returns at most max_violations findings, in time order per robot.
std::vector<Violation> check_physical_validity(const Scenario& scenario, const World& world, const Trace& trace,
                                               double tolerance = 1e-9, std::size_t max_violations = 20);

}  // namespace forage
