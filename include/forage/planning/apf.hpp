#pragma once
// Artificial potential field (Khatib 1986), the classical baseline, as in the thesis's
// eqs. 3.1-3.21.
//
//   U_att(q) = 1/2 k_att |q - q_goal|^2                    F_att = -k_att (q - q_goal)
//   U_rep(q) = 1/2 k_rep (1/rho - 1/d0)^2  if rho <= d0    F_rep = k_rep (1/rho - 1/d0) / rho^2 * n
//
// rho is the clearance from the robot's body to the closest point of each sensed obstacle (its
// centre distance minus the body radius) and n the unit vector from that point to the robot.
// The robot follows the negative gradient F = F_att + sum F_rep: the target is `step` metres
// along F. Departures from the thesis: rho is measured from the body, not the centre, so d0 is
// a clearance; the force direction, not its magnitude, drives the robot, whose speed is the
// tracking controller's. APF has no memory and cannot escape a local minimum: it declares
// `stuck` when its net displacement over `stuck_window` seconds is below `stuck_distance`.

#include <span>

#include "forage/planning/params.hpp"
#include "forage/planning/planner.hpp"
#include "forage/planning/stuck_monitor.hpp"

namespace forage {

struct ApfParams {
  double k_att = 1.0;            ///< attractive gain [force per m], > 0; only k_rep/k_att shapes the path
  double k_rep = 100.0;          ///< repulsive gain [force m^3], > 0; default 100·(2·radius)^4 (the balance k_att·D = k_rep/rho^3 scales as a length^4); larger keeps the robot further off
  double d0 = 5.0;               ///< influence distance of an obstacle [m], > 0; default 5 body diameters, at most the sensor range; larger reacts earlier
  double step = 1.0;             ///< lookahead of the target along the force [m], > 0; default one body diameter
  double stuck_window = 10.0;    ///< time over which progress is measured [s], > 0; default 20 body times
  double stuck_distance = 1.0;   ///< net displacement below which the robot is stuck [m], >= 0; default one body diameter
};

inline constexpr ParamSpec<ApfParams> kApfParamTable[] = {
    {"k_att", &ApfParams::k_att, 0.0, kNoLimit, true, "force/m", "attractive gain"},
    {"k_rep", &ApfParams::k_rep, 0.0, kNoLimit, true, "force m^3", "repulsive gain", "100·(2·radius)^4",
     [](const Scale& s) { return 100.0 * s.body() * s.body() * s.body() * s.body(); }},
    {"d0", &ApfParams::d0, 0.0, kNoLimit, true, "m", "influence distance of an obstacle",
     "min(5·(2·radius), sensor.range)", [](const Scale& s) { return std::min(5.0 * s.body(), s.sensor_range); }},
    {"step", &ApfParams::step, 0.0, kNoLimit, true, "m", "lookahead of the target along the force", "2·radius",
     [](const Scale& s) { return s.body(); }},
    {"stuck_window", &ApfParams::stuck_window, 0.0, 3600.0, true, "s", "time over which progress is measured",
     "20·(2·radius) / max_wheel_speed", [](const Scale& s) { return 20.0 * s.body_time(); }},
    {"stuck_distance", &ApfParams::stuck_distance, 0.0, kNoLimit, false, "m",
     "net displacement below which the robot is stuck", "2·radius", [](const Scale& s) { return s.body(); }},
};

/// Eq. 3.4: the attractive force at q.
Vec2 apf_attractive_force(Vec2 q, Vec2 goal, double k_att);
/// Eq. 3.12: the repulsive force of one obstacle whose closest point to the robot centre q is
/// `closest`, for a body of radius `body`; zero beyond d0.
Vec2 apf_repulsive_force(Vec2 q, Vec2 closest, double body, double k_rep, double d0);

class ApfPlanner final : public LocalPlanner {
 public:
  ApfPlanner(const ApfParams& params, const PlannerContext& context);
  std::string_view name() const override { return "apf"; }
  PlanStep step(const Observation& obs) override;

 private:
  ApfParams params_;
  PlannerContext context_;
  StuckMonitor monitor_;
};

}  // namespace forage
