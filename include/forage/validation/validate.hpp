#pragma once
// A scenario's validation as a whole: the world's rules (world/scenario.hpp) and its planner's
// parameters (planning/registry.hpp). It needs both modules, so it sits above them, and
// neither includes the other's way up.

#include "forage/world/scenario.hpp"

namespace forage {

/// Throws InputError for the first rule broken: validate_world()'s, then the planner name and
/// its parameters, whose scale-derived ranges depend on the robot and the sensor.
void validate(const Scenario& scenario);

}  // namespace forage
