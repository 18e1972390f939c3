#pragma once
// Reads scenario YAML (docs/scenario_format.md) into a validated Scenario. Every rejection is
// one ScenarioError whose what() is a single line:
//   FILE:LINE:COLUMN: KEY.PATH: what is wrong
// (LINE:COLUMN are 1-based and present whenever yaml-cpp gives a position).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "forage/error.hpp"
#include "forage/validation/validate.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

class ScenarioError : public InputError {
 public:
  ScenarioError(std::string file, std::string field, int line, int column, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      ///< 1-based, 0 when unknown
  int column() const { return column_; }  ///< 1-based, 0 when unknown
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

/// Parses and validates scenario text; file is used only in messages.
Scenario parse_scenario(std::string_view text, const std::string& file);

/// Reads, parses and validates a scenario file. A missing or unreadable file is a ScenarioError.
Scenario load_scenario(const std::filesystem::path& path);

/// What a run changes in a loaded scenario: `forage run --planner --param --seed --share
/// --sensor` (and forage agent and swarm), and forage.run() in Python.
struct RunOverrides {
  std::string planner;  ///< "" = the file's
  std::vector<std::pair<std::string, double>> params;  ///< over the planner's (apply_planner)
  std::optional<std::uint64_t> seed;
  std::optional<bool> share;
  /// A sensor spec over the file's sensor (parse_sensor_spec: "omni", "lidar[fov=4.71,...]");
  /// "" = the file's.
  std::string sensor;
  /// How a message names the planner override, a parameter override before its key, and the
  /// sensor override (before a key of it).
  std::string planner_label = "--planner";
  std::string param_label = "--param ";
  std::string sensor_label = "--sensor";
};

/// scenario with the overrides, validated. A bad value is a ScenarioError naming file and the
/// key path, or the override's label when an override gave it; a sensor spec that does not
/// parse is parse_sensor_spec's InputError, under sensor_label.
Scenario with_overrides(Scenario scenario, const RunOverrides& overrides, const std::string& file);

/// The scenario text with the `file` of every grid obstacle replaced by the absolute path the
/// loader resolved (a double-quoted scalar), the rest byte for byte as given: what a run
/// directory keeps as scenario.yaml, so that it loads from anywhere. Text without grids comes
/// back unchanged.
std::string with_absolute_grid_paths(std::string_view text, const Scenario& scenario);

/// The sensor model of a name ("omni", "lidar"); none for any other.
std::optional<SensorModel> sensor_model_named(std::string_view name);
/// Sets one key of a sensor (range, fov, rays, range_min, noise, dropout) from a number; returns
/// what is wrong ("" when it was set): an unknown key, or rays that are not a whole number in
/// range. The rest is checked by validate().
std::string set_sensor_key(SensorParams& sensor, std::string_view key, double value);
/// A sensor as given on the command line, "omni" or "lidar[KEY=VALUE,...]" (e.g.
/// "lidar[fov=4.71,rays=720,noise=0.01]"), over base: the keys not given keep base's values
/// (the range, say). Throws InputError whose what() names field (and the key) and what is wrong,
/// "--sensor fov: must be a finite number, got 'x'"; validate() checks values.
SensorParams parse_sensor_spec(std::string_view spec, SensorParams base, const std::string& field = "--sensor");

/// The spec of a sensor, as parse_sensor_spec reads it back: "omni", or "lidar[fov=F,rays=N]"
/// with range_min, noise and dropout when not 0 (the range is the scenario's own).
std::string sensor_spec(const SensorParams& sensor);

/// The largest scenario file read [bytes]: 16 MiB, far above any scenario of the stated
/// limits written by hand or by `forage generate`, and small enough to parse in seconds.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;
/// The largest file forage reads back (a run's trajectory.csv, a bench's runs.csv) [bytes].
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 30;

/// Reads a whole file as text; throws ScenarioError naming it when it cannot, or when it holds
/// more than max_bytes (it reads no further, so a device such as /dev/zero ends too).
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace forage::io
