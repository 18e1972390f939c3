#include "forage/planning/registry.hpp"

#include <cmath>
#include <span>
#include <string>

#include "forage/planning/apf.hpp"
#include "forage/planning/bfo.hpp"
#include "forage/planning/bug2.hpp"
#include "forage/planning/swbfo.hpp"
#include "forage/planning/tangentbug.hpp"

namespace forage {

namespace {

/// One entry per planner: how to check its parameters and how to build it.
struct PlannerEntry {
  std::string_view name;
  std::vector<ParamInfo> (*describe)(const PlannerConfig&, const Scale&);
  std::unique_ptr<LocalPlanner> (*make)(const PlannerConfig&, const PlannerContext&);
};

template <class Params, class Planner, const auto& Table>
PlannerEntry entry(std::string_view name) {
  return {name,
          [](const PlannerConfig& c, const Scale& s) { return describe_params<Params>(std::span(Table), c, s); },
          [](const PlannerConfig& c, const PlannerContext& ctx) -> std::unique_ptr<LocalPlanner> {
            return std::make_unique<Planner>(read_params<Params>(c, std::span(Table), ctx.scale), ctx);
          }};
}

const std::vector<PlannerEntry>& entries() {
  static const std::vector<PlannerEntry> all = {
      entry<ApfParams, ApfPlanner, kApfParamTable>("apf"),
      entry<BfoParams, BfoPlanner, kBfoParamTable>("bfo"),
      entry<SwbfoParams, SwbfoPlanner, kSwbfoParamTable>("swbfo"),
      entry<Bug2Params, Bug2Planner, kBug2ParamTable>("bug2"),
      entry<TangentBugParams, TangentBugPlanner, kTangentBugParamTable>("tangentbug"),
  };
  return all;
}

const PlannerEntry& find(const PlannerConfig& config) {
  for (const PlannerEntry& e : entries()) {
    if (e.name == config.name) return e;
  }
  std::string known;
  for (const PlannerEntry& e : entries()) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw InputError("planner.name", "unknown planner '" + config.name + "' (known: " + known + ")");
}

}  // namespace

std::vector<std::string_view> planner_names() {
  std::vector<std::string_view> names;
  for (const PlannerEntry& e : entries()) names.push_back(e.name);
  return names;
}

void validate_planner(const PlannerConfig& config, const Scale& scale) { (void)planner_params(config, scale); }

std::vector<ParamInfo> planner_params(const PlannerConfig& config, const Scale& scale) {
  std::vector<ParamInfo> out = find(config).describe(config, scale);
  // A derived default must lie in its range like a given value (a tiny robot, say, would ask for
  // a finer memory map than the range allows: the rule clamps it, and this checks it did).
  for (const ParamInfo& p : out) {
    const bool low = p.lo_open ? !(p.value > p.lo) : p.value < p.lo;
    if (!p.given && (low || p.value > p.hi || !std::isfinite(p.value))) {
      throw InputError("planner." + p.key, "the default for this robot, " + param_number(p.value) +
                                               ", is out of range: give a value");
    }
  }
  return out;
}

std::unique_ptr<LocalPlanner> make_planner(const PlannerConfig& config, const PlannerContext& context) {
  return find(config).make(config, context);
}

}  // namespace forage
