#include "forage/planning/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

PlannerVariant parse_planner_variant(std::string_view text, const std::string& field) {
  std::string t;
  for (char c : text) {
    if (c != ' ' && c != '\t') t += c;
  }
  PlannerVariant v{.label = t, .name = {}, .params = {}};
  const std::size_t open = t.find('[');
  v.name = t.substr(0, open);
  if (v.name.empty()) throw InputError(field, "a planner name is missing in '" + t + "'");
  if (open == std::string::npos) {
    if (t.find(']') != std::string::npos) throw InputError(field, "']' without '[' in '" + t + "'");
    return v;
  }
  if (t.back() != ']' || t.find('[', open + 1) != std::string::npos || t.find(']') != t.size() - 1) {
    throw InputError(field, "expected NAME[KEY=VALUE,...] in '" + t + "'");
  }
  const std::string body = t.substr(open + 1, t.size() - open - 2);
  std::size_t pos = 0;
  while (pos <= body.size()) {
    const std::size_t comma = std::min(body.find(',', pos), body.size());
    const std::string item = body.substr(pos, comma - pos);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw InputError(field, "expected KEY=VALUE, got '" + item + "' in '" + t + "'");
    }
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (end != value.c_str() + value.size() || !std::isfinite(x)) {
      throw InputError(field, "the value of '" + key + "' must be a finite number, got '" + value + "'");
    }
    for (const auto& kv : v.params) {
      if (kv.first == key) throw InputError(field, "'" + key + "' is given twice in '" + t + "'");
    }
    v.params.emplace_back(key, x);
    pos = comma + 1;
  }
  return v;
}

std::vector<std::string> split_planner_list(std::string_view text) {
  std::vector<std::string> out;
  std::string item;
  int depth = 0;
  for (char c : text) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  out.push_back(item);
  return out;
}

PlannerConfig apply_planner(const PlannerConfig& file, std::string_view name,
                            std::span<const std::pair<std::string, double>> overrides) {
  PlannerConfig out = file;
  if (!name.empty() && name != file.name) out = PlannerConfig{.name = std::string(name), .params = {}};
  for (const auto& [key, value] : overrides) {
    auto it = std::find_if(out.params.begin(), out.params.end(), [&](const auto& kv) { return kv.first == key; });
    if (it == out.params.end()) out.params.emplace_back(key, value);
    else it->second = value;
  }
  return out;
}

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
