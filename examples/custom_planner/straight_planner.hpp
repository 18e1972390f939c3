#pragma once
// StraightPlanner: drive straight at the goal, and stop, declared stuck, when the straight
// line ahead comes within `clearance` of anything sensed. The simplest planner that passes
// forage's conformance suite: it never collides and stops cleanly in a trap, though it reaches
// only goals in plain sight. An example of a planner written outside forage's library.

#include <forage/planning/registry.hpp>

namespace custom {

struct StraightParams {
  double clearance = 1.0;  ///< stop when the line ahead passes this close to an obstacle [m], > 0; default 2·radius
  double speed = 2.0;      ///< cruise speed [m/s], > 0; default max_wheel_speed
};

inline constexpr forage::ParamSpec<StraightParams> kStraightParamTable[] = {
    {"clearance", &StraightParams::clearance, 0.0, forage::kNoLimit, true, "m",
     "gap kept to what is ahead", "2·radius", [](const forage::Scale& s) { return s.body(); }},
    {"speed", &StraightParams::speed, 0.0, forage::kNoLimit, true, "m/s", "cruise speed", "max_wheel_speed",
     [](const forage::Scale& s) { return s.max_speed; }},
};

class StraightPlanner : public forage::LocalPlanner {
 public:
  StraightPlanner(StraightParams params, const forage::PlannerContext& context);
  std::string_view name() const override { return "straight"; }
  forage::PlanStep step(const forage::Observation& obs) override;

 private:
  StraightParams params_;
  forage::Scale scale_;
};

/// The registration of "straight", for register_planner() or a plugin's host.
forage::PlannerRegistration straight_registration();

}  // namespace custom
