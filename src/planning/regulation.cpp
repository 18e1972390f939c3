#include "forage/planning/regulation.hpp"

#include <algorithm>
#include <limits>

namespace forage {

double regulated_speed(const Observation& obs, const Scale& scale) {
  double clearance = std::numeric_limits<double>::infinity();
  for (const SensedObstacle& o : obs.obstacles) clearance = std::min(clearance, o.surface.distance - obs.robot_radius);
  return scale.max_speed * std::clamp(clearance / scale.body(), 0.15, 1.0);
}

double moving_allowance(const SensedObstacle& o, const Scale& scale) { return norm(o.velocity) * scale.body_time(); }

}  // namespace forage
