#pragma once
// The swarm's shared memory of virtual obstacles and of map cells (what robots learnt of the
// world: planning/memory_map.hpp), behind an interface: in memory now, a network bus later. Planners only read it (through Observation::virtual_obstacles); the simulation
// writes it in phase 2 of a tick, in robot order, so results never depend on robot order.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <unordered_map>
#include <vector>

#include "forage/sensing/map_layer.hpp"
#include "forage/sensing/observation.hpp"
#include "forage/world/scenario.hpp"

namespace forage {

class VirtualObstacleBoard {
 public:
  virtual ~VirtualObstacleBoard() = default;

  /// Phase 2: a robot's new virtual obstacles (item.robot names it). Its creator knows them
  /// at once; the others when the communication model delivers them. The simulation calls it
  /// (and publish_map) only for the robots that have something new, in robot order.
  virtual void publish(std::span<const VirtualObstacle> items) = 0;

  /// Phase 2, after every publish of the tick: delivers what the communication model allows at
  /// time t [s], given every robot's position and whether it is still in the world (1) or not (0).
  virtual void exchange(double t, std::span<const Vec2> positions, std::span<const std::uint8_t> in_world) = 0;

  /// What robot i knows now: its own virtual obstacles and those delivered to it, in the order
  /// it learnt them. Valid until the next publish or exchange.
  virtual std::span<const VirtualObstacle> known_by(std::uint32_t robot) const = 0;

  /// Every virtual obstacle published, in publication order.
  virtual std::span<const VirtualObstacle> all() const = 0;

  /// What robot i perceives of what it knows: the virtual obstacles whose rim lies within range
  /// of p, as a sensor perceives true obstacles, in the order it learnt them. out is cleared
  /// first. The default filters known_by(); a board may index them.
  virtual void query(std::uint32_t robot, Vec2 p, double range, std::vector<VirtualObstacle>& out) const;

  /// For a board whose known_by() lists only grow: their length, so that what a robot learnt
  /// since a query is known_by(robot) from the length it had then. kUnknown (the default) when
  /// the board cannot promise it, and then no query's answer is kept.
  static constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();
  virtual std::uint64_t known_count(std::uint32_t robot) const {
    (void)robot;
    return kUnknown;
  }

  /// Phase 2: a robot's newly learnt map cells (item.robot names it), delivered as virtual
  /// obstacles are. The default board shares none.
  virtual void publish_map(std::span<const MapCell> items) { (void)items; }
  /// The map cells robot i knows now, its own among them, in the order it learnt them; the list
  /// only grows. Valid until the next publish or exchange.
  virtual std::span<const MapCell> map_known_by(std::uint32_t robot) const {
    (void)robot;
    return {};
  }
  /// When every robot knows every map cell at once: all of them as one layer (map_known_by() is
  /// then empty); none otherwise.
  virtual const MapLayer* map_layer() const { return nullptr; }
};

/// The in-memory board with SwarmParams' communication model, the same for virtual obstacles
/// and map cells:
/// - share = false: each robot knows only its own;
/// - latency: another robot receives an item `latency` seconds after its creation, not before;
/// - comm_range: it receives it only at a tick when it is within comm_range of the creator and
///   both are in the world (none = unlimited; then delivery needs no creator).
/// With sharing, no range and no latency, every robot knows everything at every tick: the board
/// then keeps one list of virtual obstacles and one map layer for all, so its memory does not
/// grow with the number of robots. Of the virtual obstacles a robot knows, it plans with those of
/// the robots whose goal is its own (plan(), sim/robot_step.hpp): the board delivers by the
/// communication model only.
class LocalBoard final : public VirtualObstacleBoard {
 public:
  LocalBoard(const SwarmParams& params, std::size_t robots);

  void publish(std::span<const VirtualObstacle> items) override;
  void exchange(double t, std::span<const Vec2> positions, std::span<const std::uint8_t> in_world) override;
  std::span<const VirtualObstacle> known_by(std::uint32_t robot) const override;
  std::span<const VirtualObstacle> all() const override { return vos_.all; }
  void query(std::uint32_t robot, Vec2 p, double range, std::vector<VirtualObstacle>& out) const override;
  /// What a robot knows only grows.
  std::uint64_t known_count(std::uint32_t robot) const override { return known_by(robot).size(); }
  void publish_map(std::span<const MapCell> items) override;
  std::span<const MapCell> map_known_by(std::uint32_t robot) const override;
  const MapLayer* map_layer() const override { return everyone_knows_all_ ? &layer_ : nullptr; }

 private:
  /// One kind of shared item (it has .robot and .t) under the communication model.
  template <class T>
  struct Channel {
    std::vector<T> all;
    std::vector<std::vector<T>> known;               // per robot
    std::vector<std::vector<std::uint8_t>> delivered;  // per robot, per item of all
    std::size_t undelivered_from = 0;                // items before this index are known to every robot
    void publish(const T& item, bool everyone_knows_all, bool share);
    void exchange(const SwarmParams& params, double t, std::span<const Vec2> positions,
                  std::span<const std::uint8_t> in_world);
  };
  // Cell coordinates are clamped to +-2^30 (16 m cells: far beyond any coordinate validate()
  // accepts), so that the key, 32 bits each, never overflows.
  static constexpr double kMaxCellIndex = 1 << 30;
  static std::int64_t cell_index(double x) {
    return static_cast<std::int64_t>(std::clamp(std::floor(x / kCell), -kMaxCellIndex, kMaxCellIndex));
  }
  static std::int64_t cell_key(std::int64_t cx, std::int64_t cy) {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) | static_cast<std::uint32_t>(cy));
  }
  static std::int64_t key_x(std::int64_t key) { return key >> 32; }
  static std::int64_t key_y(std::int64_t key) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(key)); }
  SwarmParams params_;
  bool everyone_knows_all_;
  Channel<VirtualObstacle> vos_;
  Channel<MapCell> map_;
  // When everyone knows everything: every map cell ORed into one layer, held once for the swarm
  // (a list of every cell, read by every robot, costs robots x cells).
  MapLayer layer_;
  // When everyone knows everything: every virtual obstacle binned by the cell of its centre, for query().
  static constexpr double kCell = 16.0;  // [m]
  double max_radius_ = 0.0;
  // The box of occupied cells.
  std::int64_t min_cx_ = std::numeric_limits<std::int64_t>::max(), max_cx_ = std::numeric_limits<std::int64_t>::min();
  std::int64_t min_cy_ = std::numeric_limits<std::int64_t>::max(), max_cy_ = std::numeric_limits<std::int64_t>::min();
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace forage
