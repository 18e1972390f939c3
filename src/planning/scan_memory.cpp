#include "forage/planning/scan_memory.hpp"

#include <cmath>

namespace forage {

std::span<const SensedObstacle> ScanMemory::update(const Observation& obs) {
  if (!obs.lidar()) return obs.obstacles;
  const Vec2 p = obs.pose.position;
  const double half = 0.5 * obs.scan.angle_increment * static_cast<double>(obs.scan.ranges.size() - 1);
  const double centre = obs.pose.yaw + obs.scan.angle_min + half;
  const double range = obs.scan.range_max;
  auto in_view = [&](Vec2 q) {
    return distance(q, p) <= range && std::abs(wrap_angle(angle_of(q - p) - centre)) <= half;
  };
  for (auto it = points_.begin(); it != points_.end();) {
    const bool stale = obs.t - it->second.t > horizon_ || in_view(it->second.p) || distance(it->second.p, p) > range;
    it = stale ? points_.erase(it) : std::next(it);
  }
  out_.assign(obs.obstacles.begin(), obs.obstacles.end());
  discs_.clear();
  discs_.reserve(points_.size());
  std::uint32_t id = 0x80000000u;
  for (const auto& [key, point] : points_) {
    discs_.push_back(Circle{point.p, 0.0});
    out_.push_back({.kind = SensedKind::Obstacle, .id = id++, .surface = {point.p, distance(point.p, p)}});
  }
  for (std::size_t k = obs.obstacles.size(); k < out_.size(); ++k) out_[k].shape = &discs_[k - obs.obstacles.size()];
  // What is seen now is remembered for later (after the list above: it is in obs.obstacles).
  for (const SensedObstacle& o : obs.obstacles) {
    if (is_moving(o)) continue;
    const Vec2 q = o.surface.point;
    points_[{static_cast<std::int64_t>(std::floor(q.x / cell_)), static_cast<std::int64_t>(std::floor(q.y / cell_))}] = {q, obs.t};
  }
  return out_;
}

}  // namespace forage
