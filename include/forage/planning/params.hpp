#pragma once
// Reading a planner's *Params struct from the name/value pairs of a PlannerConfig, with one
// table per planner that names each key, its member and its admissible range. Unknown keys and
// out-of-range values throw InputError naming "planner.<key>".

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "forage/error.hpp"
#include "forage/world/scenario.hpp"

namespace forage {

/// The upper end of a range that has none.
inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

template <class P>
struct ParamSpec {
  std::string_view key;
  double P::*member;
  double lo;             ///< smallest admissible value
  double hi;             ///< largest admissible value
  bool lo_open = false;  ///< true: the value must be > lo rather than >= lo
};

/// A derived planner's table: its base's entries (their members converted to the derived
/// type) followed by its own.
template <class D, class B, std::size_t N, std::size_t M>
constexpr std::array<ParamSpec<D>, N + M> extend_table(const ParamSpec<B> (&base)[N], const ParamSpec<D> (&extra)[M]) {
  std::array<ParamSpec<D>, N + M> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = {base[i].key, static_cast<double D::*>(base[i].member), base[i].lo, base[i].hi, base[i].lo_open};
  }
  for (std::size_t j = 0; j < M; ++j) out[N + j] = extra[j];
  return out;
}

template <class P>
P read_params(const PlannerConfig& config, std::span<const ParamSpec<P>> table) {
  P params{};
  for (const auto& [key, value] : config.params) {
    if (key == "name") continue;
    const ParamSpec<P>* spec = nullptr;
    for (const auto& s : table) {
      if (s.key == key) spec = &s;
    }
    const std::string field = "planner." + key;
    if (spec == nullptr) {
      std::string known;
      for (const auto& s : table) known += (known.empty() ? "" : ", ") + std::string(s.key);
      throw InputError(field, "unknown parameter '" + key + "' for planner '" + config.name +
                                  "' (known: " + known + ")");
    }
    if (!std::isfinite(value)) throw InputError(field, "must be a finite number");
    const bool low = spec->lo_open ? !(value > spec->lo) : value < spec->lo;
    if (low || value > spec->hi) {
      // Shortest text that reads back as v ("1e+300", "1e-07"), not std::to_string's 309 digits
      // or its "0.000000".
      auto num = [](double v) {
        char buf[32];
        const auto result = std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, result.ptr);
      };
      throw InputError(field, "must be " + std::string(spec->lo_open ? "> " : ">= ") + num(spec->lo) +
                                  (std::isinf(spec->hi) ? "" : " and <= " + num(spec->hi)) + ", got " +
                                  num(value));
    }
    params.*(spec->member) = value;
  }
  return params;
}

}  // namespace forage
