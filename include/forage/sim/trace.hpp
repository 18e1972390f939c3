#pragma once
// What a run leaves behind: every robot's samples and outcome, and the virtual obstacles.
// Writers (io/) and metrics (metrics/) read it; nothing in it refers back to the simulation.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "forage/sensing/observation.hpp"

namespace forage {

/// Lost: a robot of a distributed run whose agent fell silent (dds/agent.hpp); never in-process.
enum class RobotStatus : std::uint8_t { Running, Reached, Stuck, Collided, Timeout, Unreachable, Lost };

std::string_view to_string(RobotStatus status);

/// Every status, in the order a count of robots by status is reported: collisions first.
inline constexpr std::array<RobotStatus, 7> kStatusReportOrder = {
    RobotStatus::Collided, RobotStatus::Reached, RobotStatus::Unreachable, RobotStatus::Stuck,
    RobotStatus::Timeout,  RobotStatus::Lost,    RobotStatus::Running};
/// A run of more robots than this is reported as a swarm: the line a finished run prints counts
/// them by status, and the time plots show their spread, not each robot.
inline constexpr std::size_t kSwarmReportRobots = 20;

struct Sample {
  double t = 0.0;           ///< [s]
  Pose pose;
  double v_left = 0.0;      ///< [m/s]
  double v_right = 0.0;     ///< [m/s]
  std::string_view mode;    ///< planner mode during the tick that led here (static string)
};

/// A lidar scan as a run keeps it: when and from which pose it was cast, and its ranges as
/// LaserScan has them (+inf: no return, -inf: nearer than range_min); ray k points at the pose's
/// yaw plus angle_min + k angle_increment of the scenario's sensor (lidar_geometry()).
struct ScanRecord {
  double t = 0.0;             ///< [s]
  Pose pose;
  std::vector<float> ranges;  ///< [m]
};

/// One cell of a robot's memory map as the run ended: its index in the map's grid (cell (0, 0)
/// has its lower-left corner at the arena's), its MapFlag bits, and the lidar's log-odds that
/// it is occupied (0 with omni).
struct MemoryCell {
  std::int32_t ix = 0;
  std::int32_t iy = 0;
  std::uint8_t flags = 0;
  float log_odds = 0.0f;
};

/// What a robot with a memory (swbfo's map) believed when its run ended: every cell with a flag,
/// sorted by (iy, ix).
struct RobotMemory {
  std::string robot;
  Vec2 origin;              ///< the grid's lower-left corner: the arena's [m]
  double resolution = 0.0;  ///< cell side [m]
  std::vector<MemoryCell> cells;
};

struct RobotTrace {
  std::string name;
  Vec2 goal;
  RobotStatus status = RobotStatus::Running;
  double end_time = 0.0;         ///< when the status was decided [s]
  std::uint32_t local_minima = 0;
  std::uint32_t virtual_obstacles = 0;
  std::uint64_t steps = 0;       ///< ticks the robot moved
  double path_length = 0.0;      ///< over every tick, whether recorded or not [m]
  /// Smallest clearance between the body and a true obstacle over every tick, looking no
  /// further than the sensor range (so at most range - radius) [m]; negative means overlap.
  double min_clearance = 0.0;
  std::vector<Sample> samples;   ///< the start, then one per recorded tick, and the last tick
  Sample last_sample;            ///< the latest tick's, recorded or not
  /// Lidar only, when SimOptions::scan_every asks: a scan every scan_every ticks, and the last
  /// one the robot cast.
  std::vector<ScanRecord> scans;
};

struct Trace {
  double dt = 0.0;
  std::vector<RobotTrace> robots;
  std::vector<VirtualObstacle> virtual_obstacles;  ///< in creation order
};

}  // namespace forage
