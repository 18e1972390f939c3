#pragma once
// Planners by name. validate_planner() runs at load time and throws InputError naming
// "planner.<key>"; make_planner() is then infallible. planner_params() lists a planner's
// parameters with their defaults resolved for a robot (`forage params`).

#include <memory>
#include <string_view>
#include <vector>

#include "forage/planning/params.hpp"
#include "forage/planning/planner.hpp"
#include "forage/world/scenario.hpp"

namespace forage {

/// Names of every planner, in the order the docs list them.
std::vector<std::string_view> planner_names();

/// Throws InputError for an unknown planner or a bad parameter. The scale resolves the
/// derived defaults, which a parameter's range must admit too.
void validate_planner(const PlannerConfig& config, const Scale& scale = {});

std::unique_ptr<LocalPlanner> make_planner(const PlannerConfig& config, const PlannerContext& context);

/// Every parameter of config's planner, in its table's order: the value config gives, or the
/// default for the scale. Throws InputError as validate_planner().
std::vector<ParamInfo> planner_params(const PlannerConfig& config, const Scale& scale);

}  // namespace forage
