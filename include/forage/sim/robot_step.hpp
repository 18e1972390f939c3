#pragma once
// One robot's part of a tick, shared by Simulation (every robot in one process) and the DDS
// agent (one robot a process, the others known from the network): the same sensing, planning,
// integration and outcome rules, so that both give the same trajectories.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "forage/planning/planner.hpp"
#include "forage/planning/rng.hpp"
#include "forage/robot/diff_drive.hpp"
#include "forage/sim/trace.hpp"
#include "forage/swarm/board.hpp"
#include "forage/world/scenario.hpp"
#include "forage/world/spatial_index.hpp"
#include "forage/world/world.hpp"

namespace forage {

/// A robot during a run: its state, its planner, and what the current tick decided.
struct RobotAgent {
  DiffDriveState state;
  std::unique_ptr<LocalPlanner> planner;  ///< none where only the robot's outcome is followed
  Vec2 goal;
  RobotStatus status = RobotStatus::Running;
  // Phase-1 results, consumed in phase 2.
  WheelCommand command;
  PlanStatus plan_status = PlanStatus::Moving;
  std::string_view mode = "start";
  std::vector<VirtualObstacle> proposed;
  std::vector<MapCell> mapped;
  bool local_minimum = false;
  double clearance_at_t = 0.0;  ///< to true obstacles, within the sensor range, less the radius [m]
  // The lidar's generator (noise and dropouts) and its last scan, what the planner was given:
  // the ranges, the world-frame point of each finite return, and a point disc at each.
  Rng sensor_rng;
  std::vector<double> ranges;
  std::vector<Vec2> hit_points;
  std::vector<Shape> hit_discs;
  Pose scan_pose;  ///< where the last scan was cast from
  // Phase-2 results.
  bool moved = false;
  bool collided = false;

  Vec2 velocity() const { return from_angle(state.pose.yaw) * state.linear_speed(); }
};

/// Robot i of a validated scenario at its start, with its planner seeded from (sim.seed, i), or
/// without one where only its outcome is followed.
RobotAgent make_robot_agent(const Scenario& scenario, std::size_t i, bool with_planner = true);

/// Robot i's trace before the first tick: its name, goal, start sample and clearance there.
RobotTrace start_trace(const Scenario& scenario, const World& world, const RobotAgent& a, std::size_t i);

/// The arena's edges as 1 m deep slabs just outside the bounds (-y, +x, +y, -x), sensed as walls.
std::array<Shape, 4> boundary_slabs(const Aabb& bounds);

/// The robots a sensor may see at t: every robot's body and velocity, and an index over those
/// still in the world. Docked and ended robots have left the world.
struct RobotBodies {
  std::vector<Shape> discs;
  std::vector<Vec2> velocities;
  std::vector<std::uint8_t> in_world;
  std::vector<std::uint32_t> running;  ///< the robots in the world, item k of index
  GridIndex index;

  explicit RobotBodies(std::size_t n = 0) : discs(n), velocities(n), in_world(n, 1) {}
  /// Re-indexes the robots with in_world set; cell [m] as Simulation uses it.
  void rebuild(const Scenario& scenario);
};

/// What robot i at p senses at t: the world's obstacles, the edges, the other robots' bodies.
void sense(const World& world, const std::array<Shape, 4>& boundary, const RobotBodies& bodies, std::uint32_t i,
           Vec2 p, double range, double t, std::vector<SensedObstacle>& out);

/// The geometry of a lidar's scan (scenario.sensor, a lidar), ranges empty: its first ray and
/// the increment, centred on the heading, and its range limits.
LaserScan lidar_geometry(const SensorParams& sensor);

/// The lidar's scan by robot a (index i) at t (scenario.sensor, a lidar): rays against the
/// world's obstacles, the arena's edges and the other robots' bodies, with noise and dropouts
/// drawn from a.sensor_rng. a.ranges, a.hit_points and a.hit_discs get the scan; out gets one
/// point obstacle per finite return, pointing into a.hit_discs.
LaserScan scan(RobotAgent& a, std::uint32_t i, const Scenario& scenario, const World& world, const RobotBodies& bodies,
               double t, std::vector<SensedObstacle>& out);

/// Phase 1 for robot i at t: sense (omni, or the lidar's scan), query the board, step the planner, track the target.
void plan(RobotAgent& a, std::uint32_t i, const Scenario& scenario, const World& world,
          const std::array<Shape, 4>& boundary, const RobotBodies& bodies, const VirtualObstacleBoard& board, double t);

/// Phase 2 for one robot: integrates from t to t + dt and tests the swept body against the world.
void advance(RobotAgent& a, const Scenario& scenario, const World& world, double t);

/// Two bodies of radius r at a and b overlap: the pair has collided.
inline bool bodies_overlap(Vec2 a, Vec2 b, double r) { return distance2(a, b) < 4.0 * r * r; }

/// The status after a tick that ended at t: stuck or unreachable for a robot its planner
/// stopped, else collided, reached, timeout, or still running.
RobotStatus tick_outcome(const RobotAgent& a, const Scenario& scenario, double t);

/// Phase 2 bookkeeping of robot i after the tick `tick` from t_prev to t: its status, its trace
/// (a sample every `every` ticks, the last always) and its proposed virtual obstacles, stamped
/// with i and t and added to trace.virtual_obstacles.
void record_tick(RobotAgent& a, std::uint32_t i, Trace& trace, const Scenario& scenario, const World& world, double t,
                 double t_prev, std::uint64_t tick, std::size_t every);

}  // namespace forage
