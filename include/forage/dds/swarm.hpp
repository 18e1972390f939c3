#pragma once
// A swarm of processes over Eclipse Cyclone DDS: one agent process a robot, and a recorder that
// follows them all. An agent runs the per-robot step of Simulation (sim/robot_step.hpp) for its
// robot: the world's obstacles come from the scenario, the other robots only from their poses on
// DDS, and virtual obstacles and map cells through a board fed from DDS. docs/dds.md gives the
// topics, their types and QoS, and the lockstep protocol.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"

namespace forage::dds {

enum class ClockMode : std::uint8_t {
  /// The recorder publishes tick k once it has every live robot's state of tick k - 1, and agents
  /// compute tick k from those: Simulation's two-phase tick, so the trajectories equal its own.
  Lockstep,
  /// Every agent steps at wall-clock rate (one tick each sim.dt seconds) from the latest poses
  /// it has received, as real robots do. Not deterministic.
  Realtime,
};

struct DdsOptions {
  std::uint32_t domain = 0;  ///< DDS domain id, 0-232; processes see only their own domain
  ClockMode clock = ClockMode::Lockstep;
  /// Wall time without a state from a robot's agent after which the recorder marks the robot
  /// lost and the others stop sensing it [s], > 0. Long enough that a loaded machine's pauses
  /// are not taken for a death: a robot lost by mistake changes a lockstep run.
  double lost_timeout = 10.0;
  /// Wall time the recorder waits for every agent's first state before it starts [s], > 0.
  double join_timeout = 30.0;
  /// Wall time an agent waits for the recorder's clock before it gives up [s], > 0.
  double clock_timeout = 60.0;
};

/// Runs robot `robot` of a validated scenario until the recorder stops the run. Throws
/// std::runtime_error when DDS cannot start or the clock falls silent for clock_timeout.
void run_agent(const Scenario& scenario, std::size_t robot, const DdsOptions& options);

/// What the recorder saw: the run's trace (as Simulation's), the robots marked lost, and the
/// received samples it dropped, by reason (summary.json's "dds_dropped").
struct Recording {
  Trace trace;
  std::vector<std::string> lost;
  std::map<std::string, std::uint64_t> dropped;
};

/// Follows every robot of a validated scenario until all have ended or are lost.
Recording run_recorder(const Scenario& scenario, const DdsOptions& options);

}  // namespace forage::dds
