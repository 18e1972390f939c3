#pragma once
// The pieces of the _forage extension module, one function per part, and the one conversion
// they all share: a Vec2 is a Python tuple (x, y), and any sequence of two numbers is a Vec2.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "forage/geometry/vec2.hpp"
#include "forage/world/scenario.hpp"

namespace pybind11::detail {

template <>
struct type_caster<forage::Vec2> {
  PYBIND11_TYPE_CASTER(forage::Vec2, const_name("tuple[float, float]"));

  bool load(handle src, bool convert) {
    if (!src || !isinstance<sequence>(src) || isinstance<str>(src)) return false;
    const auto seq = reinterpret_borrow<sequence>(src);
    if (seq.size() != 2) return false;
    make_caster<double> x;
    make_caster<double> y;
    if (!x.load(seq[0], convert) || !y.load(seq[1], convert)) return false;
    value = {cast_op<double>(x), cast_op<double>(y)};
    return true;
  }

  static handle cast(forage::Vec2 v, return_value_policy, handle) {
    return make_tuple(v.x, v.y).release();
  }
};

}  // namespace pybind11::detail

// Lists the scenario holds are bound as Python lists that edit the scenario in place
// (scenario.obstacles.append(...)), not as copies.
PYBIND11_MAKE_OPAQUE(std::vector<forage::Obstacle>)
PYBIND11_MAKE_OPAQUE(std::vector<forage::RobotSpec>)

namespace forage::python {

/// forage.ScenarioError: what the CLI reports as bad input, with the same one-line message.
pybind11::object& scenario_error_type();

void bind_scenario(pybind11::module_& m);
void bind_planner(pybind11::module_& m);
void bind_run(pybind11::module_& m);

}  // namespace forage::python
