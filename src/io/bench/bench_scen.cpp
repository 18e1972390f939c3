// MovingAI .scen tasks as bench scenarios (--scen).

#include <charconv>
#include <string>

#include "forage/io/bench.hpp"
#include "forage/io/grid_reader.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/validation/validate.hpp"

namespace forage::io {

namespace {

// The robot and sensor for a world of cells of side h (bench.hpp, ScenSource).
constexpr double kRadiusCells = 0.25;
constexpr double kWheelBaseCells = 0.5;
constexpr double kSensorCells = 8.0;
constexpr double kGoalToleranceCells = 0.5;

}  // namespace

std::pair<std::size_t, std::size_t> parse_tasks(std::string_view text) {
  const auto bad = [&] {
    throw InputError("--tasks", "--tasks " + std::string(text) + ": expected A-B or A, 0-based task indices with A <= B");
  };
  auto number = [&](std::string_view s) {
    std::size_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) bad();
    return v;
  };
  const std::size_t dash = text.find('-');
  if (dash == std::string_view::npos) {
    const std::size_t a = number(text);
    return {a, a};
  }
  const std::size_t a = number(text.substr(0, dash)), b = number(text.substr(dash + 1));
  if (a > b) bad();
  return {a, b};
}

std::vector<ScenScenario> scen_scenarios(const ScenSource& source) {
  const std::vector<ScenTask> tasks = read_movingai_scen(source.file);
  const std::string file = source.file.string();
  if (tasks.empty()) throw ScenarioError(file, "", 0, 0, "no task in the file");
  if (source.first >= tasks.size()) {
    throw ScenarioError(file, "--tasks", 0, 0,
                        "the file has tasks 0 to " + std::to_string(tasks.size() - 1) + ", --tasks starts at " +
                            std::to_string(source.first));
  }
  if (source.swarm < 1) throw InputError("--swarm", "--swarm must be >= 1");
  const std::size_t last = std::min(source.last, tasks.size() - 1);
  const std::string stem = source.file.stem().string();

  // Every task of a .scen names its map; the maps are read once each.
  std::vector<std::pair<std::string, Grid>> maps;
  auto map_of = [&](const ScenTask& t) -> const Grid& {
    for (const auto& [name, grid] : maps) {
      if (name == t.map) return grid;
    }
    std::filesystem::path path = t.map;
    if (path.is_relative()) path = source.file.parent_path() / path;
    maps.emplace_back(t.map, read_grid_file(path.lexically_normal()));
    return maps.back().second;
  };

  std::vector<ScenScenario> out;
  for (std::size_t first = source.first; first <= last; first += source.swarm) {
    const std::size_t end = std::min(last + 1, first + source.swarm);
    const Grid& grid = map_of(tasks[first]);
    const double h = grid.data->resolution;
    ScenScenario s;
    Scenario& sc = s.scenario;
    sc.name = stem + "-" + std::to_string(first);
    sc.description = "MovingAI tasks " + std::to_string(first) + " to " + std::to_string(end - 1) + " of " + file;
    sc.obstacles.push_back({grid, {}});
    sc.bounds = bounding_box(grid);
    sc.robot.radius = kRadiusCells * h;
    sc.robot.wheel_base = kWheelBaseCells * h;
    sc.sensor.range = kSensorCells * h;
    sc.sim.goal_tolerance = kGoalToleranceCells * h;
    for (std::size_t k = first; k < end; ++k) {
      const ScenTask& t = tasks[k];
      if (t.map != tasks[first].map) {
        throw ScenarioError(file, "--swarm", 0, 0,
                            "tasks " + std::to_string(first) + " and " + std::to_string(k) + " are on different maps");
      }
      if (t.map_width != grid.data->width || t.map_height != grid.data->height) {
        throw ScenarioError(file, "task", 0, 0,
                            "task " + std::to_string(k) + " gives the map as " + std::to_string(t.map_width) + " x " +
                                std::to_string(t.map_height) + ", the map is " + std::to_string(grid.data->width) +
                                " x " + std::to_string(grid.data->height));
      }
      // The file's rows count from the top.
      const auto centre = [&](Cell c) { return grid.cell_center(c.x, grid.data->height - 1 - c.y); };
      sc.robots.push_back({.name = "task" + std::to_string(k), .start = centre(t.start), .yaw = std::nullopt,
                           .goal = centre(t.goal)});
      s.scen_optimal.push_back(t.optimal_length * h);
    }
    try {
      validate(sc);
    } catch (const InputError& e) {
      throw ScenarioError(file, e.field(), 0, 0, "tasks " + std::to_string(first) + " to " + std::to_string(end - 1) + ": " + e.what());
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace forage::io
