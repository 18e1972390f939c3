// Planners written in Python. A registered Python class becomes a PlannerRegistration whose
// factory builds one instance per robot and whose LocalPlanner adapter calls its step() with a
// copy of the observation, under the GIL: the simulation and the bench may call it from any
// thread (the bench's TBB workers), with the GIL released by the caller. A Python exception in
// step() or in the constructor leaves the run as error_already_set, which pybind11 raises
// again in the calling Python thread.

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "forage/planning/params.hpp"
#include "forage/planning/registry.hpp"

namespace py = pybind11;

namespace forage::python {

namespace {

/// One sensed obstacle as a Python planner sees it: values only, so that it may keep it.
struct SensedView {
  std::string_view kind;  // "obstacle", "robot", "boundary"
  std::uint32_t id = 0;
  Vec2 point;             ///< closest surface point to the robot's centre [m]
  double distance = 0.0;  ///< signed distance from the centre to it [m]
  Vec2 velocity;          ///< [m/s]
};

/// The observation of one tick, copied: the C++ one points into the simulation's storage,
/// which a Python planner could otherwise keep past the tick.
struct ObservationView {
  double t = 0.0;
  Vec2 position;
  double yaw = 0.0;
  Vec2 velocity;
  Vec2 wheel_speeds;
  Vec2 goal;
  double robot_radius = 0.0;
  double sensor_range = 0.0;
  std::vector<SensedView> obstacles;
  std::vector<VirtualObstacle> virtual_obstacles;
};

std::string_view kind_name(SensedKind k) {
  switch (k) {
    case SensedKind::Obstacle: return "obstacle";
    case SensedKind::Robot: return "robot";
    case SensedKind::Boundary: return "boundary";
  }
  return "obstacle";
}

ObservationView view_of(const Observation& obs) {
  ObservationView v{.t = obs.t,
                    .position = obs.pose.position,
                    .yaw = obs.pose.yaw,
                    .velocity = obs.velocity,
                    .wheel_speeds = obs.wheel_speeds,
                    .goal = obs.goal,
                    .robot_radius = obs.robot_radius,
                    .sensor_range = obs.sensor_range,
                    .obstacles = {},
                    .virtual_obstacles = {obs.virtual_obstacles.begin(), obs.virtual_obstacles.end()}};
  v.obstacles.reserve(obs.obstacles.size());
  for (const SensedObstacle& o : obs.obstacles) {
    v.obstacles.push_back({kind_name(o.kind), o.id, o.surface.point, o.surface.distance, o.velocity});
  }
  return v;
}

/// What a Python planner's step() may return besides a bare target (x, y).
struct PyPlanStep {
  std::optional<Vec2> target;
  double max_speed = 1e9;
  std::optional<Vec2> wheel_speeds;
  std::string status = "moving";
  std::string mode = "move";
  bool local_minimum = false;
  std::vector<Vec2> virtual_obstacle_centers;
  std::vector<double> virtual_obstacle_radii;
};

/// Trace samples keep the mode as a string_view of static storage (a CSV column): a Python
/// planner's modes are interned here. They are few by nature; a bound keeps a planner that
/// makes a new one every tick from growing memory without end.
constexpr std::size_t kMaxModes = 256;

std::string_view intern_mode(const std::string& mode) {
  static std::mutex lock;
  static std::set<std::string, std::less<>> modes;
  if (mode.empty() || mode.size() > 32 ||
      mode.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos) {
    throw py::value_error("PlanStep.mode must be 1 to 32 of [A-Za-z0-9_-], got '" + printable_line(mode) + "'");
  }
  const std::lock_guard<std::mutex> guard(lock);
  if (const auto it = modes.find(mode); it != modes.end()) return *it;
  if (modes.size() >= kMaxModes) throw py::value_error("more than 256 distinct PlanStep modes");
  return *modes.insert(mode).first;
}

Vec2 finite(Vec2 v, const char* what) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw py::value_error(std::string(what) + " is not finite");
  return v;
}

PlanStep to_plan_step(const py::handle& r, const Observation& obs) {
  PlanStep s;
  if (!py::isinstance<PyPlanStep>(r)) {
    try {
      s.target = finite(r.cast<Vec2>(), "the target step() returned");
    } catch (const py::cast_error&) {
      throw py::type_error("step() must return a target (x, y) or a forage.PlanStep, got " +
                           std::string(py::str(py::type::handle_of(r).attr("__name__"))));
    }
    return s;
  }
  const auto& p = r.cast<const PyPlanStep&>();
  if (!p.target && !p.wheel_speeds) throw py::value_error("PlanStep has neither a target nor wheel_speeds");
  s.target = p.target ? finite(*p.target, "PlanStep.target") : obs.pose.position;
  if (p.wheel_speeds) s.wheel_speeds = finite(*p.wheel_speeds, "PlanStep.wheel_speeds");
  if (std::isnan(p.max_speed) || p.max_speed < 0.0) throw py::value_error("PlanStep.max_speed must be >= 0");
  s.max_speed = p.max_speed;
  if (p.status == "moving") {
    s.status = PlanStatus::Moving;
  } else if (p.status == "stuck") {
    s.status = PlanStatus::Stuck;
  } else if (p.status == "unreachable") {
    s.status = PlanStatus::Unreachable;
  } else {
    throw py::value_error("PlanStep.status must be moving, stuck or unreachable, got '" + printable_line(p.status) + "'");
  }
  s.mode = intern_mode(p.mode);
  s.local_minimum = p.local_minimum;
  for (std::size_t k = 0; k < p.virtual_obstacle_centers.size(); ++k) {
    const double radius = p.virtual_obstacle_radii[k];
    if (!(radius > 0.0) || !std::isfinite(radius)) throw py::value_error("a virtual obstacle's radius must be > 0");
    s.proposed.push_back({finite(p.virtual_obstacle_centers[k], "a virtual obstacle's centre"), radius, 0, obs.t});
  }
  return s;
}

class PythonPlanner final : public LocalPlanner {
 public:
  PythonPlanner(std::string_view name, py::object instance)
      : name_(name), instance_(std::move(instance)), step_(instance_.attr("step")),
        finished_(py::getattr(instance_, "finished", py::none())) {}
  ~PythonPlanner() override {
    // The run may end on any thread, with or without the GIL.
    py::gil_scoped_acquire gil;
    step_ = py::object();
    finished_ = py::object();
    instance_ = py::object();
  }
  PythonPlanner(const PythonPlanner&) = delete;
  PythonPlanner& operator=(const PythonPlanner&) = delete;

  std::string_view name() const override { return name_; }

  PlanStep step(const Observation& obs) override {
    py::gil_scoped_acquire gil;
    const py::object r = step_(view_of(obs));
    PlanStep s = to_plan_step(r, obs);
    for (VirtualObstacle& v : s.proposed) v.robot = robot_;
    return s;
  }

  void finished() override {
    py::gil_scoped_acquire gil;
    if (!finished_.is_none()) finished_();
  }

  void set_robot(std::uint32_t robot) { robot_ = robot; }

 private:
  std::string_view name_;  // the registry's copy, never removed
  py::object instance_;
  py::object step_;
  py::object finished_;  // the instance's finished(), None when it has none
  std::uint32_t robot_ = 0;
};

/// One parameter of a Python planner: a fixed default and a range.
struct PyParam {
  std::string key;
  double value = 0.0;
  double lo = -kNoLimit;
  double hi = kNoLimit;
  bool lo_open = false;
  std::string unit = "-";
  std::string doc;
};

void register_python_planner(const std::string& name, const py::object& cls, std::vector<PyParam> params,
                             const std::string& summary) {
  for (const PyParam& p : params) check_param_value(p.key, p.value, p.lo, p.hi, p.lo_open);
  // The registry lives as long as the process: the class stays referenced for as long (a
  // reference dropped at static destruction would run after the interpreter has gone).
  const py::handle klass = cls.inc_ref();
  auto table = std::make_shared<const std::vector<PyParam>>(std::move(params));
  PlannerRegistration reg{
      .name = name,
      .summary = summary,
      .describe =
          [table](const PlannerConfig& c, const Scale&) {
            std::vector<ParamInfo> out;
            for (const PyParam& p : *table) {
              out.push_back({p.key, p.unit, p.lo, p.hi, p.lo_open, p.doc, "", p.value, false});
            }
            std::string known;
            for (const PyParam& p : *table) known += (known.empty() ? "" : ", ") + p.key;
            for (const auto& [key, value] : c.params) {
              if (key == "name") continue;
              auto it = std::find_if(out.begin(), out.end(), [&](const ParamInfo& i) { return i.key == key; });
              if (it == out.end()) throw_unknown_param(key, c.name, known);
              check_param_value(key, value, it->lo, it->hi, it->lo_open);
              it->value = value;
              it->given = true;
            }
            return out;
          },
      .make = nullptr};
  reg.make = [describe = reg.describe, klass](const PlannerConfig& c,
                                              const PlannerContext& ctx) -> std::unique_ptr<LocalPlanner> {
    const std::vector<ParamInfo> resolved = describe(c, ctx.scale);
    py::gil_scoped_acquire gil;
    py::dict values;
    for (const ParamInfo& p : resolved) values[py::str(p.key)] = p.value;
    const py::object instance = klass(values, ctx);
    auto planner = std::make_unique<PythonPlanner>(c.name, instance);
    planner->set_robot(ctx.robot_index);
    return planner;
  };
  const py::gil_scoped_release release;  // the registry's lock is never waited for under the GIL
  register_planner(std::move(reg));
}

}  // namespace

void bind_planner(py::module_& m) {
  py::class_<Scale>(m, "Scale", "The robot, its sensor and the tick, which a planner's defaults derive from.")
      .def_readonly("radius", &Scale::radius)
      .def_readonly("wheel_base", &Scale::wheel_base)
      .def_readonly("max_speed", &Scale::max_speed)
      .def_readonly("max_accel", &Scale::max_accel)
      .def_readonly("sensor_range", &Scale::sensor_range)
      .def_readonly("dt", &Scale::dt)
      .def("body", &Scale::body, "one body diameter [m]: the length unit of the defaults")
      .def("body_time", &Scale::body_time, "the time to drive one body diameter at top speed [s]")
      .def("__repr__", [](const Scale& s) {
        return "Scale(radius=" + param_number(s.radius) + ", max_speed=" + param_number(s.max_speed) +
               ", sensor_range=" + param_number(s.sensor_range) + ", dt=" + param_number(s.dt) + ")";
      });

  py::class_<PlannerContext>(m, "PlannerContext", "What one robot's planner is built from besides its parameters.")
      .def_readonly("robot_index", &PlannerContext::robot_index)
      .def_readonly("scale", &PlannerContext::scale)
      .def_readonly("seed", &PlannerContext::seed, "already mixed with the robot index")
      .def_property_readonly("bounds", [](const PlannerContext& c) { return std::pair(c.bounds.min, c.bounds.max); });

  py::class_<SensedView>(m, "SensedObstacle", "One obstacle the sensor saw: its closest surface point.")
      .def_property_readonly("kind", [](const SensedView& s) { return std::string(s.kind); })
      .def_readonly("id", &SensedView::id)
      .def_readonly("point", &SensedView::point)
      .def_readonly("distance", &SensedView::distance)
      .def_readonly("velocity", &SensedView::velocity)
      .def("__repr__", [](const SensedView& s) {
        return "SensedObstacle(" + std::string(s.kind) + " " + std::to_string(s.id) +
               ", distance=" + param_number(s.distance) + ")";
      });

  py::class_<VirtualObstacle>(m, "VirtualObstacle")
      .def_readonly("center", &VirtualObstacle::center)
      .def_readonly("radius", &VirtualObstacle::radius)
      .def_readonly("robot", &VirtualObstacle::robot)
      .def_readonly("t", &VirtualObstacle::t);

  py::class_<ObservationView>(m, "Observation", "What a planner gets each tick; a copy it may keep.")
      .def_readonly("t", &ObservationView::t)
      .def_readonly("position", &ObservationView::position)
      .def_readonly("yaw", &ObservationView::yaw)
      .def_readonly("velocity", &ObservationView::velocity)
      .def_readonly("wheel_speeds", &ObservationView::wheel_speeds)
      .def_readonly("goal", &ObservationView::goal)
      .def_readonly("robot_radius", &ObservationView::robot_radius)
      .def_readonly("sensor_range", &ObservationView::sensor_range)
      .def_readonly("obstacles", &ObservationView::obstacles)
      .def_readonly("virtual_obstacles", &ObservationView::virtual_obstacles);

  py::class_<PyPlanStep>(m, "PlanStep", "What step() returns when a bare target (x, y) does not say enough.")
      .def(py::init([](std::optional<Vec2> target, double max_speed, std::optional<Vec2> wheel_speeds,
                       std::string status, std::string mode, bool local_minimum,
                       std::vector<std::tuple<double, double, double>> virtual_obstacles) {
             PyPlanStep s{.target = target, .max_speed = max_speed, .wheel_speeds = wheel_speeds,
                          .status = std::move(status), .mode = std::move(mode), .local_minimum = local_minimum,
                          .virtual_obstacle_centers = {}, .virtual_obstacle_radii = {}};
             for (const auto& [x, y, r] : virtual_obstacles) {
               s.virtual_obstacle_centers.push_back({x, y});
               s.virtual_obstacle_radii.push_back(r);
             }
             return s;
           }),
           py::kw_only(), py::arg("target") = py::none(), py::arg("max_speed") = 1e9,
           py::arg("wheel_speeds") = py::none(), py::arg("status") = "moving", py::arg("mode") = "move",
           py::arg("local_minimum") = false,
           py::arg("virtual_obstacles") = std::vector<std::tuple<double, double, double>>{})
      .def_readwrite("target", &PyPlanStep::target)
      .def_readwrite("max_speed", &PyPlanStep::max_speed)
      .def_readwrite("wheel_speeds", &PyPlanStep::wheel_speeds)
      .def_readwrite("status", &PyPlanStep::status)
      .def_readwrite("mode", &PyPlanStep::mode)
      .def_readwrite("local_minimum", &PyPlanStep::local_minimum);

  py::class_<PyParam>(m, "_Param")
      .def(py::init<>())
      .def_readwrite("key", &PyParam::key)
      .def_readwrite("value", &PyParam::value)
      .def_readwrite("lo", &PyParam::lo)
      .def_readwrite("hi", &PyParam::hi)
      .def_readwrite("lo_open", &PyParam::lo_open)
      .def_readwrite("unit", &PyParam::unit)
      .def_readwrite("doc", &PyParam::doc);

  m.def("_register_planner", &register_python_planner, py::arg("name"), py::arg("cls"), py::arg("params"),
        py::arg("summary"));
  m.def("planners", [] {
    std::vector<std::string> names;
    for (std::string_view n : planner_names()) names.emplace_back(n);
    return names;
  }, "Every planner's name: the built-ins, then the registered ones.");
}

}  // namespace forage::python
