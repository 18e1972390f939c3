#pragma once
// forage's topics over Cyclone DDS (C API), wrapped so that the rest sees C++ values only. Every
// received sample is checked before anyone sees it (SampleGuard); the ones that fail are
// dropped and counted by reason. docs/dds.md lists the topics, types and QoS.

#include <dds/dds.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "forage/planning/planner.hpp"
#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"

namespace forage::dds {

/// A DDS entity, deleted (with its children) on destruction.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e);
  ~Entity();
  Entity(Entity&& o) noexcept : e_(o.e_) { o.e_ = 0; }
  Entity& operator=(Entity&& o) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return e_; }

 private:
  dds_entity_t e_ = 0;
};

/// A robot's state after a tick, as sent on rt/forage/robot_state.
struct StateMsg {
  std::uint32_t robot = 0;
  std::uint64_t tick = 0;
  Pose pose;
  double v_left = 0.0, v_right = 0.0;
  RobotStatus status = RobotStatus::Running;
  PlanStatus plan_status = PlanStatus::Moving;
  bool moved = false, collided = false, local_minimum = false;
  double clearance = 0.0;
  std::string mode;
  std::uint32_t virtual_obstacles = 0, map_cells = 0;
};

/// Items of one robot at one tick (virtual obstacles or map cells), stamped with robot and t.
template <class T>
struct ItemsMsg {
  std::uint32_t robot = 0;
  std::uint64_t tick = 0;
  std::vector<T> items;
  double age = 0.0;  ///< wall time from its writing to its taking [s] (one clock: one machine)
};

struct ClockMsg {
  std::uint64_t tick = 0;
  bool stop = false;
  std::vector<std::uint32_t> lost;
};

struct StatusMsg {
  std::uint32_t robot = 0;
  RobotStatus status = RobotStatus::Running;
};

/// What one sender (a DDS writer) may make a receiver handle on one topic, per second.
struct SenderLimits {
  double samples = 2'000;   ///< samples [1/s]; a lockstep run's agent sends one a tick, and resends
  double items = 100'000;   ///< virtual obstacles or map cells [1/s]
};

/// The first check of a sample, in Cyclone's receive path before the reader keeps it (a topic
/// filter): a known robot name and the sender's rate. A flood from one writer then cannot push
/// other writers' samples out of a keep-last history or fill a keep-all one. Thread-safe.
class Gate {
 public:
  Gate(const std::unordered_map<std::string, std::uint32_t>& names, SenderLimits limits)
      : names_(names), limits_(limits) {}
  bool admit(const char* robot, dds_instance_handle_t writer, std::size_t items);
  std::uint64_t unknown() const { return unknown_; }
  std::uint64_t limited() const { return limited_; }

 private:
  const std::unordered_map<std::string, std::uint32_t>& names_;
  SenderLimits limits_;
  struct Window {
    std::chrono::steady_clock::time_point start;
    double samples = 0, items = 0;
  };
  std::mutex mutex_;
  std::unordered_map<dds_instance_handle_t, Window> windows_;
  std::atomic<std::uint64_t> unknown_ = 0, limited_ = 0;
};

/// Checks samples and counts the dropped ones by reason. A robot name is bound to the DDS
/// participant that first sent a valid sample under it: samples naming it from another
/// participant are dropped.
class SampleGuard {
 public:
  explicit SampleGuard(const Scenario& scenario);
  /// The index of a known robot name, or none (counted).
  std::optional<std::uint32_t> robot(const char* name);
  /// False (counted) when participant is not the one bound to robot i.
  bool owner(std::uint32_t i, const dds_guid_t& participant);
  bool state(const StateMsg& s);                  ///< finite, in bounds, plausible speeds
  bool virtual_obstacle(const VirtualObstacle& v);
  bool map_cell(const MapCell& c);
  bool tick(std::uint64_t tick);                  ///< not beyond the scenario's last tick
  void drop(const std::string& reason, std::uint64_t n = 1) { dropped_[reason] += n; }
  const std::map<std::string, std::uint64_t>& dropped() const { return dropped_; }
  const std::unordered_map<std::string, std::uint32_t>& names() const { return names_; }

 private:
  const Scenario& scenario_;
  std::unordered_map<std::string, std::uint32_t> names_;
  std::vector<std::optional<dds_guid_t>> owners_;
  Aabb reach_;  // the bounds grown by a step and a body: a collided robot may stop just outside
  double max_speed_;
  std::uint64_t max_tick_;
  std::map<std::string, std::uint64_t> dropped_;
};

/// One participant with every forage topic, its writers and readers.
class Bus {
 public:
  /// Throws std::runtime_error naming the call when Cyclone DDS cannot start. The clock's
  /// reader only where it is read (agents): a reader whose samples nobody takes keeps waking
  /// wait(). robot_status has no reader here: it is for other subscribers (ROS 2 tools, logs).
  Bus(const Scenario& scenario, std::uint32_t domain, bool reads_clock);

  void write(const StateMsg& s, double dt);
  void write_virtual_obstacles(std::uint32_t robot, std::uint64_t tick, double dt, std::span<const VirtualObstacle> v);
  void write_map_cells(std::uint32_t robot, std::uint64_t tick, double dt, std::span<const MapCell> c);
  void write(const ClockMsg& c, double dt);
  void write(const StatusMsg& s, double t);

  /// Appends the valid samples received since the last call.
  void take(std::vector<StateMsg>& out);
  void take(std::vector<ItemsMsg<VirtualObstacle>>& out);
  void take(std::vector<ItemsMsg<MapCell>>& out);
  void take(std::vector<ClockMsg>& out);

  /// Waits until any reader has data or `seconds` have passed.
  void wait(double seconds);

  SampleGuard& guard() { return guard_; }
  /// Every sample dropped so far, by reason: the guard's and the gates'.
  std::map<std::string, std::uint64_t> dropped() const;
  dds_entity_t participant() const { return participant_.get(); }

 private:
  bool from_owner(dds_entity_t reader, const dds_sample_info_t& info, std::uint32_t robot);

  const Scenario& scenario_;
  SampleGuard guard_;
  // One a topic, before the participant: Cyclone's threads call them until it is deleted.
  Gate state_gate_, vo_gate_, cell_gate_, clock_gate_;
  Entity participant_;
  Entity state_t_, vo_t_, cell_t_, clock_t_, status_t_;
  Entity state_w_, vo_w_, cell_w_, clock_w_, status_w_;
  Entity state_r_, vo_r_, cell_r_, clock_r_;
  Entity waitset_;
  std::unordered_map<dds_instance_handle_t, dds_guid_t> participants_;  // of each remote writer
};

/// Time as builtin_interfaces/Time: whole seconds and nanoseconds.
std::pair<std::int32_t, std::uint32_t> to_stamp(double t);

}  // namespace forage::dds
