#pragma once
// Planners by name. validate_planner() runs at load time and throws InputError naming
// "planner.<key>"; make_planner() is then infallible. planner_params() lists a planner's
// parameters with their defaults resolved for a robot (`forage params`).

#include <memory>
#include <span>
#include <string>
#include <utility>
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

/// A planner as a bench or a command line names it: `swbfo`, or `swbfo[memory=0,margin=0.1]`,
/// a variant with some parameters set. The label is the text as given, spaces removed.
struct PlannerVariant {
  std::string label;
  std::string name;
  std::vector<std::pair<std::string, double>> params;
};

/// Parses a variant. Throws InputError (field `field`) for bad syntax, a repeated key or a value
/// that is not a finite number; the keys and ranges are checked by validate_planner().
PlannerVariant parse_planner_variant(std::string_view text, const std::string& field);

/// Splits a comma-separated list of variants at the commas outside brackets.
std::vector<std::string> split_planner_list(std::string_view text);

/// The planner a run uses when `name` (empty: the file's) and overrides are asked for over
/// the file's: the file's parameters stay when the planner is the file's, a different planner
/// starts from its defaults; then each override replaces or adds its key.
PlannerConfig apply_planner(const PlannerConfig& file, std::string_view name,
                            std::span<const std::pair<std::string, double>> overrides);

/// Every parameter of config's planner, in its table's order: the value config gives, or the
/// default for the scale. Throws InputError as validate_planner().
std::vector<ParamInfo> planner_params(const PlannerConfig& config, const Scale& scale);

}  // namespace forage
