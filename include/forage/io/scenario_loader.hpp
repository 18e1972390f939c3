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

/// What a run changes in a loaded scenario: `forage run --planner --param --seed --share`, and
/// forage.run() in Python.
struct RunOverrides {
  std::string planner;  ///< "" = the file's
  std::vector<std::pair<std::string, double>> params;  ///< over the planner's (apply_planner)
  std::optional<std::uint64_t> seed;
  std::optional<bool> share;
  /// How a message names the planner override, and a parameter override before its key.
  std::string planner_label = "--planner";
  std::string param_label = "--param ";
};

/// scenario with the overrides, validated. A bad value is a ScenarioError naming file and the
/// key path, or the override's label when an override gave it.
Scenario with_overrides(Scenario scenario, const RunOverrides& overrides, const std::string& file);

/// The scenario text with the `file` of every grid obstacle replaced by the absolute path the
/// loader resolved (a double-quoted scalar), the rest byte for byte as given: what a run
/// directory keeps as scenario.yaml, so that it loads from anywhere. Text without grids comes
/// back unchanged.
std::string with_absolute_grid_paths(std::string_view text, const Scenario& scenario);

/// The largest scenario file read [bytes]: 16 MiB, far above any scenario of the stated
/// limits written by hand or by `forage generate`, and small enough to parse in seconds.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;
/// The largest file forage reads back (a run's trajectory.csv, a bench's runs.csv) [bytes].
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 30;

/// Reads a whole file as text; throws ScenarioError naming it when it cannot, or when it holds
/// more than max_bytes (it reads no further, so a device such as /dev/zero ends too).
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace forage::io
