#pragma once
// Writes a Scenario as scenario YAML (docs/scenario_format.md), the inverse of the loader:
// parse_scenario(text of write_scenario_yaml(s)) gives s back, every number exactly (each is
// written as the shortest text that reads back as the same double). Points are flow lists
// [x, y] and obstacles and robots flow maps, as in the hand-written files. Sections and keys
// whose values are the defaults are left out, so a scenario with the default planner has no
// planner section and any planner can run it. Same scenario, same bytes.

#include <ostream>
#include <string>

#include "forage/world/scenario.hpp"

namespace forage::io {

void write_scenario_yaml(std::ostream& out, const Scenario& scenario);

/// The same, as a string.
std::string scenario_yaml(const Scenario& scenario);

/// The scenario as it runs, nothing left to a default that depends on it: every parameter of
/// its planner with its value for the robot (planner_params()), sim.goal_tolerance, and each
/// robot's start yaw and goal. Runs as the scenario does, tick for tick. Requires a validated
/// scenario.
Scenario resolved_scenario(const Scenario& scenario);

}  // namespace forage::io
