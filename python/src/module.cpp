// forage._forage: the compiled half of the forage package (python/forage/__init__.py is the
// other). Bad input of any kind the library reports (InputError, the loader's ScenarioError)
// becomes forage.ScenarioError with the line the CLI prints; every other C++ exception becomes
// a Python exception too (pybind11's translation), never a crash of the interpreter.

#include "bindings.hpp"
#include "forage/error.hpp"
#include "forage/io/scenario_loader.hpp"

namespace py = pybind11;

namespace forage::python {

py::object& scenario_error_type() {
  // Never destroyed: a reference dropped at static destruction would outlive the interpreter.
  static auto* type = new py::object();
  return *type;
}

namespace {

void set_scenario_error(const std::string& message, const std::string& field) {
  py::object error = scenario_error_type()(forage::printable_line(message));
  error.attr("field") = field;
  PyErr_SetObject(scenario_error_type().ptr(), error.ptr());
}

}  // namespace

}  // namespace forage::python

PYBIND11_MODULE(_forage, m) {
  using namespace forage::python;
  m.doc() = "forage's C++ library: scenarios, runs, benches and planners written in Python";

  scenario_error_type() = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("forage.ScenarioError",
                                "Bad input: a scenario, a planner or a parameter. str() is the line the CLI prints; "
                                "field is the key path of the bad value.",
                                PyExc_ValueError, nullptr));
  m.attr("ScenarioError") = scenario_error_type();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const forage::io::ScenarioError& e) {
      set_scenario_error(e.what(), e.field());
    } catch (const forage::InputError& e) {
      // The loader's errors name their field in the line; the library's name it apart.
      const std::string what = e.what();
      const bool named = e.field().empty() || what.rfind(e.field(), 0) == 0;
      set_scenario_error(named ? what : e.field() + ": " + what, e.field());
    }
  });

  bind_scenario(m);
  bind_planner(m);
  bind_run(m);
}
