#pragma once
// Planners by name. validate_planner() runs at load time and throws InputError naming
// "planner.<key>"; make_planner() is then infallible. planner_params() lists a planner's
// parameters with their defaults resolved for a robot (`forage params`).
//
// The built-in planners are registered through the same public call a program or a plugin
// uses, register_planner(): a name, a one-line summary, the parameter table and a factory.

#include <functional>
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

/// A planner the registry can build.
struct PlannerRegistration {
  std::string name;     ///< as a scenario's `planner.name` or `--planner` gives it: [A-Za-z0-9_-]+
  std::string summary;  ///< one line for `forage params` and the docs
  /// Every parameter, in the table's order, with config's value or the default for the scale.
  /// Throws InputError naming "planner.<key>" for an unknown key or an out-of-range value.
  std::function<std::vector<ParamInfo>(const PlannerConfig&, const Scale&)> describe;
  /// Builds the planner of one robot. Called only with a config that describe() accepted.
  std::function<std::unique_ptr<LocalPlanner>(const PlannerConfig&, const PlannerContext&)> make;
};

/// The registration of a planner built as `Planner(Params, const PlannerContext&)` whose
/// parameters a ParamSpec table describes. The table must outlive the registry (a static).
template <class Params, class Planner>
PlannerRegistration planner_registration(std::string name, std::string summary,
                                         std::span<const ParamSpec<Params>> table) {
  return {.name = std::move(name),
          .summary = std::move(summary),
          .describe = [table](const PlannerConfig& c, const Scale& s) { return describe_params<Params>(table, c, s); },
          .make = [table](const PlannerConfig& c, const PlannerContext& ctx) -> std::unique_ptr<LocalPlanner> {
            return std::make_unique<Planner>(read_params<Params>(c, table, ctx.scale), ctx);
          }};
}

/// Adds a planner. Thread-safe, and may be called at any time, though a planner registered
/// while a bench runs is seen only by the runs that start after it. Throws InputError
/// (field "planner.name") for an empty or malformed name, a name already registered, or a
/// registration without describe or make.
void register_planner(PlannerRegistration registration);

/// The one-line summary of a registered planner; throws InputError for an unknown name.
std::string planner_summary(std::string_view name);

/// Names of every planner: the built-in ones in the order the docs list them, then the
/// registered ones in the order they were registered.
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
