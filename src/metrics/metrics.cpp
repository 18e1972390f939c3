#include "forage/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace forage {

double path_length(std::span<const Sample> samples) {
  double length = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    length += distance(samples[k - 1].pose.position, samples[k].pose.position);
  }
  return length;
}

RunSummary summarize(const Scenario& scenario, const Trace& trace, double cpu_seconds) {
  RunSummary out;
  out.scenario = scenario.name;
  out.planner = scenario.planner.name;
  out.seed = scenario.sim.seed;
  out.dt = scenario.sim.dt;
  out.cpu_seconds = cpu_seconds;
  out.virtual_obstacles = trace.virtual_obstacles;
  for (const RobotTrace& r : trace.robots) {
    out.robots.push_back({.name = r.name,
                          .status = r.status,
                          .time = r.end_time,
                          .path_length = r.path_length,
                          .min_clearance = r.min_clearance,
                          .local_minima = r.local_minima,
                          .virtual_obstacles = r.virtual_obstacles});
  }
  return out;
}

}  // namespace forage

namespace forage {

std::vector<Violation> check_physical_validity(const Scenario& scenario, const World& world, const Trace& trace,
                                               double tolerance, std::size_t max_violations) {
  std::vector<Violation> out;
  const RobotParams& body = scenario.robot;
  const double max_step = body.max_wheel_speed * trace.dt;
  const double max_turn = 2.0 * body.max_wheel_speed / body.wheel_base * trace.dt;
  auto report = [&](const RobotTrace& r, double t, std::string what) {
    if (out.size() < max_violations) out.push_back({r.name, t, std::move(what)});
  };
  for (const RobotTrace& r : trace.robots) {
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const Sample& s = r.samples[k];
      const Vec2 p = s.pose.position;
      if (!contains(inflated(world.bounds(), tolerance), p)) report(r, s.t, "outside the bounds");
      const double clearance = world.clearance(p, body.radius, s.t) - body.radius;
      if (clearance < -tolerance) report(r, s.t, "body overlaps an obstacle by " + std::to_string(-clearance) + " m");
      if (k == 0) continue;
      const Sample& prev = r.samples[k - 1];
      // A trace recorded every few ticks (SimOptions::record_every) bounds a gap of n ticks by n
      // steps; only one tick's chord is an arc's, with no slip along its mid heading.
      const double ticks = std::max(1.0, std::round((s.t - prev.t) / trace.dt));
      const Vec2 d = p - prev.pose.position;
      const double step = norm(d);
      const double dyaw = wrap_angle(s.pose.yaw - prev.pose.yaw);
      if (step > ticks * max_step + tolerance) {
        report(r, s.t, "step of " + std::to_string(step) + " m exceeds max_wheel_speed*dt");
      }
      if (std::abs(dyaw) > ticks * max_turn + tolerance) {
        report(r, s.t, "turn of " + std::to_string(dyaw) + " rad exceeds the limit");
      }
      if (ticks > 1.0) continue;
      const double slip = cross(from_angle(prev.pose.yaw + 0.5 * dyaw), d);
      if (std::abs(slip) > tolerance) report(r, s.t, "sideways slip of " + std::to_string(slip) + " m");
    }
  }
  return out;
}

}  // namespace forage
