#include "forage/world/scenario.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <variant>

#include "forage/error.hpp"
#include "forage/world/spatial_index.hpp"

namespace forage {

namespace {

// Shortest text that reads back as v: "-1", "0.5", "1e+06". Messages quote values this way so
// the number a user sees is the number we compared.
std::string num(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

// A computed value (a distance) to 6 significant digits: "0.6", not "0.6000000000000001".
std::string approx(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, result.ptr);
}

std::string point_text(Vec2 p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

std::string bounds_text(const Aabb& b) {
  return "[" + num(b.min.x) + ", " + num(b.min.y) + ", " + num(b.max.x) + ", " + num(b.max.y) + "]";
}

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw InputError(field, "must be a finite number, got " + num(v));
}

void require_positive(double v, const std::string& field) {
  require_finite(v, field);
  if (!(v > 0.0)) throw InputError(field, "must be > 0, got " + num(v));
}

void require_non_negative(double v, const std::string& field) {
  require_finite(v, field);
  if (!(v >= 0.0)) throw InputError(field, "must be >= 0, got " + num(v));
}

/// A length that enters geometry: positive and small enough for our tolerances.
void require_size(double v, const std::string& field) {
  require_positive(v, field);
  if (v > kMaxCoordinate) {
    throw InputError(field,
                     "too large to compute with: must be <= " + num(kMaxCoordinate) + ", got " + num(v));
  }
}

void require_coordinate(Vec2 p, const std::string& field) {
  if (!is_finite(p)) throw InputError(field, "must be finite numbers, got " + point_text(p));
  if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate) {
    throw InputError(field, "too large to compute with: every |coordinate| must be <= " +
                                num(kMaxCoordinate) + ", got " + point_text(p));
  }
}

void require_inside(Vec2 p, const Aabb& bounds, const std::string& field) {
  require_finite(p.x, field);
  require_finite(p.y, field);
  if (!contains(bounds, p)) {
    throw InputError(field, "outside the bounds " + bounds_text(bounds) + ", got " + point_text(p));
  }
}

void validate_bounds(const Aabb& b) {
  const double values[] = {b.min.x, b.min.y, b.max.x, b.max.y};
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError("bounds", "must be finite numbers, got " + bounds_text(b));
  }
  if (!(b.min.x < b.max.x)) {
    throw InputError("bounds", "xmin must be < xmax, got xmin " + num(b.min.x) + ", xmax " + num(b.max.x));
  }
  if (!(b.min.y < b.max.y)) {
    throw InputError("bounds", "ymin must be < ymax, got ymin " + num(b.min.y) + ", ymax " + num(b.max.y));
  }
  for (double v : values) {
    if (std::abs(v) > kMaxCoordinate) {
      throw InputError("bounds", "too large to compute with: every |coordinate| must be <= " +
                                     num(kMaxCoordinate) + ", got " + bounds_text(b));
    }
  }
}

// Orientation of c relative to the directed line a -> b: > 0 left, < 0 right, 0 on it.
double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Whether closed segments [a, b] and [c, d] share a point (Ericson 5.1.9, with the collinear
// cases spelled out).
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orient(a, b, c);
  const double o2 = orient(a, b, d);
  const double o3 = orient(c, d, a);
  const double o4 = orient(c, d, b);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) &&
      ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))) {
    return true;
  }
  return (o1 == 0.0 && on_segment(a, b, c)) || (o2 == 0.0 && on_segment(a, b, d)) ||
         (o3 == 0.0 && on_segment(c, d, a)) || (o4 == 0.0 && on_segment(c, d, b));
}

void validate_polygon(const Polygon& poly, const std::string& field) {
  const std::vector<Vec2>& pts = poly.points;
  const std::size_t n = pts.size();
  if (n < 3) throw InputError(field, "a polygon needs at least 3 points, got " + std::to_string(n));
  if (n > kMaxShapePoints) {
    throw InputError(field, "too many points: at most " + std::to_string(kMaxShapePoints) + ", got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) require_coordinate(pts[i], field + "[" + std::to_string(i) + "]");
  if (pts.front() == pts.back()) {
    throw InputError(field,
                     "the last point repeats the first: a polygon closes by itself, drop the last point");
  }
  // Shoelace area against the box size, so a sliver of collinear points with rounding noise
  // still counts as degenerate.
  double twice_area = 0.0;
  Vec2 lo = pts[0];
  Vec2 hi = pts[0];
  for (std::size_t i = 0; i < n; ++i) {
    twice_area += cross(pts[i], pts[(i + 1) % n]);
    lo = {std::min(lo.x, pts[i].x), std::min(lo.y, pts[i].y)};
    hi = {std::max(hi.x, pts[i].x), std::max(hi.y, pts[i].y)};
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  if (std::abs(twice_area) <= 1e-12 * extent * extent) {
    throw InputError(field, "polygon is degenerate: its points enclose zero area");
  }
  // Signed distance relies on a simple polygon; edges that are not neighbours must not meet.
  // Candidate pairs come from a grid of the edges' boxes (cells about an edge long), in the
  // order of the pairs (i, j), so the first pair reported is the one a test of all pairs finds.
  std::vector<Aabb> boxes(n);
  double length_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = pts[i], b = pts[(i + 1) % n];
    boxes[i] = {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    length_sum += std::max(b.x - a.x, a.x - b.x) + std::max(b.y - a.y, a.y - b.y);
  }
  const GridIndex edges(boxes, std::max(length_sum / static_cast<double>(n), 1e-9 * std::max(extent, 1e-300)));
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < n; ++i) {
    edges.query(boxes[i], near);
    for (const std::uint32_t jj : near) {
      const std::size_t j = jj;
      if (j < i + 2) continue;
      if (i == 0 && j == n - 1) continue;  // neighbours across the closing edge
      if (segments_meet(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n])) {
        throw InputError(field, "polygon is not simple: edge " + std::to_string(i) + "-" +
                                    std::to_string((i + 1) % n) + " meets edge " + std::to_string(j) + "-" +
                                    std::to_string((j + 1) % n));
      }
    }
  }
}

void validate_obstacle(const Obstacle& obstacle, const std::string& path) {
  std::visit(
      [&path, &obstacle](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Circle>) {
          require_coordinate(s.center, path + ".center");
          require_size(s.radius, path + ".radius");
        } else if constexpr (std::is_same_v<T, Wall>) {
          const std::string field = path + ".points";
          if (s.points.size() < 2) {
            throw InputError(field, "a wall needs at least 2 points, got " + std::to_string(s.points.size()));
          }
          if (s.points.size() > kMaxShapePoints) {
            throw InputError(field, "too many points: at most " + std::to_string(kMaxShapePoints) + ", got " +
                                        std::to_string(s.points.size()));
          }
          for (std::size_t i = 0; i < s.points.size(); ++i) {
            require_coordinate(s.points[i], field + "[" + std::to_string(i) + "]");
          }
          require_size(s.thickness, path + ".thickness");
        } else if constexpr (std::is_same_v<T, Grid>) {
          if (!s.data) throw InputError(path, "a grid needs its cells");
          require_size(s.data->resolution, path + ".resolution");
          require_coordinate(s.origin, path + ".origin");
          require_coordinate(s.origin + s.extent(), path + ".origin");
          if (obstacle.is_moving()) {
            throw InputError(path + ".velocity", "a grid never moves: velocity must be [0, 0]");
          }
        } else {
          validate_polygon(s, path + ".points");
        }
      },
      obstacle.shape);
  require_finite(obstacle.velocity.x, path + ".velocity");
  require_finite(obstacle.velocity.y, path + ".velocity");
}

// A name for a message: at most 40 bytes of it.
std::string quoted(const std::string& name) {
  constexpr std::size_t kMax = 40;
  return "'" + (name.size() > kMax ? name.substr(0, kMax) + "..." : name) + "'";
}

void validate_robots(const Scenario& s) {
  if (s.robots.empty()) throw InputError("robots", "must list at least one robot, got none");
  if (s.robots.size() > kMaxRobots) {
    throw InputError("robots", "too many robots: at most " + std::to_string(kMaxRobots) + ", got " +
                                   std::to_string(s.robots.size()));
  }
  const double radius = s.robot.radius;
  // Grids of the obstacles' boxes and of the bodies at their starts: each check looks at its
  // neighbours only, in index order, so it reports what a test of every pair reports first.
  std::vector<Aabb> boxes;
  boxes.reserve(s.obstacles.size());
  for (const Obstacle& o : s.obstacles) boxes.push_back(bounding_box(o.shape));
  const GridIndex obstacles(boxes, std::max(4.0 * radius, 1.0));
  boxes.clear();
  for (const RobotSpec& robot : s.robots) boxes.push_back(inflated(Aabb{robot.start, robot.start}, radius));
  const GridIndex starts(boxes, std::max(4.0 * radius, 1e-6));
  std::unordered_map<std::string_view, std::size_t> names;
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& robot = s.robots[i];
    const std::string path = "robots[" + std::to_string(i) + "]";
    if (robot.name.empty()) throw InputError(path + ".name", "must not be empty");
    if (const auto [it, fresh] = names.try_emplace(robot.name, i); !fresh) {
      throw InputError(path + ".name", "duplicate name " + quoted(robot.name) + ", already used by robots[" +
                                           std::to_string(it->second) + "]");
    }
    require_inside(robot.start, s.bounds, path + ".start");
    // The edges are walls: a body across one would start in collision with it.
    const Aabb& b = s.bounds;
    const double edge = std::min({robot.start.x - b.min.x, b.max.x - robot.start.x, robot.start.y - b.min.y,
                                  b.max.y - robot.start.y});
    if (edge < radius) {
      throw InputError(path + ".start", "robot body overlaps the arena's edge at t = 0: the start is " + approx(edge) +
                                            " m from it, robot radius " + num(radius) + " m");
    }
    if (robot.yaw) require_finite(*robot.yaw, path + ".yaw");
    if (robot.goal) {
      require_inside(*robot.goal, s.bounds, path + ".goal");
    } else if (!s.goal) {
      throw InputError(path + ".goal", "no goal: give " + path + ".goal or a top-level goal");
    }
    obstacles.query(inflated(Aabb{robot.start, robot.start}, radius), near);
    for (const std::uint32_t k : near) {
      const double d = signed_distance(s.obstacles[k].shape, robot.start);
      if (d < radius) {
        const std::string where =
            d < 0.0 ? "the start is inside it"
                    : "the start is " + approx(d) + " m from its surface, robot radius " + num(radius) + " m";
        throw InputError(path + ".start",
                         "robot body overlaps obstacles[" + std::to_string(k) + "] at t = 0: " + where);
      }
    }
    starts.query(boxes[i], near);
    for (const std::uint32_t j : near) {
      if (j >= i) break;
      const double d = distance(robot.start, s.robots[j].start);
      if (d < 2.0 * radius) {
        throw InputError(path + ".start", "robot body overlaps robots[" + std::to_string(j) + "] (" +
                                              quoted(s.robots[j].name) + "): starts " + approx(d) +
                                              " m apart, bodies need " + approx(2.0 * radius) + " m");
      }
    }
  }
}

}  // namespace

Vec2 Scenario::goal_of(std::size_t i) const {
  assert(i < robots.size());
  assert((robots[i].goal || goal) && "goal_of on an unvalidated scenario");
  return robots[i].goal ? *robots[i].goal : goal.value_or(Vec2{});
}

double Scenario::goal_tolerance() const { return sim.goal_tolerance.value_or(4.0 * robot.radius); }

double Scenario::yaw_of(std::size_t i) const {
  assert(i < robots.size());
  if (robots[i].yaw) return *robots[i].yaw;
  return angle_of(goal_of(i) - robots[i].start);
}

std::string_view to_string(SensorModel model) { return model == SensorModel::Lidar ? "lidar" : "omni"; }

namespace {

void validate_sensor(const SensorParams& s) {
  require_size(s.range, "sensor.range");
  if (s.model != SensorModel::Lidar) return;
  constexpr double kTwoPi = 6.283185307179586;
  require_finite(s.fov, "sensor.fov");
  if (!(s.fov > 0.0 && s.fov <= kTwoPi + 1e-12)) {
    throw InputError("sensor.fov", "must be in (0, 2 pi] radians, got " + num(s.fov));
  }
  if (s.rays < 1 || s.rays > kMaxLidarRays) {
    throw InputError("sensor.rays", "must be a whole number in [1, " + std::to_string(kMaxLidarRays) + "], got " +
                                        std::to_string(s.rays));
  }
  require_non_negative(s.range_min, "sensor.range_min");
  if (!(s.range_min < s.range)) {
    throw InputError("sensor.range_min", "must be < sensor.range (" + num(s.range) + "), got " + num(s.range_min));
  }
  require_non_negative(s.noise, "sensor.noise");
  if (!(s.noise <= 0.1 * s.range)) {
    throw InputError("sensor.noise", "must be <= sensor.range / 10 (" + num(0.1 * s.range) + "), got " + num(s.noise));
  }
  require_non_negative(s.dropout, "sensor.dropout");
  if (!(s.dropout <= 0.9)) throw InputError("sensor.dropout", "must be in [0, 0.9], got " + num(s.dropout));
}

}  // namespace

World make_world(const Scenario& scenario) {
  // Cells of half the sensor range: a sensing query then visits about 5 x 5 cells whatever the
  // obstacles' sizes; smaller obstacles than that would let the automatic choice go finer.
  return World(scenario.bounds, scenario.obstacles, std::max(0.5 * scenario.sensor.range, 1.0));
}

void validate_world(const Scenario& s) {
  validate_bounds(s.bounds);
  if (s.obstacles.size() > kMaxObstacles) {
    throw InputError("obstacles", "too many obstacles: at most " + std::to_string(kMaxObstacles) + ", got " +
                                      std::to_string(s.obstacles.size()));
  }
  if (s.goal) require_inside(*s.goal, s.bounds, "goal");
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    validate_obstacle(s.obstacles[k], "obstacles[" + std::to_string(k) + "]");
  }

  require_positive(s.robot.radius, "robot.radius");
  require_positive(s.robot.wheel_base, "robot.wheel_base");
  require_positive(s.robot.max_wheel_speed, "robot.max_wheel_speed");
  require_positive(s.robot.max_wheel_accel, "robot.max_wheel_accel");
  validate_sensor(s.sensor);

  if (s.swarm.comm_range) require_positive(*s.swarm.comm_range, "swarm.comm_range");
  require_non_negative(s.swarm.latency, "swarm.latency");

  require_positive(s.sim.dt, "sim.dt");
  require_positive(s.sim.max_time, "sim.max_time");
  if (s.sim.goal_tolerance) require_positive(*s.sim.goal_tolerance, "sim.goal_tolerance");
  if (s.sim.dt > s.sim.max_time) {
    throw InputError("sim.dt", "must be <= sim.max_time (" + num(s.sim.max_time) + "), got " + num(s.sim.dt));
  }
  if (s.sim.max_time / s.sim.dt > kMaxTicks) {
    throw InputError("sim.dt", "too small: a run may last at most " + std::to_string(static_cast<long long>(kMaxTicks)) +
                                   " ticks, and sim.max_time / sim.dt = " + approx(s.sim.max_time / s.sim.dt));
  }
  // The swept collision test looks at points r/2 apart: a bounded number per step.
  const double reach = s.robot.max_wheel_speed * s.sim.dt;
  if (!(reach <= kMaxStepRadii * s.robot.radius)) {
    throw InputError("sim.dt", "too long for the body: one step may drive robot.max_wheel_speed * sim.dt = " +
                                   approx(reach) + " m, at most " + num(kMaxStepRadii) + " robot radii (" +
                                   approx(kMaxStepRadii * s.robot.radius) + " m)");
  }

  validate_robots(s);
}

}  // namespace forage
