#pragma once
// What a planner gets each tick, and nothing more: its own pose, goal and time, the obstacles
// its sensor saw (other robots among them, as moving discs), and a read-only view of the
// virtual obstacles it has been told about. It never gets the World.

#include <cstdint>
#include <span>

#include "forage/geometry/pose.hpp"
#include "forage/geometry/shapes.hpp"

namespace forage {

/// What was sensed: a true obstacle, another robot (a moving disc), or the edge of the bounds
/// (the arena's wall: robots may not leave the bounds).
enum class SensedKind : std::uint8_t { Obstacle, Robot, Boundary };

/// One perceived obstacle. shape points at storage owned by the simulation and is valid for
/// the duration of the planning call; the obstacle's surface at the observation time is
/// shape translated by offset.
struct SensedObstacle {
  SensedKind kind = SensedKind::Obstacle;
  std::uint32_t id = 0;          ///< obstacle index, robot index, or edge (0-3: -y, +x, +y, -x)
  const Shape* shape = nullptr;
  Vec2 offset;                   ///< [m]
  Vec2 velocity;                 ///< [m/s]
  SurfacePoint surface;          ///< closest surface point to the robot's centre, signed distance
};

/// Another robot, or an obstacle with a velocity: something that may be elsewhere next tick.
inline bool is_moving(const SensedObstacle& o) {
  return o.kind == SensedKind::Robot || o.velocity.x != 0.0 || o.velocity.y != 0.0;
}

/// Signed distance from p to the sensed obstacle's surface at the observation time.
inline double surface_distance(const SensedObstacle& o, Vec2 p) {
  return signed_distance(*o.shape, p - o.offset);
}
/// False only when no point within reach of the robot's centre can be nearer than d to the
/// sensed obstacle's surface (at the observation time): a signed distance changes no faster
/// than the point moves, so such points are at least surface.distance - reach away (a micrometre
/// more covers rounding). What may come within d is what needs an exact test; a NaN is tested.
inline bool may_come_within(const SensedObstacle& o, double reach, double d) {
  return !(o.surface.distance - reach - 1e-6 >= d);
}
/// The least signed distance from the segment [a, b] to the sensed obstacle's surface at the
/// observation time: what a body driven straight from a to b keeps from it.
inline double swept_surface_distance(const SensedObstacle& o, Vec2 a, Vec2 b) {
  return swept_distance(*o.shape, a - o.offset, b - o.offset);
}
inline SurfacePoint surface_point(const SensedObstacle& o, Vec2 p) {
  SurfacePoint s = closest_point(*o.shape, p - o.offset);
  s.point += o.offset;
  return s;
}

/// A circle that repels like a sensed obstacle but exists only in the swarm's memory
/// (SWBFO's virtual obstacles).
struct VirtualObstacle {
  Vec2 center;             ///< [m]
  double radius = 0.0;     ///< [m]
  std::uint32_t robot = 0; ///< index of the robot that created it
  double t = 0.0;          ///< creation time [s]
};

/// One cell of a robot's memory map (planning/memory_map.hpp), as the swarm shares it: the
/// cell's indices on the arena's grid, what the robot learnt of it (MapFlag bits), who learnt it
/// and when.
class MapLayer;

struct MapCell {
  std::int32_t ix = 0;
  std::int32_t iy = 0;
  std::uint8_t flags = 0;
  std::uint32_t robot = 0;  ///< index of the robot that learnt it
  double t = 0.0;           ///< [s]
};

/// A laser scan, as ROS's sensor_msgs/LaserScan: ray i points at the heading plus angle_min + i
/// angle_increment; ranges[i] is its return [m], +inf for none (nothing within range_max, or
/// a dropout) and -inf for a return nearer than range_min (REP 117).
struct LaserScan {
  double angle_min = 0.0;        ///< first ray, from the heading [rad]
  double angle_increment = 0.0;  ///< between rays [rad]
  double range_min = 0.0;        ///< [m]
  double range_max = 0.0;        ///< [m]
  /// The range noise's standard deviation the sensor is rated for [m]: a datasheet's figure, not
  /// in sensor_msgs, for planners that must stay sound under noise.
  double noise = 0.0;
  std::span<const double> ranges;

  double angle(std::size_t i) const { return angle_min + angle_increment * static_cast<double>(i); }
};

struct Observation {
  double t = 0.0;                 ///< [s]
  Pose pose;
  Vec2 velocity;                  ///< robot's own velocity [m/s]
  Vec2 wheel_speeds;              ///< odometry: left (x) and right (y) wheel speeds [m/s]
  Vec2 goal;                      ///< [m]
  double robot_radius = 0.5;      ///< own body radius [m]
  double sensor_range = 15.0;     ///< [m]
  /// Omni: every obstacle within the sensor range, its true shape. Lidar: one point obstacle (a
  /// circle of radius 0) per finite return, in ray order, at its hit point, of the kind of what
  /// the ray met and with its velocity, as a tracker on the scan would tell; its id is the ray's
  /// index (another robot's index for a robot); never a true shape.
  std::span<const SensedObstacle> obstacles;
  /// Lidar only (empty with omni): the scan, and the world-frame point of each finite return in
  /// ray order.
  LaserScan scan;
  std::span<const Vec2> hit_points;
  /// The virtual obstacles this robot knows of whose rim lies within the sensor range: its own,
  /// and, shared, those of the robots whose goal is its own (docs/scenario_format.md, swarm).
  std::span<const VirtualObstacle> virtual_obstacles;
  /// Every map cell the swarm has shared with this robot, in the order it learnt them (its own
  /// among them). The list only grows, so a planner may remember how far it has read.
  std::span<const MapCell> shared_map;

  /// Whether the sensor is a lidar: the obstacles are then the scan's points.
  bool lidar() const { return !scan.ranges.empty(); }
  /// When every robot knows everything the swarm maps: the swarm's map as one layer
  /// (sensing/map_layer.hpp), its own cells among them, up to the last tick; shared_map is then
  /// empty. Read it beside the robot's own map instead of copying it.
  const MapLayer* swarm_map = nullptr;
};

}  // namespace forage
