#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "forage/error.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_writer.hpp"
#include "forage/metrics/optimal_path.hpp"
#include "forage/generators/generators.hpp"

namespace forage::cli {

namespace {

struct GenerateArgs {
  std::string kind;
  std::uint64_t seed = 1;
  int size = 0;
  double scale = 1.0;
  std::string out;
};

int generate(const GenerateArgs& a, bool size_given) {
  const GeneratorKind kind = *generator_from_string(a.kind);
  Scenario s;
  try {
    if (kind == GeneratorKind::Rooms) {
      if (size_given) throw UsageError("--size: rooms have no size; use --scale");
      s = forage::generate_rooms(a.seed, a.scale);
    } else {
      s = forage::generate(kind, a.seed, size_given ? std::optional<int>(a.size) : std::nullopt);
    }
  } catch (const InputError& e) {
    throw UsageError(std::string(kind == GeneratorKind::Rooms ? "--scale: " : "--size: ") + e.what());
  }
  io::require_writable_file(a.out);
  io::write_file_atomic(a.out, io::scenario_yaml(s));
  if (kind == GeneratorKind::Swarm) {
    // Many robots, one world: the first robot's optimal way would say little, slowly.
    fmt::print("{}: {} robots, {} obstacles in {:.0f} m x {:.0f} m -> {}\n", s.name, s.robots.size(),
               s.obstacles.size(), s.bounds.max.x - s.bounds.min.x, s.bounds.max.y - s.bounds.min.y, a.out);
  } else {
    fmt::print("{}: {} obstacles, optimal length {:.1f} m -> {}\n", s.name, s.obstacles.size(),
               optimal_length(s, 0).value_or(0.0), a.out);
  }
  return kExitOk;
}

}  // namespace

Action add_generate_command(CLI::App& app) {
  auto a = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "Write a random, solvable scenario");
  cmd->add_option("kind", a->kind, "forest | traps | maze | rooms | swarm")
      ->required()
      ->check(CLI::IsMember({"forest", "traps", "maze", "rooms", "swarm"}));
  cmd->add_option("--seed", a->seed, "Random seed")->required()->check(seed_validator());
  cmd->add_option("--size", a->size,
                  fmt::format("forest: discs (default {}), traps: pockets (default {}), maze: cells per side (default {}), "
                              "swarm: robots, 100 to {} (default {})",
                              kDefaultForestSize, kDefaultTrapsSize, kDefaultMazeSize, kMaxSwarmRobots, kDefaultSwarmSize));
  cmd->add_option("--scale", a->scale, "rooms: the length unit S [m], 0.01 to 100 (default 1; robot radius 0.2 S)");
  cmd->add_option("--out", a->out, "Scenario file to write (YAML)")->required();
  return [cmd, a]() { return *cmd ? generate(*a, cmd->count("--size") > 0) : -1; };
}

}  // namespace forage::cli
