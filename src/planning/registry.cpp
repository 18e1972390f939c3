#include "forage/planning/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <shared_mutex>
#include <span>
#include <string>

#include "forage/planning/apf.hpp"
#include "forage/planning/bfo.hpp"
#include "forage/planning/bug2.hpp"
#include "forage/planning/swbfo.hpp"
#include "forage/planning/tangentbug.hpp"

namespace forage {

namespace {

/// The registered planners. A deque, so that a name handed out as a string_view stays valid
/// when later planners are added.
struct Registry {
  std::shared_mutex mutex;
  std::deque<PlannerRegistration> entries;
};

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

void add(Registry& r, PlannerRegistration reg) {
  if (!valid_name(reg.name)) {
    throw InputError("planner.name", "a planner name must be 1 to 64 of [A-Za-z0-9_-], got '" + reg.name + "'");
  }
  if (!reg.describe || !reg.make) {
    throw InputError("planner.name", "planner '" + reg.name + "' is registered without describe or make");
  }
  for (const PlannerRegistration& e : r.entries) {
    if (e.name == reg.name) throw InputError("planner.name", "planner '" + reg.name + "' is already registered");
  }
  r.entries.push_back(std::move(reg));
}

Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;  // never destroyed: a plugin's planner may outlive static destruction order
    add(*made, planner_registration<ApfParams, ApfPlanner>(
                   "apf", "artificial potential field (Khatib 1986), the classical baseline", std::span(kApfParamTable)));
    add(*made, planner_registration<BfoParams, BfoPlanner>(
                   "bfo", "bacterial foraging with Gaussian costs, one robot, no memory", std::span(kBfoParamTable)));
    add(*made, planner_registration<SwbfoParams, SwbfoPlanner>(
                   "swbfo", "swarm bacterial foraging with shared virtual obstacles (Abdi 2020)",
                   std::span(kSwbfoParamTable)));
    add(*made, planner_registration<Bug2Params, Bug2Planner>(
                   "bug2", "Bug2 (Lumelsky and Stepanov 1987): the m-line and wall following",
                   std::span(kBug2ParamTable)));
    add(*made, planner_registration<TangentBugParams, TangentBugPlanner>(
                   "tangentbug", "TangentBug (Kamon, Rivlin and Rimon 1998): range-sensor bug with tangent points",
                   std::span(kTangentBugParamTable)));
    return made;
  }();
  return *r;
}

/// The registration of config's planner. The reference stays valid: entries are never removed.
const PlannerRegistration& find(std::string_view name) {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  for (const PlannerRegistration& e : r.entries) {
    if (e.name == name) return e;
  }
  std::string known;
  for (const PlannerRegistration& e : r.entries) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError("planner.name", "unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace

void register_planner(PlannerRegistration registration) {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  add(r, std::move(registration));
}

std::string planner_summary(std::string_view name) { return find(name).summary; }

std::vector<std::string_view> planner_names() {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  std::vector<std::string_view> names;
  for (const PlannerRegistration& e : r.entries) names.push_back(e.name);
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
  std::vector<ParamInfo> out = find(config.name).describe(config, scale);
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
  return find(config.name).make(config, context);
}

}  // namespace forage
