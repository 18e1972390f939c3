#include "forage/io/scenario_writer.hpp"

#include "forage/planning/registry.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include <charconv>
#include <sstream>
#include <type_traits>
#include <variant>

namespace forage::io {

namespace {

// Shortest text that reads back as v (std::to_chars round-trips exactly).
std::string num(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

// Free text; quoted where YAML would read the plain scalar as null.
void text(YAML::Emitter& e, const std::string& s) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") {
    e << YAML::DoubleQuoted << s;
  } else {
    e << s;
  }
}

void point(YAML::Emitter& e, Vec2 p) { e << YAML::Flow << YAML::BeginSeq << num(p.x) << num(p.y) << YAML::EndSeq; }

void points(YAML::Emitter& e, const std::vector<Vec2>& pts) {
  e << YAML::Flow << YAML::BeginSeq;
  for (Vec2 p : pts) point(e, p);
  e << YAML::EndSeq;
}

void obstacle(YAML::Emitter& e, const Obstacle& o) {
  e << YAML::Flow << YAML::BeginMap;
  std::visit(
      [&e](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Circle>) {
          e << YAML::Key << "type" << YAML::Value << "circle";
          e << YAML::Key << "center" << YAML::Value;
          point(e, s.center);
          e << YAML::Key << "radius" << YAML::Value << num(s.radius);
        } else if constexpr (std::is_same_v<T, Wall>) {
          e << YAML::Key << "type" << YAML::Value << "wall";
          e << YAML::Key << "points" << YAML::Value;
          points(e, s.points);
          e << YAML::Key << "thickness" << YAML::Value << num(s.thickness);
        } else if constexpr (std::is_same_v<T, Grid>) {
          // The cells came from a file: its path made absolute, so the text loads from anywhere.
          e << YAML::Key << "type" << YAML::Value << "grid";
          e << YAML::Key << "file" << YAML::Value
            << std::filesystem::absolute(s.data->source).lexically_normal().string();
          e << YAML::Key << "unknown" << YAML::Value << (s.data->unknown_occupied ? "occupied" : "free");
          if (std::filesystem::path(s.data->source).extension() == ".map") {
            e << YAML::Key << "resolution" << YAML::Value << num(s.data->resolution);
            e << YAML::Key << "origin" << YAML::Value;
            point(e, s.origin);
          }
        } else {
          e << YAML::Key << "type" << YAML::Value << "polygon";
          e << YAML::Key << "points" << YAML::Value;
          points(e, s.points);
        }
      },
      o.shape);
  if (o.is_moving()) {
    e << YAML::Key << "velocity" << YAML::Value;
    point(e, o.velocity);
  }
  e << YAML::EndMap;
}

// A section of key: number entries, each only where it differs from the default; none at all
// when every value is the default.
class Section {
 public:
  Section(YAML::Emitter& e, const char* name) : e_(e), name_(name) {}
  ~Section() {
    if (open_) e_ << YAML::EndMap;
  }
  Section(const Section&) = delete;
  Section& operator=(const Section&) = delete;

  YAML::Emitter& key(const char* key) {
    if (!open_) {
      e_ << YAML::Key << name_ << YAML::Value << YAML::BeginMap;
      open_ = true;
    }
    return e_ << YAML::Key << key << YAML::Value;
  }
  void number(const char* k, double v, double default_value) {
    if (v != default_value) key(k) << num(v);
  }

 private:
  YAML::Emitter& e_;
  const char* name_;
  bool open_ = false;
};

}  // namespace

std::string scenario_yaml(const Scenario& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value;
  text(e, s.name);
  if (!s.description.empty()) {
    e << YAML::Key << "description" << YAML::Value;
    text(e, s.description);
  }
  e << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginSeq << num(s.bounds.min.x)
    << num(s.bounds.min.y) << num(s.bounds.max.x) << num(s.bounds.max.y) << YAML::EndSeq;
  if (s.goal) {
    e << YAML::Key << "goal" << YAML::Value;
    point(e, *s.goal);
  }
  if (!s.obstacles.empty()) {
    e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const Obstacle& o : s.obstacles) obstacle(e, o);
    e << YAML::EndSeq;
  }
  e << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const RobotSpec& r : s.robots) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value;
    text(e, r.name);
    e << YAML::Key << "start" << YAML::Value;
    point(e, r.start);
    if (r.yaw) e << YAML::Key << "yaw" << YAML::Value << num(*r.yaw);
    if (r.goal) {
      e << YAML::Key << "goal" << YAML::Value;
      point(e, *r.goal);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  {
    const RobotParams d;
    Section robot(e, "robot");
    robot.number("radius", s.robot.radius, d.radius);
    robot.number("wheel_base", s.robot.wheel_base, d.wheel_base);
    robot.number("max_wheel_speed", s.robot.max_wheel_speed, d.max_wheel_speed);
    robot.number("max_wheel_accel", s.robot.max_wheel_accel, d.max_wheel_accel);
  }
  {
    Section sensor(e, "sensor");
    const SensorParams d;
    if (s.sensor.model != d.model) sensor.key("model") << std::string(to_string(s.sensor.model));
    sensor.number("range", s.sensor.range, d.range);
    if (s.sensor.model == SensorModel::Lidar) {
      sensor.number("fov", s.sensor.fov, d.fov);
      if (s.sensor.rays != d.rays) sensor.key("rays") << std::to_string(s.sensor.rays);
      sensor.number("range_min", s.sensor.range_min, d.range_min);
      sensor.number("noise", s.sensor.noise, d.noise);
      sensor.number("dropout", s.sensor.dropout, d.dropout);
    }
  }
  const PlannerConfig default_planner;
  if (s.planner.name != default_planner.name || !s.planner.params.empty()) {
    e << YAML::Key << "planner" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value;
    text(e, s.planner.name);
    for (const auto& [key, value] : s.planner.params) e << YAML::Key << key << YAML::Value << num(value);
    e << YAML::EndMap;
  }
  {
    const SwarmParams d;
    Section swarm(e, "swarm");
    if (s.swarm.share != d.share) swarm.key("share") << s.swarm.share;
    if (s.swarm.comm_range) swarm.key("comm_range") << num(*s.swarm.comm_range);
    swarm.number("latency", s.swarm.latency, d.latency);
  }
  {
    const SimParams d;
    Section sim(e, "sim");
    sim.number("dt", s.sim.dt, d.dt);
    sim.number("max_time", s.sim.max_time, d.max_time);
    if (s.sim.goal_tolerance) sim.key("goal_tolerance") << num(*s.sim.goal_tolerance);
    if (s.sim.seed != d.seed) sim.key("seed") << std::to_string(s.sim.seed);
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void write_scenario_yaml(std::ostream& out, const Scenario& scenario) { out << scenario_yaml(scenario); }

Scenario resolved_scenario(const Scenario& scenario) {
  Scenario s = scenario;
  s.planner.params.clear();
  for (const ParamInfo& p : planner_params(scenario.planner, scale_of(scenario))) s.planner.params.emplace_back(p.key, p.value);
  s.sim.goal_tolerance = scenario.goal_tolerance();
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    s.robots[i].yaw = scenario.yaw_of(i);
    s.robots[i].goal = scenario.goal_of(i);
  }
  return s;
}

}  // namespace forage::io
