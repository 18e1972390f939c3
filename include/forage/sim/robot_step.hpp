#pragma once
// One robot's part of a tick, shared by Simulation (every robot in one process) and the DDS
// agent (one robot a process, the others known from the network): the same sensing, planning,
// integration and outcome rules, so that both give the same trajectories.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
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

/// A robot's neighbour list (a Verlet list) of the world's static obstacles: those within the
/// sensor range plus a skin of where it was taken. Until the robot has moved more than the skin
/// from there, every static obstacle within its range is on the list, so sensing tests only
/// those instead of querying the world's index each tick. Sensing gives the same hits with the
/// list as without it (tests/sim/neighbour_list_test.cpp checks it against brute force).
class NeighbourList {
 public:
  NeighbourList() = default;
  /// skin [m] > 0; 0 turns the list off (each call queries the world).
  explicit NeighbourList(double skin) : skin_(skin) {}
  /// The static obstacles that may lie within range of p: the list, taken again when p has
  /// left its skin or the range changed.
  std::span<const std::uint32_t> around(const World& world, Vec2 p, double range);
  /// The list as it is, when it holds every static obstacle within reach of p; none otherwise
  /// (no list taken yet, or p too far from where it was).
  std::optional<std::span<const std::uint32_t>> covering(Vec2 p, double reach) const;
  double skin() const { return skin_; }
  /// How many times the list was taken from the world.
  std::uint64_t rebuilds() const { return rebuilds_; }

 private:
  double skin_ = 0.0;
  double range_ = -1.0;  // the list's range; negative: none taken yet
  Vec2 centre_;
  std::vector<std::uint32_t> statics_;
  std::uint64_t rebuilds_ = 0;
};

/// The same for the virtual obstacles a robot knows (VirtualObstacleBoard::query): the ones
/// within range plus the skin of where it was taken, taken again when the robot has left the
/// skin; what it learnt since (the board's known_count()) is added in the order it learnt it.
/// Each tick's answer is filtered from it by the board's own test, so it is the board's
/// answer, in its order.
class VirtualObstacleList {
 public:
  VirtualObstacleList() = default;
  /// skin [m] > 0; 0 turns the list off (each call queries the board).
  explicit VirtualObstacleList(double skin) : skin_(skin) {}
  void around(const VirtualObstacleBoard& board, std::uint32_t robot, Vec2 p, double range,
              std::vector<VirtualObstacle>& out);
  std::uint64_t rebuilds() const { return rebuilds_; }

 private:
  double skin_ = 0.0;
  double range_ = -1.0;
  Vec2 centre_;
  std::uint64_t count_ = 0;  // known_count() when the list was last brought up to date
  std::vector<VirtualObstacle> list_;
  std::uint64_t rebuilds_ = 0;
};

struct RobotBodies;

/// The same for the other robots, who move too: the list holds the slots of the robots within
/// range plus the skin of where it was taken, and stays sound while this robot's displacement
/// from there plus the bodies' drift since (RobotBodies::drift: the sum over ticks of the
/// largest step any robot took) is within the skin. A robot that joins the world
/// (RobotBodies::epoch) voids every list. The list is in robot order (RobotBodies::robot_of).
class RobotNeighbourList {
 public:
  RobotNeighbourList() = default;
  explicit RobotNeighbourList(double skin) : skin_(skin) {}
  std::span<const std::uint32_t> around(const RobotBodies& bodies, Vec2 p, double range);
  std::uint64_t rebuilds() const { return rebuilds_; }

 private:
  double skin_ = 0.0;
  double range_ = -1.0;
  Vec2 centre_;
  double drift_at_ = 0.0;
  std::uint64_t epoch_ = 0;
  std::vector<std::uint32_t> robots_;
  std::uint64_t rebuilds_ = 0;
};

/// The skin of a robot's neighbour list [m]: a tenth of the sensor range, at least a body
/// diameter. It trades the list's length (the sensor's disc grows by (1 + skin/range)^2, 21%
/// at a tenth) against how often it is taken again (every skin / (max speed * dt) ticks at
/// most: 30 at the bench's 15 m range and 1 m/s in 0.05 s ticks).
double neighbour_skin(const Scenario& scenario);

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
  NeighbourList neighbours;             ///< of the world's static obstacles, for sensing
  RobotNeighbourList robot_neighbours;  ///< of the other robots, for sensing
  VirtualObstacleList known_vos;        ///< of the virtual obstacles it knows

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
///
/// The bodies are held by slot. A slot is the robot's index in the scenario unless `robots`
/// says otherwise: Simulation puts robots that start near each other in nearby slots, so that
/// what a robot reads of its neighbours lies together in memory (issue 14.1). Everything a
/// robot is told names the others by robot index (robot_of()), and lists them in robot order,
/// so the slots change no result.
struct RobotBodies {
  std::vector<Shape> discs;
  std::vector<Vec2> velocities;
  std::vector<std::uint8_t> in_world;
  std::vector<std::uint32_t> running;  ///< the slots of the robots in the world, in slot order
  GridIndex index;                     ///< of running's bodies, labelled with their slots
  /// The robot index of each slot; empty: every slot is its robot's index.
  std::vector<std::uint32_t> robots;
  std::uint32_t robot_of(std::uint32_t slot) const { return robots.empty() ? slot : robots[slot]; }
  /// The sum, over the rebuilds, of the largest distance a body in the world moved since the
  /// last one [m]: no two bodies have closed in on each other by more than twice its growth.
  double drift = 0.0;
  /// Counts the rebuilds at which a body joined the world (robot lists start again).
  std::uint64_t epoch = 0;

  explicit RobotBodies(std::size_t n = 0) : discs(n), velocities(n), in_world(n, 1) {}
  /// Re-indexes the robots with in_world set; cell [m] as Simulation uses it. Grows drift and
  /// epoch from where the bodies were at the last rebuild.
  void rebuild(const Scenario& scenario);
  /// The bodies' centres at the last rebuild, by robot (those in the world), packed for sensing.
  const std::vector<Vec2>& centres() const { return last_; }
  /// The bodies' radii at the last rebuild, by robot.
  const std::vector<double>& radii() const { return radii_; }

 private:
  std::vector<Vec2> last_;  // centres at the last rebuild
  std::vector<double> radii_;
  std::vector<std::uint8_t> last_in_world_;
  std::vector<Aabb> boxes_;  // running's boxes, kept from rebuild to rebuild with the index
};

/// What the robot of slot i at p senses at t: the world's obstacles (the static ones from its
/// neighbour list), the edges, the other robots' bodies (named by robot index).
void sense(const World& world, const std::array<Shape, 4>& boundary, const RobotBodies& bodies, std::uint32_t i,
           Vec2 p, double range, double t, NeighbourList& neighbours, RobotNeighbourList& robots,
           std::vector<SensedObstacle>& out);

/// The geometry of a lidar's scan (scenario.sensor, a lidar), ranges empty: its first ray and
/// the increment, centred on the heading, and its range limits.
LaserScan lidar_geometry(const SensorParams& sensor);

/// The lidar's scan by robot a (slot i) at t (scenario.sensor, a lidar): rays against the
/// world's obstacles, the arena's edges and the other robots' bodies, with noise and dropouts
/// drawn from a.sensor_rng. a.ranges, a.hit_points and a.hit_discs get the scan; out gets one
/// point obstacle per finite return, pointing into a.hit_discs.
LaserScan scan(RobotAgent& a, std::uint32_t i, const Scenario& scenario, const World& world, const RobotBodies& bodies,
               double t, std::vector<SensedObstacle>& out);

/// Phase 1 for the robot of slot i at t (RobotBodies::robot_of() names it to the board): sense
/// (omni, or the lidar's scan), query the board, step the planner, track the target.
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
/// record_tick in two parts. The first writes robot i's status and trace.robots[i] only, so
/// robots may be recorded in parallel; the second appends to trace.virtual_obstacles, in robot
/// order.
void record_outcome(RobotAgent& a, std::uint32_t i, Trace& trace, const Scenario& scenario, const World& world,
                    double t, double t_prev, std::uint64_t tick, std::size_t every);
void record_virtual_obstacles(RobotAgent& a, std::uint32_t i, Trace& trace, double t);

}  // namespace forage
