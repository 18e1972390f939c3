#pragma once
// Reading a planner's *Params struct from the name/value pairs of a PlannerConfig, with one
// table per planner that names each key, its member, unit and admissible range, and, for a
// length, a time or a speed, the rule that derives its default from the robot and its sensor
// (planning/scale.hpp). Unknown keys and out-of-range values throw InputError naming
// "planner.<key>".

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "forage/error.hpp"
#include "forage/planning/scale.hpp"
#include "forage/world/scenario.hpp"

namespace forage {

/// The upper end of a range that has none.
inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

/// The scale of a scenario's robots.
inline Scale scale_of(const Scenario& s) {
  return {.radius = s.robot.radius,
          .wheel_base = s.robot.wheel_base,
          .max_speed = s.robot.max_wheel_speed,
          .max_accel = s.robot.max_wheel_accel,
          .sensor_range = s.sensor.range,
          .dt = s.sim.dt};
}

/// A default derived from the scale.
using DeriveRule = double (*)(const Scale&);

template <class P>
struct ParamSpec {
  std::string_view key;
  double P::*member;
  double lo;                     ///< smallest admissible value
  double hi;                     ///< largest admissible value
  bool lo_open = false;          ///< true: the value must be > lo rather than >= lo
  std::string_view unit = "-";   ///< SI unit of the value ("-": none)
  std::string_view doc = "";     ///< what it is, in a few words
  std::string_view rule = "";    ///< the derivation of the default, as the docs state it ("" = a fixed default)
  DeriveRule derive = nullptr;   ///< the default from the scale; none = the struct's own default
};

/// A derived planner's table: its base's entries (their members converted to the derived
/// type) followed by its own.
template <class D, class B, std::size_t N, std::size_t M>
constexpr std::array<ParamSpec<D>, N + M> extend_table(const ParamSpec<B> (&base)[N], const ParamSpec<D> (&extra)[M]) {
  std::array<ParamSpec<D>, N + M> out{};
  for (std::size_t i = 0; i < N; ++i) {
    const ParamSpec<B>& b = base[i];
    out[i] = {b.key, static_cast<double D::*>(b.member), b.lo, b.hi, b.lo_open, b.unit, b.doc, b.rule, b.derive};
  }
  for (std::size_t j = 0; j < M; ++j) out[N + j] = extra[j];
  return out;
}

/// The table with the default rule of one key replaced (a derived planner that wants another
/// default than its base's).
template <class P, std::size_t N>
constexpr std::array<ParamSpec<P>, N> with_rule(std::array<ParamSpec<P>, N> table, std::string_view key,
                                                std::string_view rule, DeriveRule derive) {
  for (auto& s : table) {
    if (s.key == key) {
      s.rule = rule;
      s.derive = derive;
    }
  }
  return table;
}

/// A number as a message shows it: the shortest text that reads back as v ("1e+300", "0.05"),
/// not std::to_string's 309 digits or its "0.000000".
inline std::string param_number(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

/// The defaults of a planner for a robot: the struct's own, with every derived one resolved.
template <class P>
P default_params(std::span<const ParamSpec<P>> table, const Scale& scale) {
  P params{};
  // A planner without parameters (an empty struct) has no member to set, and its table is empty:
  // skipping the loop outright also spares g++'s -Warray-bounds, which cannot see that.
  if constexpr (!std::is_empty_v<P>) {
    for (const auto& s : table) {
      if (s.derive != nullptr) params.*(s.member) = s.derive(scale);
    }
  }
  return params;
}

/// Throws InputError (field "planner.<key>") naming the known keys: key is none of them.
[[noreturn]] inline void throw_unknown_param(const std::string& key, const std::string& planner,
                                             const std::string& known) {
  throw InputError("planner." + key,
                   "unknown parameter '" + key + "' for planner '" + planner + "' (known: " + known + ")");
}

/// Throws InputError (field "planner.<key>") unless value is finite and within the range.
inline void check_param_value(const std::string& key, double value, double lo, double hi, bool lo_open) {
  const std::string field = "planner." + key;
  if (!std::isfinite(value)) throw InputError(field, "must be a finite number");
  const bool low = lo_open ? !(value > lo) : value < lo;
  if (low || value > hi) {
    throw InputError(field, "must be " + std::string(lo_open ? "> " : ">= ") + param_number(lo) +
                                (std::isinf(hi) ? "" : " and <= " + param_number(hi)) + ", got " +
                                param_number(value));
  }
}

template <class P>
P read_params(const PlannerConfig& config, std::span<const ParamSpec<P>> table, const Scale& scale = {}) {
  P params = default_params(table, scale);
  for (const auto& [key, value] : config.params) {
    if (key == "name") continue;
    const ParamSpec<P>* spec = nullptr;
    for (const auto& s : table) {
      if (s.key == key) spec = &s;
    }
    if (spec == nullptr) {
      std::string known;
      for (const auto& s : table) known += (known.empty() ? "" : ", ") + std::string(s.key);
      throw_unknown_param(key, config.name, known);
    }
    check_param_value(key, value, spec->lo, spec->hi, spec->lo_open);
    if constexpr (!std::is_empty_v<P>) params.*(spec->member) = value;
  }
  return params;
}

/// One parameter of a planner as `forage params` lists it, its default resolved for a robot.
struct ParamInfo {
  std::string key;
  std::string unit;
  double lo = 0.0;
  double hi = kNoLimit;
  bool lo_open = false;
  std::string doc;
  std::string rule;      ///< "" for a fixed default
  double value = 0.0;    ///< the default for the scale asked for, or the value given
  bool given = false;    ///< value came from the planner's configuration, not its default
};

template <class P>
std::vector<ParamInfo> describe_params(std::span<const ParamSpec<P>> table, const PlannerConfig& config,
                                       const Scale& scale) {
  const P resolved = read_params(config, table, scale);
  std::vector<ParamInfo> out;
  if constexpr (!std::is_empty_v<P>) {
    for (const auto& s : table) {
      bool given = false;
      for (const auto& kv : config.params) given = given || kv.first == s.key;
      out.push_back({std::string(s.key), std::string(s.unit), s.lo, s.hi, s.lo_open, std::string(s.doc),
                     std::string(s.rule), resolved.*(s.member), given});
    }
  }
  return out;
}

}  // namespace forage
