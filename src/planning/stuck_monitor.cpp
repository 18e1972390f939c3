#include "forage/planning/stuck_monitor.hpp"

#include <cmath>

namespace forage {

StuckMonitor::StuckMonitor(double window, double min_displacement, double dt)
    : ring_(static_cast<std::size_t>(std::ceil(window / dt)) + 1), min_displacement_(min_displacement) {}

bool StuckMonitor::update(Vec2 position) {
  if (ring_.empty()) return false;
  ring_[head_] = position;
  head_ = (head_ + 1) % ring_.size();
  if (count_ < ring_.size()) ++count_;
  if (count_ < ring_.size()) return false;
  // head_ now points at the oldest sample of a full window.
  return distance(position, ring_[head_]) < min_displacement_;
}

void StuckMonitor::reset() {
  head_ = 0;
  count_ = 0;
}

}  // namespace forage
