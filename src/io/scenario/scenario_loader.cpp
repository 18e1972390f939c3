#include "forage/io/scenario_loader.hpp"
#include "forage/io/grid_reader.hpp"
#include "forage/planning/registry.hpp"
#include "forage/validation/validate.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

namespace forage::io {

namespace {

std::string format_line(const std::string& file, const std::string& field, int line, int column,
                        const std::string& message) {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  out += ": ";
  // A key path is cut, so that a 1 MB key does not make a 1 MB message.
  constexpr std::size_t kMaxField = 120;
  if (!field.empty()) out += (field.size() > kMaxField ? field.substr(0, kMaxField) + "..." : field) + ": ";
  out += message;
  // One printable line whatever a key, a name or yaml-cpp put in it.
  return printable_line(out);
}

// A value being read: its node, its key path ("robots[1].start") and where it is in the file.
struct Field {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;
};

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// An empty value ("key:" then a newline) is marked at the start of the next line; the key is
// the better place to point at.
YAML::Mark value_mark(const YAML::Node& key, const YAML::Node& value) {
  return value.IsNull() || value.Mark().is_null() ? key.Mark() : value.Mark();
}

// Text of a scalar for a message, shortened and with control characters escaped.
std::string shown(const std::string& text) {
  constexpr std::size_t kMaxShown = 40;
  std::string out;
  for (char c : text.substr(0, kMaxShown)) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += '?';
    } else {
      out += c;
    }
  }
  if (text.size() > kMaxShown) out += "...";
  return out;
}

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

// What a node is, for "got ...": a plain number as written, anything else by kind or quoted.
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar: {
      double v = 0.0;
      if (!is_quoted(node) && YAML::convert<double>::decode(node, v)) return shown(node.Scalar());
      return std::string(is_quoted(node) ? "the quoted string '" : "'") + shown(node.Scalar()) + "'";
    }
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

// Optimal string alignment distance: edits with adjacent transpositions, so "nmae" is one
// edit from "name".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string unknown_key_message(std::string_view key, std::span<const std::string_view> known,
                                std::string_view context) {
  std::string message = "unknown key";
  if (!context.empty()) message += " for " + std::string(context);
  std::string_view best;
  std::size_t best_distance = 3;
  for (std::string_view k : known) {
    // The distance is at least the difference in length: a long key needs no table.
    const std::size_t longer = std::max(key.size(), k.size());
    if (longer - std::min(key.size(), k.size()) >= best_distance) continue;
    const std::size_t d = edit_distance(key, k);
    if (d < best_distance && d < key.size()) {
      best = k;
      best_distance = d;
    }
  }
  if (!best.empty()) return message + " (did you mean '" + std::string(best) + "'?)";
  std::string list;
  for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
  return message + " (known: " + list + ")";
}

// A YAML map whose keys are plain strings, each given once, in file order.
class Map {
 public:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    Field value;
  };

  Map(Field self, std::vector<Entry> entries) : self_(std::move(self)), entries_(std::move(entries)) {}

  const Field& self() const { return self_; }
  const std::vector<Entry>& entries() const { return entries_; }

  std::optional<Field> get(std::string_view key) const {
    for (const Entry& e : entries_) {
      if (e.key == key) return e.value;
    }
    return std::nullopt;
  }

 private:
  Field self_;
  std::vector<Entry> entries_;
};

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& field, const YAML::Mark& mark, const std::string& message) const {
    if (mark.is_null()) throw ScenarioError(file_, field, 0, 0, message);
    throw ScenarioError(file_, field, mark.line + 1, mark.column + 1, message);
  }
  [[noreturn]] void fail(const Field& f, const std::string& message) const { fail(f.path, f.mark, message); }

  Map map(const Field& f, std::string_view what = "a map") const {
    if (!f.node.IsMap()) {
      fail(f, std::string(f.path.empty() ? "the top level " : "") + "must be " + std::string(what) +
                  ", got " + describe(f.node));
    }
    std::vector<Map::Entry> entries;
    std::unordered_map<std::string, int> first_line;  // a hash, not a scan of the keys before
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) fail(f.path, key.Mark(), "keys must be plain names, got " + describe(key));
      const std::string name = key.Scalar();
      const std::string path = child_path(f.path, name);
      if (const auto [seen, fresh] = first_line.try_emplace(name, key.Mark().line + 1); !fresh) {
        fail(path, key.Mark(), "duplicate key (first given at line " + std::to_string(seen->second) + ")");
      }
      entries.push_back({name, key, Field{it->second, path, value_mark(key, it->second)}});
    }
    return Map(f, std::move(entries));
  }

  /// Rejects every key of m not in known; context names the map in the message ("a wall").
  void only(const Map& m, std::span<const std::string_view> known, std::string_view context = {}) const {
    for (const Map::Entry& e : m.entries()) {
      if (std::find(known.begin(), known.end(), e.key) == known.end()) {
        fail(e.value.path, e.key_node.Mark(), unknown_key_message(e.key, known, context));
      }
    }
  }

  Field require(const Map& m, std::string_view key) const {
    if (auto f = m.get(key)) return *f;
    fail(child_path(m.self().path, key), m.self().mark, "required key is missing");
  }

  std::vector<Field> list(const Field& f, std::string_view what = "a list") const {
    if (!f.node.IsSequence()) fail(f, "must be " + std::string(what) + ", got " + describe(f.node));
    std::vector<Field> items;
    for (std::size_t i = 0; i < f.node.size(); ++i) {
      const YAML::Node item = f.node[i];
      const YAML::Mark mark = item.IsNull() || item.Mark().is_null() ? f.mark : item.Mark();
      items.push_back(Field{item, f.path + "[" + std::to_string(i) + "]", mark});
    }
    return items;
  }

  double number(const Field& f) const {
    double v = 0.0;
    if (!f.node.IsScalar() || is_quoted(f.node) || !YAML::convert<double>::decode(f.node, v)) {
      fail(f, "must be a number, got " + describe(f.node));
    }
    if (!std::isfinite(v)) fail(f, "must be a finite number, got " + describe(f.node));
    return v;
  }

  bool boolean(const Field& f) const {
    bool b = false;
    if (!f.node.IsScalar() || is_quoted(f.node) || !YAML::convert<bool>::decode(f.node, b)) {
      fail(f, "must be true or false, got " + describe(f.node));
    }
    return b;
  }

  std::string string(const Field& f) const {
    if (!f.node.IsScalar()) fail(f, "must be a string, got " + describe(f.node));
    return f.node.Scalar();
  }

  std::uint64_t non_negative_integer(const Field& f) const {
    std::uint64_t v = 0;
    bool ok = f.node.IsScalar() && !is_quoted(f.node);
    if (ok) {
      const std::string& text = f.node.Scalar();
      const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
      ok = result.ec == std::errc() && result.ptr == text.data() + text.size();
    }
    if (!ok) fail(f, "must be a non-negative integer, got " + describe(f.node));
    return v;
  }

  /// A list of exactly n numbers; shape names them in the message ("a point [x, y]").
  std::vector<double> numbers(const Field& f, std::size_t n, std::string_view shape) const {
    if (!f.node.IsSequence() || f.node.size() != n) {
      fail(f, "must be " + std::string(shape) + ", got " + describe(f.node));
    }
    std::vector<double> out;
    for (const Field& item : list(f)) out.push_back(number(item));
    return out;
  }

  Vec2 point(const Field& f) const {
    const std::vector<double> v = numbers(f, 2, "a point [x, y]");
    return {v[0], v[1]};
  }

 private:
  const std::string& file_;
};

constexpr std::string_view kTopKeys[] = {"name",  "description", "bounds",  "goal",  "obstacles", "robots",
                                         "robot", "sensor",      "planner", "swarm", "sim"};
constexpr std::string_view kObstacleTypes[] = {"circle", "wall", "polygon", "grid"};
constexpr std::string_view kGridKeys[] = {"type", "file", "unknown", "resolution", "origin", "velocity"};
constexpr std::string_view kCircleKeys[] = {"type", "center", "radius", "velocity"};
constexpr std::string_view kWallKeys[] = {"type", "points", "thickness", "velocity"};
constexpr std::string_view kPolygonKeys[] = {"type", "points", "velocity"};
constexpr std::string_view kRobotSpecKeys[] = {"name", "start", "yaw", "goal"};
constexpr std::string_view kRobotKeys[] = {"radius", "wheel_base", "max_wheel_speed", "max_wheel_accel"};
constexpr std::string_view kSensorKeys[] = {"model", "range", "fov", "rays", "range_min", "noise", "dropout"};
constexpr std::string_view kSwarmKeys[] = {"share", "comm_range", "latency"};
constexpr std::string_view kSimKeys[] = {"dt", "max_time", "goal_tolerance", "seed"};

std::vector<Vec2> read_points(const Reader& r, const Field& f) {
  std::vector<Vec2> points;
  for (const Field& item : r.list(f, "a list of points [[x, y], ...]")) points.push_back(r.point(item));
  return points;
}

// {type: grid, file: PATH, unknown: occupied | free, resolution, origin}: PATH relative to the
// scenario file. An error in the grid's own files is reported on the `file` key, naming them.
Grid read_grid(const Reader& r, const Map& m) {
  const Field file_field = r.require(m, "file");
  const std::string name = r.string(file_field);
  if (name.empty()) r.fail(file_field, "must name a map file");
  GridReadOptions options;
  if (auto u = m.get("unknown")) {
    const std::string v = r.string(*u);
    if (v != "occupied" && v != "free") r.fail(*u, "must be occupied or free, got " + describe(u->node));
    options.unknown_occupied = v == "occupied";
  }
  std::filesystem::path path = name;
  if (path.is_relative()) path = std::filesystem::path(r.file()).parent_path() / path;
  if (path.extension() != ".map") {
    for (const std::string_view key : {"resolution", "origin"}) {
      if (auto f = m.get(key)) r.fail(*f, "only a MovingAI .map takes " + std::string(key) + ": a map_server map has its own");
    }
  }
  if (auto f = m.get("resolution")) {
    options.resolution = r.number(*f);
    if (!(*options.resolution > 0.0)) r.fail(*f, "must be > 0, got " + describe(f->node));
  }
  if (auto f = m.get("origin")) options.origin = r.point(*f);
  try {
    return read_grid_file(path.lexically_normal(), options);
  } catch (const ScenarioError& e) {
    r.fail(file_field, e.what());
  }
}

Obstacle read_obstacle(const Reader& r, const Field& f) {
  const Map m = r.map(f, "an obstacle map {type: ..., ...}");
  const Field type_field = r.require(m, "type");
  const std::string type = r.string(type_field);
  Obstacle obstacle;
  if (type == "circle") {
    r.only(m, kCircleKeys, "a circle");
    obstacle.shape =
        Circle{.center = r.point(r.require(m, "center")), .radius = r.number(r.require(m, "radius"))};
  } else if (type == "wall") {
    r.only(m, kWallKeys, "a wall");
    Wall wall{.points = read_points(r, r.require(m, "points"))};
    if (auto t = m.get("thickness")) wall.thickness = r.number(*t);
    obstacle.shape = std::move(wall);
  } else if (type == "polygon") {
    r.only(m, kPolygonKeys, "a polygon");
    obstacle.shape = Polygon{.points = read_points(r, r.require(m, "points"))};
  } else if (type == "grid") {
    r.only(m, kGridKeys, "a grid");
    obstacle.shape = read_grid(r, m);
  } else {
    r.fail(type_field,
           "unknown obstacle type " + describe(type_field.node) + " (known: circle, wall, polygon, grid)");
  }
  if (auto v = m.get("velocity")) obstacle.velocity = r.point(*v);
  return obstacle;
}

RobotSpec read_robot_spec(const Reader& r, const Field& f) {
  const Map m = r.map(f, "a robot map {name: ..., start: [x, y]}");
  r.only(m, kRobotSpecKeys, "a robot");
  RobotSpec spec;
  spec.name = r.string(r.require(m, "name"));
  spec.start = r.point(r.require(m, "start"));
  if (auto yaw = m.get("yaw")) spec.yaw = r.number(*yaw);
  if (auto goal = m.get("goal")) spec.goal = r.point(*goal);
  return spec;
}

// Sets *out from key when present.
void read_number(const Reader& r, const Map& m, std::string_view key, double* out) {
  if (auto f = m.get(key)) *out = r.number(*f);
}

PlannerConfig read_planner(const Reader& r, const Field& f) {
  const Map m = r.map(f, "a map like {name: apf, ...}");
  PlannerConfig config;
  config.name = r.string(r.require(m, "name"));
  for (const Map::Entry& e : m.entries()) {
    if (e.key == "name") continue;
    double v = 0.0;
    bool b = false;
    const YAML::Node& node = e.value.node;
    if (node.IsScalar() && !is_quoted(node) && YAML::convert<double>::decode(node, v)) {
      if (!std::isfinite(v)) r.fail(e.value, "must be a finite number, got " + describe(node));
      config.params.emplace_back(e.key, v);
    } else if (node.IsScalar() && !is_quoted(node) && YAML::convert<bool>::decode(node, b)) {
      config.params.emplace_back(e.key, b ? 1.0 : 0.0);
    } else {
      r.fail(e.value, "must be a number or a boolean, got " + describe(node));
    }
  }
  return config;
}

Scenario read_scenario(const Reader& r, const YAML::Node& root) {
  const Field top{root, "", root.Mark()};
  const Map m = r.map(top, "a map with name, bounds and robots");
  r.only(m, kTopKeys);

  Scenario s;
  s.name = r.string(r.require(m, "name"));
  if (auto f = m.get("description")) s.description = r.string(*f);
  if (auto f = m.get("goal")) s.goal = r.point(*f);
  if (auto f = m.get("obstacles")) {
    for (const Field& item : r.list(*f, "a list of obstacles")) s.obstacles.push_back(read_obstacle(r, item));
  }
  if (auto f = m.get("bounds")) {
    const std::vector<double> b = r.numbers(*f, 4, "a list of 4 numbers [xmin, ymin, xmax, ymax]");
    s.bounds = {{b[0], b[1]}, {b[2], b[3]}};
  } else {
    // Grids give the extent: the union of their boxes.
    bool any = false;
    for (const Obstacle& o : s.obstacles) {
      if (!std::holds_alternative<Grid>(o.shape)) continue;
      const Aabb box = bounding_box(o.shape);
      s.bounds = any ? Aabb{{std::min(s.bounds.min.x, box.min.x), std::min(s.bounds.min.y, box.min.y)},
                            {std::max(s.bounds.max.x, box.max.x), std::max(s.bounds.max.y, box.max.y)}}
                     : box;
      any = true;
    }
    if (!any) r.fail(child_path(m.self().path, "bounds"), m.self().mark, "required key is missing (only a grid can stand in for it)");
  }
  for (const Field& item : r.list(r.require(m, "robots"), "a list of robots")) {
    s.robots.push_back(read_robot_spec(r, item));
  }
  if (auto f = m.get("robot")) {
    const Map robot = r.map(*f);
    r.only(robot, kRobotKeys);
    read_number(r, robot, "radius", &s.robot.radius);
    read_number(r, robot, "wheel_base", &s.robot.wheel_base);
    read_number(r, robot, "max_wheel_speed", &s.robot.max_wheel_speed);
    read_number(r, robot, "max_wheel_accel", &s.robot.max_wheel_accel);
  }
  if (auto f = m.get("sensor")) {
    const Map sensor = r.map(*f);
    r.only(sensor, kSensorKeys);
    if (auto model = sensor.get("model")) {
      const std::string name = r.string(*model);
      const std::optional<SensorModel> kind = sensor_model_named(name);
      if (!kind) r.fail(*model, "must be omni or lidar, got " + describe(model->node));
      s.sensor.model = *kind;
    }
    for (const Map::Entry& e : sensor.entries()) {
      if (e.key == "model") continue;
      // The lidar's keys say nothing of an omni sensor: given there, they are a mistake.
      if (e.key != "range" && s.sensor.model != SensorModel::Lidar) r.fail(e.value, "only for model: lidar");
      if (const std::string error = set_sensor_key(s.sensor, e.key, r.number(e.value)); !error.empty()) {
        r.fail(e.value, error);
      }
    }
  }
  if (auto f = m.get("planner")) s.planner = read_planner(r, *f);
  if (auto f = m.get("swarm")) {
    const Map swarm = r.map(*f);
    r.only(swarm, kSwarmKeys);
    if (auto share = swarm.get("share")) s.swarm.share = r.boolean(*share);
    if (auto range = swarm.get("comm_range")) {
      if (range->node.IsNull()) {
        s.swarm.comm_range.reset();
      } else {
        s.swarm.comm_range = r.number(*range);
      }
    }
    read_number(r, swarm, "latency", &s.swarm.latency);
  }
  if (auto f = m.get("sim")) {
    const Map sim = r.map(*f);
    r.only(sim, kSimKeys);
    read_number(r, sim, "dt", &s.sim.dt);
    read_number(r, sim, "max_time", &s.sim.max_time);
    if (auto tol = sim.get("goal_tolerance")) s.sim.goal_tolerance = r.number(*tol);
    if (auto seed = sim.get("seed")) s.sim.seed = r.non_negative_integer(*seed);
  }
  return s;
}

// Where the value at a key path ("obstacles[2].points[0]") is in the tree; when the path runs
// out of the tree (a default that was never written), the deepest node on the way.
YAML::Mark locate(const YAML::Node& root, std::string_view path) {
  YAML::Node node = root;
  YAML::Mark mark = root.Mark();
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos) break;
      std::size_t index = 0;
      const auto result = std::from_chars(path.data() + i + 1, path.data() + close, index);
      if (result.ec != std::errc() || !node.IsSequence() || index >= node.size()) break;
      node = node[index];
      if (!node.IsNull() && !node.Mark().is_null()) mark = node.Mark();
      i = close + 1;
      continue;
    }
    const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
    const std::string_view key = path.substr(i, end - i);
    if (!node.IsMap()) break;
    bool found = false;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        mark = value_mark(it->first, it->second);
        node = it->second;
        found = true;
        break;
      }
    }
    if (!found) break;
    i = end;
  }
  return mark;
}

// Where each document of the stream starts, for the first few documents only. yaml-cpp 0.7.0's
// parser does not consume a stray ',' outside a flow collection: every further
// HandleNextDocument returns another empty document at the same place, which is why LoadAll
// never returns on such a file (yaml-cpp issue #1040, fixed upstream by PR #1319, not in
// Debian 12). Stopping after a few documents, and at a document that starts where the one
// before did, bounds the work whatever the text.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The one document of text, or a ScenarioError: none, more than one, or a token the parser
// would loop on.
YAML::Node single_document(const Reader& reader, const std::string& text) {
  DocumentStarts starts;
  {
    std::istringstream in(text);
    YAML::Parser parser(in);
    for (int k = 0; k < 3 && parser.HandleNextDocument(starts); ++k) {
      const std::size_t n = starts.starts.size();
      if (n >= 2 && starts.starts[n - 1].pos == starts.starts[n - 2].pos) {
        const YAML::Mark& at = starts.starts[n - 1];
        const auto pos = static_cast<std::size_t>(std::max(at.pos, 0));
        const std::string token = pos < text.size() ? text.substr(pos, 1) : std::string();
        reader.fail("", at, "invalid yaml: unexpected '" + shown(token) + "' where a document should start");
      }
    }
  }
  if (starts.starts.size() > 1) {
    reader.fail("", starts.starts[1], "more than one yaml document: a file holds one scenario");
  }
  YAML::Node root = YAML::Load(text);
  if (starts.starts.empty() || root.IsNull()) {
    reader.fail("", YAML::Mark::null_mark(), "empty file: expected a map with name, bounds and robots");
  }
  return root;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, std::string field, int line, int column,
                             const std::string& message)
    : InputError(field, format_line(file, field, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::optional<SensorModel> sensor_model_named(std::string_view name) {
  if (name == "omni") return SensorModel::Omni;
  if (name == "lidar") return SensorModel::Lidar;
  return std::nullopt;
}

std::string set_sensor_key(SensorParams& sensor, std::string_view key, double value) {
  if (key == "rays") {
    // Checked here, before the cast: a huge or fractional count has no int to hold it.
    if (!(value >= 1.0 && value <= kMaxLidarRays) || value != std::floor(value)) {
      return "must be a whole number in [1, " + std::to_string(kMaxLidarRays) + "], got " + number_text(value);
    }
    sensor.rays = static_cast<int>(value);
    return {};
  }
  double* field = key == "range"       ? &sensor.range
                  : key == "fov"       ? &sensor.fov
                  : key == "range_min" ? &sensor.range_min
                  : key == "noise"     ? &sensor.noise
                  : key == "dropout"   ? &sensor.dropout
                                       : nullptr;
  if (field == nullptr) return "unknown sensor key (known: range, fov, rays, range_min, noise, dropout)";
  *field = value;
  return {};
}

std::string sensor_spec(const SensorParams& s) {
  if (s.model == SensorModel::Omni) return "omni";
  std::string out = "lidar[fov=" + number_text(s.fov) + ",rays=" + std::to_string(s.rays);
  if (s.range_min != 0.0) out += ",range_min=" + number_text(s.range_min);
  if (s.noise != 0.0) out += ",noise=" + number_text(s.noise);
  if (s.dropout != 0.0) out += ",dropout=" + number_text(s.dropout);
  return out + "]";
}

SensorParams parse_sensor_spec(std::string_view spec, SensorParams base, const std::string& field) {
  // A command line's value: each line names the option (and key) itself, "--sensor fov: ...".
  const auto bad = [](const std::string& where, const std::string& what) { throw InputError(where, where + ": " + what); };
  const std::size_t open = spec.find('[');
  const std::string name(spec.substr(0, open));
  const std::optional<SensorModel> model = sensor_model_named(name);
  if (!model) bad(field, "must be omni or lidar[KEY=VALUE,...], got '" + shown(std::string(spec)) + "'");
  base.model = *model;
  if (open == std::string_view::npos) return base;
  if (spec.back() != ']') bad(field, "a list of keys must end with ']', got '" + shown(std::string(spec)) + "'");
  std::string_view rest = spec.substr(open + 1, spec.size() - open - 2);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const std::size_t eq = item.find('=');
    const std::string key(item.substr(0, eq));
    const std::string where = field + " " + key;
    if (eq == std::string_view::npos) bad(where, "must be KEY=VALUE");
    if (key != "range" && *model != SensorModel::Lidar) bad(where, "only for lidar");
    const std::string text(item.substr(eq + 1));
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value)) {
      bad(where, "must be a finite number, got '" + shown(text) + "'");
    }
    if (const std::string error = set_sensor_key(base, key, value); !error.empty()) bad(where, error);
  }
  return base;
}

Scenario parse_scenario(std::string_view text, const std::string& file) {
  const Reader reader(file);
  YAML::Node root;
  try {
    root = single_document(reader, std::string(text));
  } catch (const ScenarioError&) {
    throw;
  } catch (const YAML::Exception& e) {
    reader.fail("", e.mark, "invalid yaml: " + e.msg);
  } catch (const std::exception& e) {
    reader.fail("", YAML::Mark::null_mark(), std::string("invalid yaml: ") + e.what());
  }

  Scenario scenario;
  try {
    scenario = read_scenario(reader, root);
  } catch (const ScenarioError&) {
    throw;
  } catch (const YAML::Exception& e) {
    reader.fail("", e.mark, e.msg);
  } catch (const std::exception& e) {
    reader.fail("", YAML::Mark::null_mark(), e.what());
  }

  try {
    validate(scenario);
  } catch (const InputError& e) {
    const YAML::Mark mark = e.field().empty() ? YAML::Mark::null_mark() : locate(root, e.field());
    reader.fail(e.field(), mark, e.what());
  } catch (const std::exception& e) {
    reader.fail("", YAML::Mark::null_mark(), e.what());
  }
  return scenario;
}

std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw ScenarioError(file, "", 0, 0, "no such file");
  }
  if (status.type() == std::filesystem::file_type::directory) {
    throw ScenarioError(file, "", 0, 0, "is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(file, "", 0, 0, "cannot open the file for reading");
  // Read by chunks up to one byte past the limit, so a device (/dev/zero) or a huge file stops
  // there instead of filling memory.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= max_bytes) {
    in.read(chunk, static_cast<std::streamsize>(std::min(sizeof chunk, max_bytes + 1 - text.size())));
    const auto got = static_cast<std::size_t>(in.gcount());
    text.append(chunk, got);
    if (got == 0 || !in) break;
  }
  if (in.bad()) throw ScenarioError(file, "", 0, 0, "cannot read the file");
  if (text.size() > max_bytes) {
    throw ScenarioError(file, "", 0, 0, "too large: more than " + std::to_string(max_bytes) + " bytes");
  }
  return text;
}

Scenario with_overrides(Scenario scenario, const RunOverrides& o, const std::string& file) {
  // Another planner's parameters do not apply: it runs with its defaults, then the overrides.
  scenario.planner = apply_planner(scenario.planner, o.planner, o.params);
  if (o.seed) scenario.sim.seed = *o.seed;
  if (o.share) scenario.swarm.share = *o.share;
  if (!o.sensor.empty()) {
    // The spec is the command line's, not the file's: its error names the option alone.
    scenario.sensor = parse_sensor_spec(o.sensor, scenario.sensor, o.sensor_label);
  }
  try {
    validate(scenario);
  } catch (const InputError& e) {
    std::string where = e.field() == "planner.name" ? o.planner_label : e.field();
    for (const auto& [key, value] : o.params) {
      if (e.field() == "planner." + key) where = o.param_label + key;
    }
    if (!o.sensor.empty() && where.starts_with("sensor.")) where = o.sensor_label + " " + where.substr(7);
    throw ScenarioError(file, where, 0, 0, e.what());
  }
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_text_file(path, kMaxScenarioBytes);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    throw ScenarioError(path.string(), "", 0, 0, std::string("cannot read the file: ") + e.what());
  }
  return parse_scenario(text, path.string());
}

std::string with_absolute_grid_paths(std::string_view text, const Scenario& scenario) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception&) {
    return std::string(text);
  }
  const YAML::Node obstacles = root.IsMap() ? root["obstacles"] : YAML::Node();
  if (!obstacles || !obstacles.IsSequence()) return std::string(text);
  // Splice each grid's resolved path over its `file` value, last first so the earlier
  // positions stay valid; everything else stays byte for byte as given.
  struct Edit {
    std::size_t pos;
    std::size_t length;
    std::string value;
  };
  std::vector<Edit> edits;
  for (std::size_t i = 0; i < obstacles.size() && i < scenario.obstacles.size(); ++i) {
    const auto* grid = std::get_if<Grid>(&scenario.obstacles[i].shape);
    const YAML::Node item = obstacles[i];
    if (grid == nullptr || !item.IsMap() || !item["file"] || !item["file"].IsScalar()) continue;
    const YAML::Node file = item["file"];
    const std::size_t pos = static_cast<std::size_t>(file.Mark().pos);
    if (pos >= text.size()) continue;
    std::size_t length = file.Scalar().size();
    const char q = text[pos];
    if (q == '"' || q == '\'') {
      std::size_t end = pos + 1;
      while (end < text.size() && text[end] != q) end += text[end] == '\\' && q == '"' ? 2 : 1;
      length = end + 1 - pos;
    }
    if (pos + length > text.size()) continue;
    std::string absolute = std::filesystem::absolute(grid->data->source).lexically_normal().string();
    std::string quoted = "\"";
    for (char c : absolute) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    quoted += '"';
    edits.push_back({pos, length, std::move(quoted)});
  }
  std::string out(text);
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.pos > b.pos; });
  for (const Edit& e : edits) out.replace(e.pos, e.length, e.value);
  return out;
}

}  // namespace forage::io
