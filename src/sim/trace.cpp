#include "forage/sim/trace.hpp"

namespace forage {

std::string_view to_string(RobotStatus status) {
  switch (status) {
    case RobotStatus::Running: return "running";
    case RobotStatus::Reached: return "reached";
    case RobotStatus::Stuck: return "stuck";
    case RobotStatus::Collided: return "collided";
    case RobotStatus::Timeout: return "timeout";
    case RobotStatus::Unreachable: return "unreachable";
    case RobotStatus::Lost: return "lost";
  }
  return "unknown";
}

}  // namespace forage
