#pragma once
// A lidar sees only ahead. What a range-scan planner (tangentbug, bug2) builds its all-round
// range scan from, under a lidar: the scan's points, and the static points it saw in the last
// `horizon` seconds that are now outside the field of view (behind it, as it turned), one per
// cell of side `cell`. A remembered point back in view is dropped: the new scan tells whether it
// is still there, so moving things and noise are not kept. With omni, the observation's
// obstacles pass through as they are.

#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "forage/planning/planner.hpp"
#include "forage/planning/safety.hpp"
#include "forage/sensing/observation.hpp"

namespace forage {

/// What tangentbug and bug2 remember: points an eighth of a body diameter apart (finer than
/// the scan's at its range), for twenty body times (long enough to turn round and back).
inline constexpr double kScanMemoryCell = 0.125;     ///< [body diameters]
inline constexpr double kScanMemoryHorizon = 20.0;   ///< [body times]

class ScanMemory {
 public:
  /// cell [m] > 0: points closer than this are one; horizon [s] > 0: how long one is kept.
  ScanMemory(double cell, double horizon) : cell_(cell), horizon_(horizon) {}

  /// The obstacles to plan from: obs.obstacles, then the remembered points out of view (kind
  /// Obstacle, id 2^31 and up). Valid until the next call.
  std::span<const SensedObstacle> update(const Observation& obs);

 private:
  struct Point {
    Vec2 p;
    double t = 0.0;
  };
  double cell_;
  double horizon_;
  std::map<std::pair<std::int64_t, std::int64_t>, Point> points_;  // by cell: the order is fixed
  std::vector<Shape> discs_;
  std::vector<SensedObstacle> out_;
};

/// The step of a range-scan planner (tangentbug, bug2): plan(obs) from the obstacles the scan
/// memory gives (under a lidar, what it saw behind it as it turned counts too), then the guard
/// on the arc it drives to the target (planning/safety.hpp).
template <class Plan>
PlanStep step_from_scan(const Observation& observed, ScanMemory& memory, StepGuard& guard, Plan&& plan) {
  Observation obs = observed;
  obs.obstacles = memory.update(observed);
  PlanStep out = plan(obs);
  guard.apply(obs, out);
  return out;
}

}  // namespace forage
