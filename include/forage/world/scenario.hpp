#pragma once
// A scenario as plain data. It knows nothing of YAML: io/scenario_loader reads one from a file,
// and code may build one directly. validate() checks every semantic rule and throws InputError
// naming the key path of the first bad value.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "forage/geometry/shapes.hpp"
#include "forage/robot/robot_params.hpp"
#include "forage/world/world.hpp"

namespace forage {

/// What the robots sense. Omni is the thesis's model: the exact shape of every obstacle within
/// range, all round, through walls. Lidar is a 2-D laser scanner: rays over a field of view
/// centred on the heading, each returning the first thing it meets, with noise and dropouts
/// (sensing/observation.hpp, LaserScan); no planner then sees a shape.
enum class SensorModel : std::uint8_t { Omni, Lidar };

/// Most rays a lidar may cast per scan: ten times a 0.25-degree scanner all round; bounds the
/// work and memory of a scan.
inline constexpr int kMaxLidarRays = 16384;

struct SensorParams {
  SensorModel model = SensorModel::Omni;  ///< omni (the thesis's) or lidar
  double range = 15.0;  ///< omni: obstacles whose surface is within this distance are seen; lidar: longest return [m], > 0
  double fov = 4.71238898038469;  ///< lidar: field of view centred on the heading [rad], (0, 2 pi]; 3 pi / 2 (270 degrees, BARN's laser)
  int rays = 720;                 ///< lidar: rays over the field of view, 1..kMaxLidarRays; more resolve narrower gaps far off, cost linearly
  double range_min = 0.0;         ///< lidar: a return nearer than this is reported as too close (-inf) [m], [0, range)
  double noise = 0.0;             ///< lidar: standard deviation of the Gaussian range noise [m], [0, range / 10]
  double dropout = 0.0;           ///< lidar: the chance that a ray returns nothing, [0, 0.9]
};

/// "omni" or "lidar".
std::string_view to_string(SensorModel model);

struct SwarmParams {
  bool share = true;                  ///< publish virtual obstacles to the other robots
  std::optional<double> comm_range;   ///< [m], > 0; none = unlimited
  double latency = 0.0;               ///< delay before others receive a shared item [s], >= 0
};

struct SimParams {
  double dt = 0.05;             ///< fixed time step [s], > 0
  double max_time = 600.0;      ///< a robot still running then ends with timeout [s], > 0
  /// Reaching within this distance of the goal ends a run [m], > 0; none = 4·robot.radius, two
  /// body diameters (BARN's 1 m for its 0.25 m disc; the thesis's 2 m for its 0.5 m robot).
  std::optional<double> goal_tolerance;
  std::uint64_t seed = 1;       ///< root of every random generator of the run
};

/// A planner by name with its parameters by key, as given (numbers; booleans as 0/1).
/// Each planner's own *Params struct reads and validates them (planning/registry.hpp).
struct PlannerConfig {
  std::string name = "swbfo";  // the default planner
  std::vector<std::pair<std::string, double>> params;
};

struct RobotSpec {
  std::string name;
  Vec2 start;
  std::optional<double> yaw;   ///< [rad]; none = facing the goal
  std::optional<Vec2> goal;    ///< none = the scenario's goal
};

struct Scenario {
  std::string name;
  std::string description;
  Aabb bounds;
  std::optional<Vec2> goal;
  std::vector<Obstacle> obstacles;
  std::vector<RobotSpec> robots;
  RobotParams robot;
  SensorParams sensor;
  PlannerConfig planner;
  SwarmParams swarm;
  SimParams sim;

  /// The goal of robot i: its own, else the scenario's. Requires a validated scenario.
  Vec2 goal_of(std::size_t i) const;
  /// sim.goal_tolerance, or its default for the robot [m].
  double goal_tolerance() const;
  /// The start yaw of robot i: its own, else facing its goal.
  double yaw_of(std::size_t i) const;
};

/// Largest coordinate magnitude accepted [m]; beyond it double precision at our tolerances
/// (1e-9 m) is no longer assured.
inline constexpr double kMaxCoordinate = 1.0e6;
/// Most robots, obstacles, and points of one wall or polygon a scenario may hold: far above
/// any scenario we run (the benchmarks use 10^4 robots, 10^5 obstacles), low enough that
/// loading and validating stay in seconds and memory in hundreds of MB.
inline constexpr std::size_t kMaxRobots = 100'000;
inline constexpr std::size_t kMaxObstacles = 200'000;
inline constexpr std::size_t kMaxShapePoints = 10'000;
/// Most ticks a run may last (sim.max_time / sim.dt): bounds a run's work and its trace.
inline constexpr double kMaxTicks = 1.0e6;
/// Longest drive of one step, robot.max_wheel_speed · sim.dt, in robot radii: bounds the points
/// of the swept collision test (two per radius).
inline constexpr double kMaxStepRadii = 100.0;

/// Throws InputError for the first rule broken: bounds, positive sizes, point counts,
/// robot names and goals, starts and goals inside the bounds, starts clear of obstacles.
/// The planner's name and parameters are planning's to check: validate() (validation/
/// validate.hpp) checks both.
void validate_world(const Scenario& scenario);

/// The world of a scenario (its bounds and obstacles).
World make_world(const Scenario& scenario);

}  // namespace forage
