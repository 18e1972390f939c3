// Scenarios from Python: loaded from a file or YAML text, edited field by field (robots,
// obstacles, planner parameters), written back as YAML. The classes are the library's plain
// data; nested structs and lists are returned by reference, so `s.robot.radius = 0.3` and
// `s.obstacles.append(...)` change the scenario itself.

#include <pybind11/numpy.h>
#include <pybind11/stl_bind.h>

#include <algorithm>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/io/scenario_writer.hpp"
#include "forage/planning/params.hpp"

namespace py = pybind11;

namespace forage::python {

namespace {

py::dict params_dict(const PlannerConfig& c) {
  py::dict d;
  for (const auto& [key, value] : c.params) d[py::str(key)] = value;
  return d;
}

void set_param(PlannerConfig& c, const std::string& key, double value) {
  for (auto& kv : c.params) {
    if (kv.first == key) {
      kv.second = value;
      return;
    }
  }
  c.params.emplace_back(key, value);
}

std::string vec_text(Vec2 v) { return "(" + param_number(v.x) + ", " + param_number(v.y) + ")"; }

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<Circle>(m, "Circle")
      .def(py::init([](Vec2 center, double radius) { return Circle{center, radius}; }), py::arg("center"),
           py::arg("radius"))
      .def_readwrite("center", &Circle::center)
      .def_readwrite("radius", &Circle::radius)
      .def("__repr__", [](const Circle& c) { return "Circle(" + vec_text(c.center) + ", " + param_number(c.radius) + ")"; });
  py::class_<Wall>(m, "Wall", "A thick polyline: its centre line and full width.")
      .def(py::init([](std::vector<Vec2> points, double thickness) { return Wall{std::move(points), thickness}; }),
           py::arg("points"), py::arg("thickness") = 1.0)
      .def_readwrite("points", &Wall::points)
      .def_readwrite("thickness", &Wall::thickness)
      .def("__repr__", [](const Wall& w) { return "Wall(" + std::to_string(w.points.size()) + " points)"; });
  py::class_<Polygon>(m, "Polygon")
      .def(py::init([](std::vector<Vec2> points) { return Polygon{std::move(points)}; }), py::arg("points"))
      .def_readwrite("points", &Polygon::points)
      .def("__repr__", [](const Polygon& p) { return "Polygon(" + std::to_string(p.points.size()) + " points)"; });
  py::class_<Grid>(m, "Grid", "An occupancy grid read from a map file; read-only from Python.")
      .def_readonly("origin", &Grid::origin)
      .def_property_readonly("resolution", [](const Grid& g) { return g.data->resolution; })
      .def_property_readonly("width", [](const Grid& g) { return g.data->width; })
      .def_property_readonly("height", [](const Grid& g) { return g.data->height; })
      .def_property_readonly("blocked", [](const Grid& g) {
        // Rows bottom up, as the grid stores them.
        py::array_t<std::uint8_t> a(std::vector<py::ssize_t>{g.data->height, g.data->width});
        std::copy(g.data->blocked.begin(), g.data->blocked.end(), a.mutable_data());
        return a;
      });

  py::class_<Obstacle>(m, "Obstacle")
      .def(py::init([](Shape shape, Vec2 velocity) { return Obstacle{std::move(shape), velocity}; }), py::arg("shape"),
           py::arg("velocity") = Vec2{})
      .def_readwrite("shape", &Obstacle::shape)
      .def_readwrite("velocity", &Obstacle::velocity)
      .def("__repr__", [](const Obstacle& o) {
        return "Obstacle(" + std::string(py::repr(py::cast(o.shape))) + ", velocity=" + vec_text(o.velocity) + ")";
      });
  py::bind_vector<std::vector<Obstacle>>(m, "ObstacleList");

  py::class_<RobotSpec>(m, "Robot")
      .def(py::init([](std::string name, Vec2 start, std::optional<double> yaw, std::optional<Vec2> goal) {
             return RobotSpec{std::move(name), start, yaw, goal};
           }),
           py::arg("name"), py::arg("start"), py::arg("yaw") = py::none(), py::arg("goal") = py::none())
      .def_readwrite("name", &RobotSpec::name)
      .def_readwrite("start", &RobotSpec::start)
      .def_readwrite("yaw", &RobotSpec::yaw, "[rad]; None = facing the goal")
      .def_readwrite("goal", &RobotSpec::goal, "None = the scenario's goal")
      .def("__repr__", [](const RobotSpec& r) { return "Robot(" + r.name + ", start=" + vec_text(r.start) + ")"; });
  py::bind_vector<std::vector<RobotSpec>>(m, "RobotList");

  py::class_<RobotParams>(m, "RobotParams")
      .def_readwrite("radius", &RobotParams::radius)
      .def_readwrite("wheel_base", &RobotParams::wheel_base)
      .def_readwrite("max_wheel_speed", &RobotParams::max_wheel_speed)
      .def_readwrite("max_wheel_accel", &RobotParams::max_wheel_accel);
  py::class_<SensorParams>(m, "SensorParams").def_readwrite("range", &SensorParams::range);
  py::class_<SwarmParams>(m, "SwarmParams")
      .def_readwrite("share", &SwarmParams::share)
      .def_readwrite("comm_range", &SwarmParams::comm_range)
      .def_readwrite("latency", &SwarmParams::latency);
  py::class_<SimParams>(m, "SimParams")
      .def_readwrite("dt", &SimParams::dt)
      .def_readwrite("max_time", &SimParams::max_time)
      .def_readwrite("goal_tolerance", &SimParams::goal_tolerance)
      .def_readwrite("seed", &SimParams::seed);

  py::class_<PlannerConfig>(m, "PlannerConfig", "A planner by name and its parameters by key; indexable by key.")
      .def_readwrite("name", &PlannerConfig::name)
      .def_property(
          "params", params_dict,
          [](PlannerConfig& c, const py::dict& p) {
            std::vector<std::pair<std::string, double>> params;  // in the dict's order
            for (const auto& [key, value] : p) params.emplace_back(key.cast<std::string>(), value.cast<double>());
            c.params = std::move(params);
          })
      .def("__getitem__",
           [](const PlannerConfig& c, const std::string& key) {
             for (const auto& [k, v] : c.params) {
               if (k == key) return v;
             }
             throw py::key_error(key);
           })
      .def("__setitem__", set_param)
      .def("__delitem__",
           [](PlannerConfig& c, const std::string& key) {
             const auto n = std::erase_if(c.params, [&](const auto& kv) { return kv.first == key; });
             if (n == 0) throw py::key_error(key);
           })
      .def("__repr__", [](const PlannerConfig& c) {
        return "PlannerConfig(" + c.name + ", " + std::string(py::repr(params_dict(c))) + ")";
      });

  py::class_<Scenario>(m, "Scenario", py::dynamic_attr())
      .def(py::init<>())
      .def_static(
          "from_yaml", [](const std::string& text, const std::string& file) { return io::parse_scenario(text, file); },
          py::arg("text"), py::arg("file") = "<string>",
          "Parses and validates scenario YAML (docs/scenario_format.md); file names it in messages.")
      .def("to_yaml", [](const Scenario& s) { return io::scenario_yaml(s); })
      .def("validate", [](const Scenario& s) { validate(s); },
           "Raises ScenarioError naming the first bad field. run() validates too.")
      .def("copy", [](const Scenario& s) { return s; })
      .def("__copy__", [](const Scenario& s) { return s; })
      .def("__deepcopy__", [](const Scenario& s, const py::dict&) { return s; })
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("description", &Scenario::description)
      .def_property(
          "bounds", [](const Scenario& s) { return std::pair(s.bounds.min, s.bounds.max); },
          [](Scenario& s, std::pair<Vec2, Vec2> b) { s.bounds = {b.first, b.second}; }, "((xmin, ymin), (xmax, ymax))")
      .def_readwrite("goal", &Scenario::goal)
      .def_readwrite("obstacles", &Scenario::obstacles)
      .def_readwrite("robots", &Scenario::robots)
      .def_readwrite("robot", &Scenario::robot)
      .def_readwrite("sensor", &Scenario::sensor)
      .def_readwrite("planner", &Scenario::planner)
      .def_readwrite("swarm", &Scenario::swarm)
      .def_readwrite("sim", &Scenario::sim)
      .def("__repr__", [](const Scenario& s) {
        return "Scenario(" + s.name + ": " + std::to_string(s.robots.size()) + " robots, " +
               std::to_string(s.obstacles.size()) + " obstacles, planner " + s.planner.name + ")";
      });

  m.def("load_scenario", [](const std::string& path) { return io::load_scenario(path); }, py::arg("path"),
        "Reads and validates a scenario file; raises ScenarioError as `forage validate` reports it.");
}

}  // namespace forage::python
