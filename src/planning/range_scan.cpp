#include "forage/planning/range_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace forage {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void obstacle_capsules(const SensedObstacle& o, double inflation, std::vector<Capsule>& out) {
  const Vec2 off = o.offset;
  if (const auto* c = std::get_if<Circle>(o.shape)) {
    out.push_back({c->center + off, c->center + off, c->radius + inflation});
  } else if (const auto* w = std::get_if<Wall>(o.shape)) {
    for (std::size_t i = 0; i + 1 < w->points.size(); ++i) {
      out.push_back({w->points[i] + off, w->points[i + 1] + off, 0.5 * w->thickness + inflation});
    }
  } else if (const auto* g = std::get_if<Polygon>(o.shape)) {
    const std::size_t n = g->points.size();
    for (std::size_t i = 0; i < n; ++i) out.push_back({g->points[i] + off, g->points[(i + 1) % n] + off, inflation});
  }
}

double RangeScan::angle(int i) const { return first_angle + 2.0 * kPi * i / size(); }
Vec2 RangeScan::direction(int i) const { return from_angle(angle(i)); }

double ahead_speed(const RangeScan& scan, double yaw, const Scale& scale) {
  const int rays = scan.size();
  const double spacing = 2.0 * kPi / rays;
  const int ahead = static_cast<int>(std::lround(wrap_angle(yaw - scan.first_angle) / spacing) + rays) % rays;
  return scale.max_speed * std::clamp(scan.rho[static_cast<std::size_t>(ahead)] / (2.0 * scale.body()), 0.15, 1.0);
}

double robot_clearance(const Observation& obs, Vec2 q, std::uint32_t robots_below) {
  double c = kInf;
  for (const SensedObstacle& o : obs.obstacles) {
    if (o.kind == SensedKind::Robot && o.id >= robots_below) c = std::min(c, surface_distance(o, q) - obs.robot_radius);
  }
  return c;
}

bool in_graph(const SensedObstacle& o, std::uint32_t robots_below) {
  return o.kind != SensedKind::Robot || o.id < robots_below;
}

RangeScan range_scan(Vec2 origin, std::span<const SensedObstacle> obstacles, double inflation, int rays,
                     double range, double first_angle, std::uint32_t robots_below) {
  RangeScan scan{origin, first_angle, range, inflation, std::vector<double>(rays, range), std::vector<int>(rays, -1)};
  std::vector<Vec2> dirs(rays);
  for (int i = 0; i < rays; ++i) dirs[i] = scan.direction(i);
  const double spacing = 2.0 * kPi / rays;
  std::vector<Capsule> capsules;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    if (!in_graph(obstacles[k], robots_below)) continue;
    if (const auto* grid = std::get_if<Grid>(obstacles[k].shape)) {
      const Grid moved{grid->data, grid->origin + obstacles[k].offset};
      for (int i = 0; i < rays; ++i) {
        const double t = ray_grid(moved, origin, dirs[i], inflation, range);
        if (t < scan.rho[i]) {
          scan.rho[i] = t;
          scan.hit[i] = static_cast<int>(k);
        }
      }
      continue;
    }
    capsules.clear();
    obstacle_capsules(obstacles[k], inflation, capsules);
    for (const Capsule& c : capsules) {
      // Only the rays that can meet the capsule's bounding circle.
      const Vec2 mid = (c.a + c.b) * 0.5;
      const double bound = 0.5 * distance(c.a, c.b) + c.radius;
      const double dm = distance(origin, mid);
      if (dm - bound >= range) continue;
      int lo = 0, hi = rays - 1;
      if (dm > bound) {
        const double alpha = angle_of(mid - origin) - first_angle;
        const double beta = std::asin(bound / dm);
        lo = static_cast<int>(std::floor((alpha - beta) / spacing));
        hi = static_cast<int>(std::ceil((alpha + beta) / spacing));
      }
      for (int j = lo; j <= hi; ++j) {
        const int i = ((j % rays) + rays) % rays;
        const double t = ray_capsule(origin, dirs[i], c);
        if (t < scan.rho[i]) {
          scan.rho[i] = t;
          scan.hit[i] = static_cast<int>(k);
        }
      }
    }
  }
  return scan;
}

}  // namespace forage
