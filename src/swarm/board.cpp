#include "forage/swarm/board.hpp"

#include <algorithm>
#include <cmath>

namespace forage {

void VirtualObstacleBoard::query(std::uint32_t robot, Vec2 p, double range, std::vector<VirtualObstacle>& out) const {
  out.clear();
  for (const VirtualObstacle& v : known_by(robot)) {
    if (distance(p, v.center) - v.radius <= range) out.push_back(v);
  }
}

void LocalBoard::query(std::uint32_t robot, Vec2 p, double range, std::vector<VirtualObstacle>& out) const {
  if (!everyone_knows_all_) {
    VirtualObstacleBoard::query(robot, p, range, out);
    return;
  }
  out.clear();
  // Centres within range + the largest radius of p, by cell; then the exact rim test, and
  // publication order restored so that the result equals the default's. The box of cells is
  // cut to the cells that hold any centre, in doubles before any cast, and when it still holds
  // more cells than are occupied the occupied ones are visited instead: a query costs at most
  // the board's cells whatever the range (issue 11.2).
  thread_local std::vector<std::uint32_t> ids;
  ids.clear();
  if (cells_.empty()) return;
  const double reach = range + max_radius_;
  auto cell_range = [](double lo, double hi, std::int64_t min, std::int64_t max) {
    const double a = std::max(std::floor(lo / kCell), static_cast<double>(min));
    const double b = std::min(std::floor(hi / kCell), static_cast<double>(max));
    return std::pair{static_cast<std::int64_t>(a), static_cast<std::int64_t>(std::max(a - 1.0, b))};
  };
  const auto [x0, x1] = cell_range(p.x - reach, p.x + reach, min_cx_, max_cx_);
  const auto [y0, y1] = cell_range(p.y - reach, p.y + reach, min_cy_, max_cy_);
  auto take = [&](const std::vector<std::uint32_t>& cell) {
    for (std::uint32_t k : cell) {
      if (distance(p, vos_.all[k].center) - vos_.all[k].radius <= range) ids.push_back(k);
    }
  };
  const double box_cells = static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1);
  if (box_cells > static_cast<double>(cells_.size())) {
    for (const auto& [key, cell] : cells_) {
      const std::int64_t cx = key_x(key), cy = key_y(key);
      if (cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1) take(cell);
    }
  } else {
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        const auto it = cells_.find(cell_key(cx, cy));
        if (it != cells_.end()) take(it->second);
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  for (std::uint32_t k : ids) out.push_back(vos_.all[k]);
}

LocalBoard::LocalBoard(const SwarmParams& params, std::size_t robots)
    : params_(params), everyone_knows_all_(params.share && !params.comm_range && params.latency <= 0.0) {
  if (!everyone_knows_all_) {
    vos_.known.resize(robots);
    vos_.delivered.resize(robots);
    map_.known.resize(robots);
    map_.delivered.resize(robots);
  }
}

template <class T>
void LocalBoard::Channel<T>::publish(const T& item, bool everyone_knows_all, bool share) {
  all.push_back(item);
  if (everyone_knows_all) return;
  known[item.robot].push_back(item);
  if (!share) return;  // nothing is ever delivered: no delivery flags
  for (auto& d : delivered) d.push_back(0);
  delivered[item.robot].back() = 1;
}

template <class T>
void LocalBoard::Channel<T>::exchange(const SwarmParams& params, double t, std::span<const Vec2> positions,
                                      std::span<const std::uint8_t> in_world) {
  const std::size_t n = known.size();
  bool all_delivered = true;
  for (std::size_t k = undelivered_from; k < all.size(); ++k) {
    const T& v = all[k];
    // Small slack so that latency = m * dt delivers at exactly tick m, not one tick late.
    const bool due = t + 1e-9 >= v.t + params.latency;
    for (std::size_t j = 0; j < n; ++j) {
      if (delivered[j][k] || !in_world[j]) continue;  // a robot that left needs nothing more
      bool reach = due;
      if (reach && params.comm_range) {
        const double range = *params.comm_range;
        reach = in_world[j] && in_world[v.robot] && distance2(positions[j], positions[v.robot]) <= range * range;
      }
      if (reach) {
        delivered[j][k] = 1;
        known[j].push_back(v);
      } else {
        all_delivered = false;
      }
    }
    if (all_delivered) undelivered_from = k + 1;
  }
}

void LocalBoard::publish(std::span<const VirtualObstacle> items) {
  for (const VirtualObstacle& v : items) {
    vos_.publish(v, everyone_knows_all_, params_.share);
    if (everyone_knows_all_) {
      max_radius_ = std::max(max_radius_, v.radius);
      const std::int64_t cx = cell_index(v.center.x);
      const std::int64_t cy = cell_index(v.center.y);
      min_cx_ = std::min(min_cx_, cx);
      max_cx_ = std::max(max_cx_, cx);
      min_cy_ = std::min(min_cy_, cy);
      max_cy_ = std::max(max_cy_, cy);
      cells_[cell_key(cx, cy)].push_back(static_cast<std::uint32_t>(vos_.all.size() - 1));
    }
  }
}

void LocalBoard::publish_map(std::span<const MapCell> items) {
  if (everyone_knows_all_) {
    for (const MapCell& c : items) layer_.add(c);
    return;
  }
  for (const MapCell& c : items) map_.publish(c, everyone_knows_all_, params_.share);
}

void LocalBoard::exchange(double t, std::span<const Vec2> positions, std::span<const std::uint8_t> in_world) {
  if (!params_.share || everyone_knows_all_) return;
  vos_.exchange(params_, t, positions, in_world);
  map_.exchange(params_, t, positions, in_world);
}

std::span<const VirtualObstacle> LocalBoard::known_by(std::uint32_t robot) const {
  if (everyone_knows_all_) return vos_.all;
  return vos_.known[robot];
}

std::span<const MapCell> LocalBoard::map_known_by(std::uint32_t robot) const {
  if (everyone_knows_all_) return map_.all;
  return map_.known[robot];
}

}  // namespace forage
