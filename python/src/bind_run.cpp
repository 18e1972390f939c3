// Runs and benches from Python, with the GIL released while the C++ side works, so that other
// Python threads (another run, say) go on meanwhile. A run's trace comes back as columns
// (numpy arrays) that forage/__init__.py assembles into structured arrays and DataFrames.

#include <pybind11/numpy.h>

#include <chrono>
#include <ctime>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "forage/io/bench.hpp"
#include "forage/io/cpu_time.hpp"
#include "forage/io/parallel_executor.hpp"
#include "forage/io/provenance.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/sim/simulation.hpp"

namespace py = pybind11;

namespace forage::python {

namespace {

/// Seconds on the monotonic clock: when the C++ side of a run began and ended, so that a test
/// can see two runs overlap.
double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// One run: the scenario as run, its trace and summary, and when it ran.
struct RunResult {
  Scenario scenario;
  Trace trace;
  RunSummary summary;
  double started = 0.0;   ///< monotonic [s]
  double finished = 0.0;  ///< monotonic [s]
};

RunResult run(const Scenario& scenario, const std::string& planner, std::optional<std::uint64_t> seed,
              const std::vector<std::pair<std::string, double>>& params, std::optional<bool> share,
              const std::string& sensor, const std::string& file, std::optional<std::size_t> record_every,
              int threads) {
  const io::RunOverrides overrides{.planner = planner,
                                   .params = params,
                                   .seed = seed,
                                   .share = share,
                                   .sensor = sensor,
                                   .planner_label = "planner",
                                   .param_label = "params.",
                                   .sensor_label = "sensor"};
  RunResult r;
  const py::gil_scoped_release release;
  r.scenario = io::with_overrides(scenario, overrides, file);
  r.started = monotonic_seconds();
  // On one thread, the CPU time of this thread, whatever other Python threads do; on more, the
  // process's, which then counts theirs too.
  const auto cpu = threads == 1 ? io::thread_cpu_seconds : io::process_cpu_seconds;
  const double cpu0 = cpu();
  {
    const auto executor = threads == 1 ? nullptr : io::make_parallel_executor(threads);
    Simulation sim(r.scenario, nullptr,
                   {.executor = executor.get(), .record_every = record_every});
    r.trace = sim.run();
  }
  r.summary = summarize(r.scenario, r.trace, cpu() - cpu0);
  r.finished = monotonic_seconds();
  return r;
}

/// One robot's samples as columns, the mode as codes into the list of mode names.
py::dict trajectory_columns(const RobotTrace& rt) {
  const auto n = static_cast<py::ssize_t>(rt.samples.size());
  py::array_t<double> t(n), x(n), y(n), yaw(n), vl(n), vr(n);
  py::array_t<std::uint16_t> code(n);
  std::map<std::string_view, std::uint16_t> codes;
  py::list names;
  for (py::ssize_t k = 0; k < n; ++k) {
    const Sample& s = rt.samples[static_cast<std::size_t>(k)];
    t.mutable_at(k) = s.t;
    x.mutable_at(k) = s.pose.position.x;
    y.mutable_at(k) = s.pose.position.y;
    yaw.mutable_at(k) = s.pose.yaw;
    vl.mutable_at(k) = s.v_left;
    vr.mutable_at(k) = s.v_right;
    const auto [it, fresh] = codes.try_emplace(s.mode, static_cast<std::uint16_t>(codes.size()));
    if (fresh) names.append(py::str(s.mode.data(), s.mode.size()));
    code.mutable_at(k) = it->second;
  }
  py::dict d;
  d["t"] = t;
  d["x"] = x;
  d["y"] = y;
  d["yaw"] = yaw;
  d["v_left"] = vl;
  d["v_right"] = vr;
  d["mode_code"] = code;
  d["modes"] = names;
  return d;
}

std::string summary_json(const RunResult& r) {
  std::ostringstream out;
  // Provenance as the CLI writes it, with the Python call for the command line.
  io::write_summary_json(out, r.summary, r.scenario, io::Provenance{.command = "python: forage.run", .machine = {}});
  return out.str();
}

py::list violations(const RunResult& r) {
  std::vector<Violation> found;
  {
    const py::gil_scoped_release release;
    found = check_physical_validity(r.scenario, make_world(r.scenario), r.trace);
  }
  py::list out;
  for (const Violation& v : found) out.append(py::dict(py::arg("robot") = v.robot, py::arg("t") = v.t, py::arg("what") = v.what));
  return out;
}

py::dict bench(const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
               const std::variant<std::string, std::vector<std::uint64_t>>& seeds, int threads, const std::string& out,
               const std::string& shard, const std::string& sensor, const std::string& command) {
  io::BenchOptions options;
  options.sensor = sensor;
  options.scenarios = io::expand_scenario_paths(scenarios);
  options.planners = planners;
  options.seeds = std::holds_alternative<std::string>(seeds) ? io::parse_seeds(std::get<std::string>(seeds))
                                                               : std::get<std::vector<std::uint64_t>>(seeds);
  options.threads = threads;
  options.shard = io::parse_shard(shard);
  options.out = out;
  options.quiet = true;
  options.provenance = {command, io::machine_description()};
  io::BenchSummary s;
  double started = 0.0;
  double finished = 0.0;
  {
    const py::gil_scoped_release release;
    io::require_writable_directory(options.out);
    started = monotonic_seconds();
    s = io::run_bench(options);
    finished = monotonic_seconds();
  }
  return py::dict(py::arg("combinations") = s.combinations, py::arg("recorded") = s.recorded, py::arg("ran") = s.ran,
                  py::arg("rows") = s.rows, py::arg("seconds") = s.seconds, py::arg("started") = started,
                  py::arg("finished") = finished);
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<RunResult>(m, "_RunResult")
      .def_readonly("scenario", &RunResult::scenario)
      .def_readonly("started", &RunResult::started)
      .def_readonly("finished", &RunResult::finished)
      .def_property_readonly("robot_names",
                             [](const RunResult& r) {
                               std::vector<std::string> names;
                               for (const RobotTrace& rt : r.trace.robots) names.push_back(rt.name);
                               return names;
                             })
      .def("trajectory_columns",
           [](const RunResult& r, std::size_t i) {
             if (i >= r.trace.robots.size()) throw py::index_error("no robot " + std::to_string(i));
             return trajectory_columns(r.trace.robots[i]);
           })
      .def("summary_json", summary_json)
      .def("trajectory_csv",
           [](const RunResult& r) {
             std::ostringstream out;
             io::write_trajectory_csv(out, r.trace);
             return out.str();
           })
      .def_property_readonly("virtual_obstacles", [](const RunResult& r) { return r.trace.virtual_obstacles; })
      .def("violations", violations);

  m.def("_run", run, py::arg("scenario"), py::arg("planner"), py::arg("seed"), py::arg("params"), py::arg("share"),
        py::arg("sensor"), py::arg("file"), py::arg("record_every"), py::arg("threads"));
  m.def("_bench", bench, py::arg("scenarios"), py::arg("planners"), py::arg("seeds"), py::arg("threads"),
        py::arg("out"), py::arg("shard"), py::arg("sensor"), py::arg("command"));
}

}  // namespace forage::python
