#pragma once
// Where an output came from: forage's version, the command line, the machine, and a hash that
// names a planner's resolved parameters. summary.json, report.md and runs.csv record them.

#include <string>

#include "forage/planning/scale.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

/// FORAGE_VERSION (forage/version.hpp): the project's version, `+` and `git describe` of the
/// tree forage was built from.
std::string forage_version();

/// This process's command line, shell-quoted where needed, read back from /proc so that the
/// library needs no access to main's argv ("" where /proc is not mounted).
std::string command_line();

/// "HOST, N cores, CPU MODEL" of this machine.
std::string machine_description();

/// Who made an output: shown in it, and the only part of it not computed from the run.
struct Provenance {
  std::string command;                    ///< command_line()
  std::string machine;                    ///< machine_description()
  std::string version = forage_version();
};

/// 16 hex digits, FNV-1a 64 of the planner's name and every parameter with its value resolved
/// for the scale (planner_params(), the shortest text of each number): two runs with the same
/// hash ran the same planner with the same parameters, whatever was written out and what was
/// left to a default. Throws InputError as validate_planner().
std::string planner_params_hash(const PlannerConfig& config, const Scale& scale);

}  // namespace forage::io
