#pragma once
// A range scan of what the sensor sees, with every obstacle grown by an inflation (the
// configuration space of a disc robot, with a margin): the rays' free lengths and what each
// hit. TangentBug reads its local tangent graph off it, and Bug2 follows boundaries with it.

#include <cstdint>
#include <span>
#include <vector>

#include "forage/geometry/vec2.hpp"
#include "forage/planning/scale.hpp"
#include "forage/sensing/observation.hpp"

namespace forage {

/// The capsules of a sensed obstacle grown by `inflation` [m]: a circle is one, a wall one per
/// segment, a polygon one per edge (its interior is not needed: a ray from outside enters
/// through an edge).
void obstacle_capsules(const SensedObstacle& o, double inflation, std::vector<Capsule>& out);

/// Whether a sensed obstacle is one of the tangent graph's: every true obstacle and edge of the
/// bounds, and the robots whose index is below robots_below (those this robot gives way to).
bool in_graph(const SensedObstacle& o, std::uint32_t robots_below);

/// The range scan of the graph's obstacles grown by inflation: rays counter-clockwise from
/// first_angle, each cut at range.
struct RangeScan {
  Vec2 origin;                 ///< [m]
  double first_angle = 0.0;    ///< direction of ray 0 [rad]
  double range = 0.0;          ///< [m]
  double inflation = 0.0;      ///< [m]
  std::vector<double> rho;     ///< free length of each ray [m]; == range: nothing in range
  std::vector<int> hit;        ///< index in the observation's obstacles of what each ray hit; -1: none

  int size() const { return static_cast<int>(rho.size()); }
  double angle(int i) const;
  Vec2 direction(int i) const;
  Vec2 point(int i) const { return origin + direction(i) * rho[static_cast<std::size_t>(i)]; }
  bool blocked(int i) const { return hit[static_cast<std::size_t>(i)] >= 0; }
};

/// A speed cap from the way ahead: the free length of the ray nearest the heading `yaw`, over
/// two body diameters, times top speed, at least 15% of it. The robot must be able to turn
/// before it reaches the grown obstacle [m/s].
double ahead_speed(const RangeScan& scan, double yaw, const Scale& scale);

/// The clearance of the body at q to the other robots that are not obstacles of the scan (those
/// with an index of robots_below or more: the ones this robot gives way to) [m].
double robot_clearance(const Observation& obs, Vec2 q, std::uint32_t robots_below);

RangeScan range_scan(Vec2 origin, std::span<const SensedObstacle> obstacles, double inflation, int rays,
                     double range, double first_angle, std::uint32_t robots_below = 0);

}  // namespace forage
