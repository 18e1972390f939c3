#include "forage/io/run_reader.hpp"
#include "forage/io/csv.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <vector>

namespace forage::io {

namespace {

using nlohmann::json;

constexpr std::array<RobotStatus, 7> kStatuses = {RobotStatus::Running, RobotStatus::Reached,
                                                  RobotStatus::Stuck,   RobotStatus::Collided,
                                                  RobotStatus::Timeout, RobotStatus::Unreachable,
                                                  RobotStatus::Lost};

/// A JSON object being read, with its key path, so that a message names what is wrong.
struct JsonReader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw ScenarioError(file, path, 0, 0, message);
  }

  const json& get(const json& object, const std::string& path, const char* key) const {
    const std::string where = path.empty() ? key : path + "." + key;
    if (!object.is_object()) fail(path, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, "missing");
    return *it;
  }

  double number(const json& object, const std::string& path, const char* key) const {
    const json& v = get(object, path, key);
    if (!v.is_number()) fail(path.empty() ? key : path + "." + key, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path.empty() ? key : path + "." + key, "expected a finite number");
    return d;
  }

  std::uint64_t count(const json& object, const std::string& path, const char* key) const {
    const json& v = get(object, path, key);
    if (!v.is_number_unsigned()) fail(path.empty() ? key : path + "." + key, "expected a whole number >= 0");
    return v.get<std::uint64_t>();
  }

  std::string text(const json& object, const std::string& path, const char* key) const {
    const json& v = get(object, path, key);
    if (!v.is_string()) fail(path.empty() ? key : path + "." + key, "expected a string");
    return v.get<std::string>();
  }

  const json& array(const json& object, const std::string& path, const char* key) const {
    const json& v = get(object, path, key);
    if (!v.is_array()) fail(path.empty() ? key : path + "." + key, "expected a list");
    return v;
  }
};

std::uint32_t as_u32(std::uint64_t v, const JsonReader& r, const std::string& path) {
  if (v > 0xffffffffu) r.fail(path, "too large");
  return static_cast<std::uint32_t>(v);
}

}  // namespace

RunSummary parse_summary_json(std::string_view text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e400
    throw ScenarioError(file, "", 0, 0, std::string("invalid json: ") + e.what());
  }
  const JsonReader r{file};
  RunSummary s;
  s.scenario = r.text(j, "", "scenario");
  s.planner = r.text(j, "", "planner");
  s.seed = r.count(j, "", "seed");
  s.dt = r.number(j, "", "dt");
  if (!(s.dt > 0.0)) r.fail("dt", "must be > 0");
  const json& robots = r.array(j, "", "robots");
  std::unordered_map<std::string, std::uint32_t> index;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string path = fmt::format("robots[{}]", i);
    const json& o = robots[i];
    RobotSummary rs;
    rs.name = r.text(o, path, "name");
    if (!index.emplace(rs.name, static_cast<std::uint32_t>(i)).second) r.fail(path + ".name", "duplicate name");
    const std::string status = r.text(o, path, "status");
    const auto it = std::find_if(kStatuses.begin(), kStatuses.end(),
                                 [&](RobotStatus st) { return to_string(st) == status; });
    if (it == kStatuses.end()) r.fail(path + ".status", "unknown status '" + status + "'");
    rs.status = *it;
    rs.time = r.number(o, path, "time");
    rs.path_length = r.number(o, path, "path_length");
    rs.min_clearance = r.number(o, path, "min_clearance");
    rs.local_minima = as_u32(r.count(o, path, "local_minima"), r, path + ".local_minima");
    rs.virtual_obstacles = as_u32(r.count(o, path, "virtual_obstacles"), r, path + ".virtual_obstacles");
    s.robots.push_back(std::move(rs));
  }
  const json& vos = r.array(j, "", "virtual_obstacles");
  for (std::size_t i = 0; i < vos.size(); ++i) {
    const std::string path = fmt::format("virtual_obstacles[{}]", i);
    const json& o = vos[i];
    VirtualObstacle v;
    // Within the limits of a scenario's geometry: a disc of radius 1e308 would hang cairo_arc.
    v.center = {r.number(o, path, "x"), r.number(o, path, "y")};
    if (std::abs(v.center.x) > kMaxCoordinate || std::abs(v.center.y) > kMaxCoordinate) {
      r.fail(path, fmt::format("too far to draw: |x| and |y| must be <= {}", kMaxCoordinate));
    }
    v.radius = r.number(o, path, "radius");
    if (!(v.radius > 0.0)) r.fail(path + ".radius", "must be > 0");
    if (v.radius > kMaxCoordinate) r.fail(path + ".radius", fmt::format("too large to draw: must be <= {}", kMaxCoordinate));
    const std::string robot = r.text(o, path, "robot");
    const auto it = index.find(robot);
    if (it == index.end()) r.fail(path + ".robot", "no robot named '" + robot + "'");
    v.robot = it->second;
    v.t = r.number(o, path, "t");
    s.virtual_obstacles.push_back(v);
  }
  s.cpu_seconds = r.number(j, "", "cpu_seconds");
  return s;
}

void parse_trajectory_csv(std::string_view text, const std::string& file, RunRecord& run) {
  constexpr std::array<std::string_view, 8> kColumns = {"robot", "t", "x", "y", "yaw", "v_left", "v_right", "mode"};
  std::unordered_map<std::string_view, std::size_t> index;
  for (std::size_t i = 0; i < run.trace.robots.size(); ++i) index.emplace(run.trace.robots[i].name, i);

  std::vector<std::string> fields;
  CsvReader reader(text);
  bool header = true;
  while (reader.next(fields)) {
    const int line_no = static_cast<int>(reader.line());
    if (header) {
      header = false;
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        if (c >= fields.size() || fields[c] != kColumns[c]) {
          std::string got;
          for (const std::string& f : fields) got += (got.empty() ? "" : ",") + csv_field(f);
          throw ScenarioError(file, "", line_no, 0,
                              fmt::format("header must begin robot,t,x,y,yaw,v_left,v_right,mode; got '{}'",
                                          got.substr(0, 80)));
        }
      }
      continue;
    }
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    if (fields.size() < kColumns.size()) {
      throw ScenarioError(file, "", line_no, 0,
                          fmt::format("expected {} fields, got {}", kColumns.size(), fields.size()));
    }
    const auto robot = index.find(fields[0]);
    if (robot == index.end()) {
      throw ScenarioError(file, "robot", line_no, 0, fmt::format("no robot named '{}' in the run", fields[0]));
    }
    std::array<double, 6> v{};
    for (std::size_t c = 0; c < v.size(); ++c) {
      const std::string_view f = fields[c + 1];
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v[c]);
      if (ec != std::errc() || ptr != f.data() + f.size() || f.empty() || !std::isfinite(v[c])) {
        throw ScenarioError(file, std::string(kColumns[c + 1]), line_no, 0,
                            fmt::format("not a number: '{}'", f.substr(0, 40)));
      }
    }
    RobotTrace& r = run.trace.robots[robot->second];
    if (!r.samples.empty() && !(v[0] > r.samples.back().t)) {
      throw ScenarioError(file, "t", line_no, 0,
                          fmt::format("time of robot '{}' does not increase ({} after {})", r.name, v[0],
                                      r.samples.back().t));
    }
    const auto mode = run.modes.emplace(fields[7]).first;
    r.samples.push_back({.t = v[0], .pose = {.position = {v[1], v[2]}, .yaw = v[3]}, .v_left = v[4],
                         .v_right = v[5], .mode = *mode});
  }
  if (header) throw ScenarioError(file, "", 0, 0, "empty, expected a header line");
}

namespace {

/// A real of a CSV field, or a ScenarioError naming the column.
double csv_number(std::string_view f, const std::string& file, int line, const char* column) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (f.empty() || ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v)) {
    throw ScenarioError(file, column, line, 0, fmt::format("not a number: '{}'", f.substr(0, 40)));
  }
  return v;
}

/// The header line, or a ScenarioError saying what it should be.
void expect_header(CsvReader& reader, std::vector<std::string>& fields, const std::string& file, std::string_view header) {
  if (!reader.next(fields)) throw ScenarioError(file, "", 0, 0, fmt::format("empty, expected the header {}", header));
  std::string got;
  for (const std::string& f : fields) got += (got.empty() ? "" : ",") + csv_field(f);
  if (got != header) {
    throw ScenarioError(file, "", static_cast<int>(reader.line()), 0,
                        fmt::format("the header must be {}; got '{}'", header, got.substr(0, 80)));
  }
}

}  // namespace

void parse_scans_csv(std::string_view text, const std::string& file, RunRecord& run) {
  std::unordered_map<std::string_view, std::size_t> index;
  for (std::size_t i = 0; i < run.trace.robots.size(); ++i) index.emplace(run.trace.robots[i].name, i);
  const auto rays = static_cast<std::size_t>(run.scenario.sensor.rays);
  std::vector<std::string> fields;
  CsvReader reader(text);
  expect_header(reader, fields, file, "robot,t,x,y,yaw,ranges");
  while (reader.next(fields)) {
    const int line = static_cast<int>(reader.line());
    if (fields.size() == 1 && fields[0].empty()) continue;
    if (fields.size() != 6) throw ScenarioError(file, "", line, 0, fmt::format("expected 6 fields, got {}", fields.size()));
    const auto robot = index.find(fields[0]);
    if (robot == index.end()) {
      throw ScenarioError(file, "robot", line, 0, fmt::format("no robot named '{}' in the run", fields[0].substr(0, 60)));
    }
    ScanRecord s{.t = csv_number(fields[1], file, line, "t"),
                 .pose = {{csv_number(fields[2], file, line, "x"), csv_number(fields[3], file, line, "y")},
                          csv_number(fields[4], file, line, "yaw")}};
    const std::string_view list = fields[5];
    std::size_t pos = 0;
    while (pos <= list.size() && s.ranges.size() <= rays) {
      const std::size_t space = std::min(list.find(' ', pos), list.size());
      const std::string_view item = list.substr(pos, space - pos);
      if (item == "inf" || item == "-inf") {
        s.ranges.push_back(item == "inf" ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity());
      } else {
        const double v = csv_number(item, file, line, "ranges");
        if (v < 0.0) throw ScenarioError(file, "ranges", line, 0, fmt::format("a range must be >= 0, got {}", item));
        s.ranges.push_back(static_cast<float>(v));
      }
      pos = space + 1;
    }
    if (s.ranges.size() != rays) {
      throw ScenarioError(file, "ranges", line, 0,
                          fmt::format("expected {} ranges, the sensor's rays, got {}{}", rays,
                                      std::min(s.ranges.size(), rays + 1), s.ranges.size() > rays ? " or more" : ""));
    }
    run.trace.robots[robot->second].scans.push_back(std::move(s));
  }
}

std::vector<MemoryRecord> parse_memory_csv(std::string_view text, const std::string& file) {
  static constexpr std::pair<std::string_view, std::uint8_t> kFlags[] = {
      {"seen", 16}, {"roomy", 1}, {"tight", 2}, {"solid", 4}, {"closed", 8}};
  std::vector<MemoryRecord> out;
  std::vector<std::string> fields;
  CsvReader reader(text);
  expect_header(reader, fields, file, "robot,x,y,cell,cells,flags,log_odds");
  while (reader.next(fields)) {
    const int line = static_cast<int>(reader.line());
    if (fields.size() == 1 && fields[0].empty()) continue;
    if (fields.size() != 7) throw ScenarioError(file, "", line, 0, fmt::format("expected 7 fields, got {}", fields.size()));
    if (out.empty() || out.back().robot != fields[0]) out.push_back({fields[0], {}});
    MemoryRun r{.corner = {csv_number(fields[1], file, line, "x"), csv_number(fields[2], file, line, "y")},
                .cell = csv_number(fields[3], file, line, "cell")};
    if (std::abs(r.corner.x) > kMaxCoordinate || std::abs(r.corner.y) > kMaxCoordinate) {
      throw ScenarioError(file, "x", line, 0, fmt::format("too far to draw: |x| and |y| must be <= {}", kMaxCoordinate));
    }
    if (!(r.cell > 0.0) || r.cell > kMaxCoordinate) throw ScenarioError(file, "cell", line, 0, "must be > 0 and drawable");
    std::uint32_t cells = 0;
    const std::string& n = fields[4];
    const auto [ptr, ec] = std::from_chars(n.data(), n.data() + n.size(), cells);
    if (n.empty() || ec != std::errc() || ptr != n.data() + n.size() || cells == 0) {
      throw ScenarioError(file, "cells", line, 0, fmt::format("not a count >= 1: '{}'", n.substr(0, 40)));
    }
    r.cells = cells;
    std::string_view names = fields[5];
    while (!names.empty()) {
      const std::size_t bar = std::min(names.find('|'), names.size());
      const std::string_view name = names.substr(0, bar);
      const auto* it = std::find_if(std::begin(kFlags), std::end(kFlags), [&](const auto& f) { return f.first == name; });
      if (it == std::end(kFlags)) {
        throw ScenarioError(file, "flags", line, 0,
                            fmt::format("unknown flag '{}' (seen, roomy, tight, solid, closed)", name.substr(0, 40)));
      }
      r.flags |= it->second;
      names.remove_prefix(std::min(bar + 1, names.size()));
    }
    if (r.flags == 0) throw ScenarioError(file, "flags", line, 0, "empty: a remembered cell has a flag");
    r.log_odds = csv_number(fields[6], file, line, "log_odds");
    out.back().runs.push_back(r);
  }
  return out;
}

RunRecord read_run_directory(const std::filesystem::path& dir) {
  RunFiles files{.summary_file = (dir / "summary.json").string(),
                 .scenario_file = (dir / "scenario.yaml").string(),
                 .csv_file = (dir / "trajectory.csv").string()};
  const std::string summary = read_text_file(files.summary_file);
  const std::string scenario = read_text_file(files.scenario_file, kMaxScenarioBytes);
  const std::string csv = read_text_file(files.csv_file);
  files.summary_json = summary;
  files.scenario_yaml = scenario;
  files.trajectory_csv = csv;
  std::string scans;
  files.scans_file = (dir / "scans.csv").string();
  std::error_code ec;
  if (std::filesystem::exists(files.scans_file, ec)) scans = read_text_file(files.scans_file);
  files.scans_csv = scans;
  return parse_run_files(files);
}

RunRecord parse_run_files(const RunFiles& files) {
  RunRecord run;
  const std::string& summary_file = files.summary_file;
  run.summary = parse_summary_json(files.summary_json, summary_file);
  const RunSummary& s = run.summary;

  run.scenario = parse_scenario(files.scenario_yaml, files.scenario_file);
  Scenario& sc = run.scenario;
  if (s.scenario != sc.name) {
    throw ScenarioError(summary_file, "scenario",  0, 0,
                        fmt::format("the run is of '{}' but scenario.yaml is '{}'", s.scenario, sc.name));
  }
  bool same_robots = s.robots.size() == sc.robots.size();
  for (std::size_t i = 0; same_robots && i < s.robots.size(); ++i) same_robots = s.robots[i].name == sc.robots[i].name;
  if (!same_robots) throw ScenarioError(summary_file, "robots", 0, 0, "not the robots of scenario.yaml");
  // The run may have overridden the file's planner and seed (forage run --planner --seed).
  if (s.planner != sc.planner.name) sc.planner = PlannerConfig{.name = s.planner, .params = {}};
  sc.sim.seed = s.seed;

  run.trace.dt = s.dt;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSummary& rs = s.robots[i];
    run.trace.robots.push_back({.name = rs.name,
                                .goal = sc.goal_of(i),
                                .status = rs.status,
                                .end_time = rs.time,
                                .local_minima = rs.local_minima,
                                .virtual_obstacles = rs.virtual_obstacles,
                                .samples = {}});
  }
  run.trace.virtual_obstacles = s.virtual_obstacles;

  parse_trajectory_csv(files.trajectory_csv, files.csv_file, run);
  if (!files.scans_csv.empty()) {
    if (sc.sensor.model != SensorModel::Lidar) {
      throw ScenarioError(files.scans_file, "", 0, 0, "scans of a run whose sensor is not a lidar (scenario.yaml)");
    }
    parse_scans_csv(files.scans_csv, files.scans_file, run);
  }
  return run;
}

}  // namespace forage::io
