#pragma once
// Swarm bacterial foraging (planner `swbfo`), the thesis's Algorithm 4.1: `bfo` plus an escape
// from local minima that the whole swarm learns from.
//
// - Trap detection: a local minimum is declared when `patience` consecutive planning attempts
//   find no admissible candidate (the robot cannot lower both its cost and its distance to the
//   goal), or when the distance to the goal has not improved by `progress_distance` within
//   `progress_window` seconds (a robot kept busy by moving obstacles, say).
// - Retreat: the robot records p_vo, the trap point, and walks back along its own recorded
//   trajectory to the first point more than `dis` away from p_vo (thesis eq. 15), waypoint by
//   waypoint. Its recorded path is cut back to that point, so a second trap in the same pocket
//   sends it further back.
// - Virtual obstacle: there it places a circle of radius `vo_radius` at p_vo and publishes it to
//   the swarm board. From then on the circle repels like a sensed obstacle (the same Gaussian,
//   measured from its rim) in the cost of every robot that knows it. Several close together
//   build a forbidden area that fills the pocket.
//
// - Memory (memory = 1, the default, beyond the thesis; docs/algorithms/swbfo-memory.md): the
//   robot maps what it senses (planning/memory_map.hpp) and forages down the distance-to-goal
//   field over its map instead of the straight distance: e_d becomes the field's error, the
//   candidates and the safety test are BFO's, and virtual obstacles make the field dearer where
//   they lie. It does not retreat: a virtual obstacle marks where the way ahead proved closed.
//   Where it cannot step down the field it marks the way closed, and the field goes round; map
//   cells are shared with the swarm. When the solid cells it knows cut it off from its goal, it
//   ends `unreachable`.
//
// Departures from the thesis: those of `bfo`, the progress test above, which the thesis
// does not have, and memory; a virtual obstacle enters the cost only, never the body-safety
// check, so a robot is never walled in by one it stands in.

#include <array>
#include <optional>
#include <unordered_set>
#include <vector>

#include "forage/planning/bfo.hpp"
#include "forage/planning/memory_map.hpp"

namespace forage {

struct SwbfoParams : BfoParams {
  SwbfoParams() { w_obstacle = 0.32; }  // its own default for the reference robot (kSwbfoParamTable)
  double dis = 10.0;                ///< retreat distance from the trap point along the path [m], > 0; default 10 body diameters; longer escapes deeper pockets per trap
  double vo_radius = 5.0;           ///< radius of a virtual obstacle [m], > 0; default 5 body diameters; larger fills a pocket in fewer traps but may close real gaps
  double progress_window = 60.0;    ///< time within which the distance to the goal must improve [s], > 0; default 120 body times
  double progress_distance = 1.0;   ///< improvement that counts as progress [m], >= 0; default one body diameter
  double record_spacing = 0.5;      ///< spacing of the recorded path [m], > 0; default one radius
  double memory = 1;                ///< 1: map what is sensed and forage down its field; 0: the thesis's method alone
  double map_resolution = 0.25;     ///< cell size of the memory map [m], 0.05..10; default half a radius, which resolves the gaps a body with its margin passes; finer resolves narrower gaps, costs quadratically
  double unknown_cost = 2.0;        ///< cost of a metre of ground never seen, against 1 for ground seen free [-], >= 1; 1 is the plain free-space assumption, more follows the ways the swarm knows
};

inline constexpr ParamSpec<SwbfoParams> kSwbfoOwnParams[] = {
    {"dis", &SwbfoParams::dis, 0.0, kNoLimit, true, "m", "retreat distance from the trap point (memory 0)",
     "10·(2·radius)", [](const Scale& s) { return 10.0 * s.body(); }},
    {"vo_radius", &SwbfoParams::vo_radius, 0.0, kNoLimit, true, "m", "radius of a virtual obstacle",
     "5·(2·radius)", [](const Scale& s) { return 5.0 * s.body(); }},
    {"progress_window", &SwbfoParams::progress_window, 0.0, 1e6, true, "s",
     "time within which the distance to the goal must improve", "120·(2·radius) / max_wheel_speed",
     [](const Scale& s) { return 120.0 * s.body_time(); }},
    {"progress_distance", &SwbfoParams::progress_distance, 0.0, kNoLimit, false, "m",
     "improvement that counts as progress", "2·radius", [](const Scale& s) { return s.body(); }},
    {"record_spacing", &SwbfoParams::record_spacing, 0.0, kNoLimit, true, "m", "spacing of the recorded path",
     "radius", [](const Scale& s) { return s.radius; }},
    {"memory", &SwbfoParams::memory, 0.0, 1.0, false, "-", "1: map and descend its field; 0: the thesis's method"},
    {"map_resolution", &SwbfoParams::map_resolution, 0.05, 10.0, false, "m", "cell size of the memory map",
     "radius / 2, within 0.05..10", [](const Scale& s) { return std::clamp(0.5 * s.radius, 0.05, 10.0); }},
    {"unknown_cost", &SwbfoParams::unknown_cost, 1.0, 1e3, false, "-", "cost of unseen ground against seen free ground"},
};
/// bfo's keys and swbfo's own. swbfo's W_o is four times bfo's (1/e at 1.8 body diameters): the
/// thesis's width, summed over BARN's hundreds of small posts, pushed swbfo off every narrow way
/// (docs/defaults.md); bfo keeps the thesis's as the baseline it is.
inline constexpr auto kSwbfoParamTable =
    with_rule(extend_table<SwbfoParams>(kBfoParamTable, kSwbfoOwnParams), "w_obstacle", "0.08 / radius^2",
              [](const Scale& s) { return 0.08 / (s.radius * s.radius); });

/// Thesis eq. 15: the index of the last point of path, walking back from its end, that is more
/// than dis away from the trap point; 0 when none is (the path's start is then the best there is).
std::size_t retreat_index(std::span<const Vec2> path, Vec2 trap_point, double dis);

class SwbfoPlanner final : public LocalPlanner {
 public:
  SwbfoPlanner(const SwbfoParams& params, const PlannerContext& context);
  std::string_view name() const override { return "swbfo"; }
  PlanStep step(const Observation& obs) override;
  /// The memory map, with memory 1.
  const MemoryMap* memory() const override { return params_.memory != 0.0 ? &map_ : nullptr; }
  std::size_t memory_bytes() const override;
  /// Frees the field and what it was checked against; the map is kept, for memory().
  void finished() override;

 private:
  PlanStep forage(const Observation& obs);
  PlanStep start_retreat(const Observation& obs);
  bool is_jam(const Observation& obs) const;
  std::optional<VirtualObstacle> virtual_obstacle_at(Vec2 trap_point, const Observation& obs) const;
  PlanStep retreat(const Observation& obs);
  void reset_progress(const Observation& obs);
  bool path_blocked(const Observation& obs, Vec2 waypoint) const;
  // Memory mode.
  void remember(const Observation& obs, std::vector<MapCell>& fresh);
  PlanStep descend(const Observation& obs);
  double field_near(Vec2 p) const;
  std::pair<Vec2, double> waypoint(const Observation& obs) const;
  double stopping_speed(const Observation& obs) const;
  void refresh_field(const Observation& obs);
  /// Takes in the robot's distance to its goal: true when it has come no closer, by
  /// progress_distance, within progress_window.
  bool stalled(const Observation& obs);
  /// The field's window before it grows: twice the sensor range round robot and goal [m].
  static double first_window(const Observation& obs);
  /// Doubles the field's window (window_margin_), to every known cell past the arena's extent.
  void grow_window();
  void note_change(std::int32_t ix, std::int32_t iy, bool own);
  /// Lidar: the scan into the map's occupancy evidence (MemoryMap::integrate_scan).
  void remember_scan(const Observation& obs, std::vector<MapCell>& fresh);
  bool way_touched() const;
  std::optional<Vec2> choose_down_field(const Observation& obs, Rng& rng);
  void close_way(const Observation& obs, std::vector<MapCell>& fresh);

  SwbfoParams params_;
  PlannerContext context_;
  StepGuard guard_;
  Forager forager_;
  std::vector<Vec2> path_;           // recorded trajectory, record_spacing apart
  bool retreating_ = false;
  Vec2 trap_point_;
  std::size_t waypoint_ = 0;         // current retreat waypoint, an index into path_
  std::size_t retreat_goal_ = 0;     // where the retreat ends
  double retreat_blocked_since_ = -1.0;
  bool jammed_ = false;              // the trap had robots in it: no virtual obstacle
  double best_goal_distance_ = 0.0;  // progress test
  double best_time_ = 0.0;

  MemoryMap map_;
  GoalField field_;
  bool field_valid_ = false;
  double window_margin_ = 0.0;       // of the field's window round robot and goal [m]; infinite: all known
  bool map_changed_ = false;         // since the field was computed
  bool vos_changed_ = false;
  bool seen_changed_ = false;
  bool sensed_closure_ = false;      // its own sensing blocked cells since the field was computed
  bool seen_once_ = false;
  Vec2 seen_at_;
  std::vector<std::uint64_t> changed_;         // the cells changed since then
  mutable std::size_t changed_checked_ = 0;    // changed_[0, this) lie off way_cells_ (way_touched())
  std::unordered_set<std::uint64_t> way_cells_;  // the field's way down from where it was computed, grown by a cell
  double field_time_ = 0.0;
  bool mapped_once_ = false;
  Vec2 mapped_at_;
  double mapped_yaw_ = 0.0;
  double mapped_time_ = 0.0;
  std::size_t shared_read_ = 0;      // how much of obs.shared_map has been merged
  // The swarm's layer (Observation::swarm_map), when there is one: its stamp when the field was
  // computed, and the tiles of the field's way, for way_touched().
  const MapLayer* layer_ = nullptr;
  std::uint64_t field_layer_stamp_ = 0;
  struct WayTile {
    std::int32_t tx = 0, ty = 0;
    std::size_t begin = 0, end = 0;  // its cells in way_flags_
  };
  std::vector<WayTile> way_tiles_;
  struct WayFlags {
    std::int32_t ix = 0, iy = 0;
    std::uint8_t flags = 0;  // the cell's flags when the field was made
  };
  std::vector<WayFlags> way_flags_;  // the way's cells with their flags then, by tile
  bool closed_cleared_ = false;      // the swarm's closed ways are tried again
  std::size_t forget_check_bytes_ = 64 * 1024;  // the map is pruned when it holds more
  std::vector<VirtualObstacle> known_vos_;
  std::vector<Vec2> last_candidates_;
};

}  // namespace forage
