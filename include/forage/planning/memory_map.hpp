#pragma once
// A robot's memory of what it has sensed, and the distance-to-goal field over it: what lets
// `swbfo` leave traps that its local cost cannot, choose the side of a long wall from what it
// has seen, and prove a goal cut off from it (docs/algorithms/swbfo.md, "Memory").
//
// The map is a grid over the arena (the scenario's bounds), of `resolution` square cells. A cell
// holds what the robot knows of the configuration space at the cell's centre c, from the static
// obstacles (and the arena's edges) its sensor has shown within its range:
// - Solid: every point of the cell is in collision, d(c) < r - resolution/sqrt(2) (r: body
//   radius). Only real sensed obstacles make a cell solid, so a path of the body that avoids
//   every obstacle crosses no solid cell: if the solid cells cut the robot off from its goal,
//   the goal is unreachable. This is the one test behind PlanStatus::Unreachable.
// - Tight: d(c) < r + resolution/2: the body's centre cannot use the cell in practice.
// - Roomy: d(c) < keep + resolution/2 (keep: body radius + margin): usable, but closer than
//   the margin; dear in the field.
// - Closed: a way the robot tried and could not pass (the local planner found no safe step
//   down the field there): treated as tight, never as solid.
// - Seen: the cell was in view once (free unless flagged otherwise).
// Unknown cells are free: the field is the "free-space assumption" of planning in unknown
// terrain (Koenig & Tovey; Stentz's D*), which with a finite grid ends in bounded time: every
// time the robot cannot follow the field it has learnt at least one new cell.
//
// The grid is stored in 32 x 32 tiles made on first write, so a robot's memory grows with what
// it has seen, not with the arena; forget_beyond() bounds it by a reach round the robot. A swarm
// layer (sensing/map_layer.hpp) may be read in place beside the map's own cells.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "forage/geometry/shapes.hpp"
#include "forage/sensing/map_layer.hpp"
#include "forage/sensing/observation.hpp"

namespace forage {

enum MapFlag : std::uint8_t {
  kMapRoomy = 1,
  kMapTight = 2,
  kMapSolid = 4,
  kMapClosed = 8,
  kMapSeen = 16,  ///< within the sensor's view once: the ground is known, free or not
};

class MemoryMap {
 public:
  MemoryMap(const Aabb& bounds, double resolution);

  double resolution() const { return resolution_; }
  std::int32_t width() const { return nx_; }
  std::int32_t height() const { return ny_; }
  bool inside(std::int32_t ix, std::int32_t iy) const { return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_; }
  /// The cell that contains p, clamped to the grid. (Inline: string pulling asks it for every
  /// sample of every line.)
  std::pair<std::int32_t, std::int32_t> cell_of(Vec2 p) const {
    // Clamped in doubles, before the cast: a point far outside (p - range for a huge range)
    // would overflow an int (issue 11.2).
    auto index = [](double x, double lo, double res, std::int32_t n) {
      const double i = std::floor((x - lo) / res);
      return static_cast<std::int32_t>(std::clamp(i, 0.0, static_cast<double>(n - 1)));
    };
    return {index(p.x, bounds_.min.x, resolution_, nx_), index(p.y, bounds_.min.y, resolution_, ny_)};
  }
  Vec2 center(std::int32_t ix, std::int32_t iy) const {
    return {bounds_.min.x + (ix + 0.5) * resolution_, bounds_.min.y + (iy + 0.5) * resolution_};
  }

  std::uint8_t flags(std::int32_t ix, std::int32_t iy) const;
  /// ORs flags into a cell; true when that set a flag the cell did not have, and then the cell,
  /// with all its flags, is appended to fresh (if given).
  bool add(std::int32_t ix, std::int32_t iy, std::uint8_t flags, std::vector<MapCell>* fresh = nullptr);
  /// Clears the Closed flag everywhere (the robot tries its closed ways again).
  void clear_closed();
  /// Every cell with a flag, sorted by (iy, ix): the order does not depend on the hash table.
  std::vector<MapCell> cells() const;

  /// The flags of the w x h cells from (x0, y0), row by row, into out: flags() of each, for a
  /// box within the arena.
  void copy_flags(std::int32_t x0, std::int32_t y0, std::int32_t w, std::int32_t h, std::vector<std::uint8_t>& out) const;
  /// The same into rows stride bytes apart from out.
  void copy_flags(std::int32_t x0, std::int32_t y0, std::int32_t w, std::int32_t h, std::uint8_t* out,
                  std::size_t stride) const;

  /// A coarse view of the map: the OR of the flags of each block of 2^block_log2 x 2^block_log2
  /// cells (block_log2 >= 3), for the bw x bh blocks from block (bx0, by0), row by row. Cells
  /// beyond the arena add nothing. It reads the flagged tiles, not every cell of the blocks.
  void block_flags(std::int32_t bx0, std::int32_t by0, std::int32_t bw, std::int32_t bh, int block_log2,
                   std::vector<std::uint8_t>& out) const;

  /// True when no cell with any of the forbidden flags lies on the segment [a, b] (sampled at
  /// half a cell).
  bool clear_line(Vec2 a, Vec2 b, std::uint8_t forbidden) const;

  /// Records what the observation shows: for each static sensed obstacle (and arena edge), the
  /// cells whose centre is within the sensor range that it makes solid, tight or roomy, with
  /// keep = body radius + margin. Cells that gained a flag are appended to fresh (if given).
  void sense(const Observation& obs, double keep, std::vector<MapCell>* fresh);

  /// Lidar: takes in the observation's scan as log-odds evidence of occupancy (Thrun, Burgard &
  /// Fox, Probabilistic Robotics, 2005, ch. 9; Moravec & Elfes 1985): each cell a ray crosses
  /// before its return gains free evidence (and is seen), the cell of the return occupied
  /// evidence, both clamped, so what noise, dropouts and moving things put there is unlearnt by
  /// later scans. A return from something moving (another robot, a moving obstacle) is no
  /// evidence of occupancy. The flags round each cell whose occupancy changed are then derived
  /// from the occupied cells' latest returns, d the distance from a cell's centre to the nearest:
  /// roomy d < keep + h/2, tight d < r + h/2, and solid only when d <= r - h/sqrt(2) - noise_margin
  /// [m] (every point of the cell within r of the return, less the noise): a solid cell is then
  /// in collision with the surface point the return measured, which keeps the unreachable test
  /// sound. Solid, tight and roomy may be cleared again; seen and
  /// closed stay. Cells whose flags changed are appended to fresh (if given).
  void integrate_scan(const Observation& obs, double keep, double noise_margin, std::vector<MapCell>* fresh);
  /// Lidar: the log-odds of cell (ix, iy) being occupied; 0 when it has no evidence.
  float log_odds(std::int32_t ix, std::int32_t iy) const;
  /// Log-odds added by a return in a cell, by a ray through it, their bounds, and the least
  /// log-odds of an occupied cell: two returns more than rays through make a cell occupied.
  static constexpr float kLogOddsHit = 0.85f;
  static constexpr float kLogOddsMiss = -0.1f;
  static constexpr float kLogOddsMax = 3.5f;
  static constexpr float kLogOddsOccupied = 1.2f;

  /// Flags as seen every cell whose centre is within range of p; appends the newly seen to fresh.
  void see(Vec2 p, double range, std::vector<MapCell>* fresh);

  /// sense() and see() map no further than this many cells from the robot, whatever the sensor
  /// range: the work of one call stays bounded (issue 11.2), and 512 cells is beyond the default
  /// range (15 m) at the finest resolution (0.05 m).
  static constexpr double kMaxViewCells = 512.0;
  /// The range sense() and see() map within, for a sensor range [m].
  double view_range(double sensor_range) const { return std::min(sensor_range, kMaxViewCells * resolution_); }

  /// The bytes the map holds: its tiles, their table, and the obstacles mapped in full.
  std::size_t memory_bytes() const;

  /// Reads the swarm's layer beside the map's own cells (none: own cells only): flags(),
  /// copy_flags() and clear_line() see own | (layer & mask). The layer must outlive its use; the
  /// map never writes it. cells() and add()'s fresh report own cells only.
  void set_overlay(const MapLayer* layer, std::uint8_t mask) {
    if (layer != overlay_ || mask != overlay_mask_) wide_stamp_ = ++stamp_;
    overlay_ = layer;
    overlay_mask_ = mask;
  }

  /// Grows with every change to the map's own cells. Each tile keeps the stamp of its last
  /// change, so that a reader of the map (GoalField::update()) finds what changed since it last
  /// read in a look at each tile, not at each cell (issue 14.4).
  std::uint64_t stamp() const { return stamp_; }
  /// The stamp of the last change that no tile's stamp records: tiles forgotten, or the swarm's
  /// layer or its mask replaced. A reader whose stamp is older must read every cell again.
  std::uint64_t wide_stamp() const { return wide_stamp_; }
  /// The swarm layer's stamp (MapLayer::stamp()); 0 without one.
  std::uint64_t layer_stamp() const { return overlay_ ? overlay_->stamp() : 0; }
  /// False when no cell of tile (tx, ty) can read otherwise than it did when stamp() was own and
  /// layer_stamp() was layer, but for a change wide_stamp() records.
  bool tile_changed(std::int32_t tx, std::int32_t ty, std::uint64_t own, std::uint64_t layer) const;
  /// Forgets the tiles none of whose cells lies within reach cells (along either axis) of the
  /// cell (ix, iy): what keeps a robot's memory bounded however far it travels (issue 14.4).
  void forget_beyond(std::int32_t ix, std::int32_t iy, std::int32_t reach);

  /// The box of cells that have any flag, the overlay's among them: [min_x, min_y] to
  /// [max_x, max_y]; empty() if none. It does not shrink when tiles are forgotten.
  bool empty() const { return min_x() > max_x(); }
  std::int32_t min_x() const { return overlay_ ? std::min(min_x_, overlay_->min_x()) : min_x_; }
  std::int32_t min_y() const { return overlay_ ? std::min(min_y_, overlay_->min_y()) : min_y_; }
  std::int32_t max_x() const { return overlay_ ? std::max(max_x_, overlay_->max_x()) : max_x_; }
  std::int32_t max_y() const { return overlay_ ? std::max(max_y_, overlay_->max_y()) : max_y_; }

 private:
  static constexpr std::int32_t kTile = 32;
  // The cells in place, not behind a pointer: a lookup reads one node. swbfo forgets by the
  // map's bytes (memory_bytes()), so a tile's size sets when it forgets: 1,048 bytes, as when the
  // cells were a std::vector's and the tile held nothing else.
  struct Tile {
    std::array<std::uint8_t, kTile * kTile> cells{};
    std::uint64_t stamp = 0;  ///< stamp_ at the tile's last change
    /// Each 8 x 8 block's flags ORed in as they were added (as MapLayer::Tile::blocks): every flag
    /// a cell of the block holds, and maybe some it lost, so a block without a flag has no cell
    /// with it (clear_line() passes such blocks by).
    std::array<std::uint8_t, 16> blocks{};
  };
  /// The index of cell (ix, iy)'s 8 x 8 block in its tile's blocks.
  static std::size_t block_of(std::int32_t ix, std::int32_t iy) {
    return static_cast<std::size_t>((iy % kTile) / 8 * 4 + (ix % kTile) / 8);
  }
  Aabb bounds_;
  double resolution_;
  std::int32_t nx_, ny_;
  std::unordered_map<std::int64_t, Tile> tiles_;
  std::int32_t min_x_ = std::numeric_limits<std::int32_t>::max(), min_y_ = std::numeric_limits<std::int32_t>::max();
  std::int32_t max_x_ = std::numeric_limits<std::int32_t>::min(), max_y_ = std::numeric_limits<std::int32_t>::min();
  /// Sets the solid, tight and roomy flags of a cell to those of `flags` (keeping the rest);
  /// true, and the cell appended to fresh, when that changed it.
  bool assign_obstacle_flags(std::int32_t ix, std::int32_t iy, std::uint8_t flags, std::vector<MapCell>* fresh);
  struct EvidenceTile {
    std::vector<float> log_odds;
    std::vector<Vec2> point;  // the latest return in the cell
  };
  std::unordered_map<std::int64_t, EvidenceTile> evidence_;  // the lidar's, by tile
  // Obstacles (by kind and id) that were once wholly within range: nothing more to learn of them.
  std::unordered_set<std::uint64_t> complete_;
  const MapLayer* overlay_ = nullptr;
  std::uint8_t overlay_mask_ = 0xff;
  std::uint64_t stamp_ = 0;
  std::uint64_t wide_stamp_ = 0;
};

/// Which cells a field may cross.
enum class FieldRule : std::uint8_t {
  Plan,     ///< not tight, solid or closed; roomy cells and virtual obstacles cost more
  Explore,  ///< not solid or closed; tight cells cost more still (the way left when Plan has none)
  Solid,    ///< not solid: the optimistic test of reachability
};

/// Distance to the goal along the grid (Dijkstra from the goal cell, 8-connected), over the box
/// of known cells grown by a border, with the robot and the goal inside it: beyond that box
/// nothing is known, so no shortest way needs to leave it.
class GoalField {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// vos: known virtual obstacles; but with FieldRule::Solid the cells inside one cost vo_cost
  /// per metre instead of 1, roomy cells roomy_cost, tight ones (where allowed) tight_cost, and
  /// cells never seen unknown_cost (Solid: every cell it may cross costs 1).
  /// window: when finite, the field covers only the box round robot and goal grown by it [m]
  /// (a way that would leave it is not seen); infinite, the box of every known cell as well.
  /// Either is cut to kMaxSide cells a side round the robot (a finite window's box that needs
  /// cutting, to the window's width round the robot), and the sides cut off that the goal lies
  /// beyond (under FieldRule::Solid, every side cut off) hold the octile distance to the
  /// goal's cell. With walls_beyond (but under FieldRule::Solid), they hold what the walls
  /// known beyond the box add to it as well, from a coarse field of the map (coarse_sources()).
  /// focus: when finite [m], the box's values are computed only where they can matter to a
  /// robot near where it is now (a focused Dijkstra, as A* focuses one on its start): at the
  /// cells whose value plus their octile distance to the robot's cell (at the least cost a cell
  /// may have) is less than the robot's value plus focus. A cell outside that is computed when
  /// first read (the focus doubled, or if that is not enough, the whole box): at(), descent()
  /// and step_down() read every value as the whole box would give it, to the bit, and update()
  /// keeps the focus (issue 14.4).
  void compute(const MemoryMap& map, Vec2 goal, Vec2 robot, std::span<const VirtualObstacle> vos, FieldRule rule,
               double vo_cost = 3.0, double roomy_cost = 4.0, double tight_cost = 16.0,
               double window = kInfinity, double unknown_cost = 1.0, bool walls_beyond = false,
               double focus = kInfinity);

  /// Brings the field up to date with map and vos (changed since compute() or the last update)
  /// over the same box, goal, rule, costs and cut sides' sources, repairing only the cells whose
  /// value changes (or, once more than 1/kLossForNewField of them lost their values, solving the
  /// box anew): the same values as compute() would give now, but for what walls_beyond read
  /// beyond the box, which keeps compute()'s (issue 14.4). False, and the field unchanged,
  /// when more than max_changes cells changed (compute() anew is then cheaper) or there is no
  /// field of this map to update.
  bool update(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::size_t max_changes);

  /// The field at p: the value of p's cell plus the distance to its centre; infinite outside the
  /// box or in a cell the field may not cross.
  double at(Vec2 p) const;
  /// True when p lies in the box the field covers.
  bool covers(Vec2 p) const;
  /// True when the box was cut and p is within a quarter of its side of a side cut off: time
  /// for a field round where the robot now is.
  bool near_cut(Vec2 p) const;
  /// True when the box was cut on any side.
  bool cut() const { return cut_[0] || cut_[1] || cut_[2] || cut_[3]; }

  /// The bytes the field holds.
  std::size_t memory_bytes() const;
  /// The rule and the goal's cell of the last compute(); the number of cells of its box.
  FieldRule rule() const { return rule_; }
  std::pair<std::int32_t, std::int32_t> goal_cell() const { return {gx_, gy_}; }
  std::size_t cells() const { return value_.size(); }
  /// The cells that hold a value now (of cells()): fewer than the box's reachable cells while
  /// the field is focused and no read has asked for a value beyond its focus.
  std::size_t valued_cells() const;

  /// Most cells a side of the field's box: 768, beyond every arena of scenarios/ at 0.5 m.
  static constexpr std::int32_t kMaxSide = 768;
  /// A field read beyond its focus this often since compute() reads widely: the next read beyond
  /// computes every value. Two: on `BM_SwarmMemory/1000` as fast as no limit, and on the
  /// enclosed-goal scenario, where the robot's reads range over the whole box, as fast as
  /// completing at once (PERFORMANCE.md, "Issue 14, tenth pass").
  static constexpr int kMostWidenings = 2;
  /// The way down the field from p to the goal: cell centres, each the lowest neighbour of the
  /// one before, at most max_cells of them; empty when p's cell has no finite value.
  std::vector<Vec2> descent(Vec2 p, std::size_t max_cells) const;
  /// descent() a cell at a time, for a caller that may stop early: the cell the way starts
  /// from (p's) and its value; false when p lies outside the box.
  bool descent_start(Vec2 p, std::int32_t& x, std::int32_t& y, double& v) const;
  /// The way's next cell after (x, y), which holds v: its lowest neighbour, the first in row
  /// order on a tie, when that is lower. False, and nothing changed, at the goal, at a cell
  /// without a finite value, or where no neighbour is lower.
  bool step_down(std::int32_t& x, std::int32_t& y, double& v) const;

 private:
  /// p's cell and its centre; true when the box holds the cell and the cell holds p.
  bool locate(Vec2 p, std::int32_t& ix, std::int32_t& iy, Vec2& c) const;
  /// The value of a cell; infinite outside the box.
  double cell_value(std::int32_t ix, std::int32_t iy) const;
  using Item = std::pair<double, std::uint32_t>;
  /// A cell's flags, with this bit when it lies in a virtual obstacle.
  static constexpr std::uint8_t kInVirtualObstacle = 0x80;
  /// The box's flags into out, resized to the box.
  void load_flags(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::vector<std::uint8_t>& out) const;
  /// The same for the map cells [xa, xb) x [ya, yb) of the box only, into out as into the box.
  void load_flags(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::vector<std::uint8_t>& out,
                  std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb) const;
  /// Records what flags_ was read from: the map's stamps and the virtual obstacles.
  void note_read(const MemoryMap& map, std::span<const VirtualObstacle> vos);
  /// The box cells whose flags differ from flags_ now, in increasing order, with their flags in
  /// fresh (box-sized; the cells of tiles unchanged since note_read() are not read, and hold
  /// anything there).
  void changed_cells(const MemoryMap& map, std::span<const VirtualObstacle> vos, std::vector<std::uint8_t>& fresh,
                     std::vector<std::uint32_t>& changed) const;
  /// Cost per metre of entering a cell with flags f; infinite where the rule forbids it.
  double cost(std::uint8_t f) const;
  bool goal_inside() const;
  /// The value a source holds at box cell (x, y): the goal's cell 0, a cut side's cell its
  /// octile distance plus its rim_extra_; infinite for any other cell.
  double seed(std::int32_t x, std::int32_t y) const;
  /// Fills rim_extra_ (empty on entry) for the cut sides that hold sources, from a coarse field
  /// of the map: the hierarchical step of issue 14.4, so that a cut box knows the walls beyond
  /// it.
  void coarse_sources(const MemoryMap& map);
  /// The coarse field has at most this many blocks a side: its blocks are 8 cells a side, or
  /// the least power of two more that keeps within it (about 65 k blocks, a fortieth of a
  /// kMaxSide box).
  static constexpr std::int32_t kCoarseSide = 256;
  /// The value (x, y)'s neighbour d gets through (x, y); infinite when the step is forbidden.
  double step_value(std::int32_t x, std::int32_t y, int d) const;
  /// f(uk, v) for each neighbour uk of box cell k holding a value, v the value k gets through
  /// it (infinite when the step is forbidden), until f returns true.
  template <class F>
  void for_each_step_into(std::uint32_t k, F&& f) const;
  double best_from_neighbours(std::int32_t x, std::int32_t y) const;
  /// Fills the thread's table of costs by flag byte under the rule, for cost_at().
  void load_costs() const;
  /// The cost of entering box cell k, from its flags, by the table load_costs() made.
  double cost_at(std::size_t k) const;
  /// Lowers the neighbours that (box index) k's value steps into more cheaply, and calls
  /// lowered(value, index) for each.
  template <class Lowered>
  void relax_from(std::uint32_t k, std::int32_t x, std::int32_t y, Lowered&& lowered) const;
  /// Dijkstra from sources, cells already holding their values; sources is used up. Focused,
  /// it takes cells by value plus heuristic() and leaves those from bound_ on without a value.
  /// find_bound: bound_ is set once the focus cell is taken, to its value plus focus_.
  void propagate(std::vector<Item>& sources, bool find_bound) const;
  /// propagate() with the focus's work compiled in or out.
  template <bool kFocused>
  void propagate_as(std::vector<Item>& sources, bool find_bound) const;
  /// Every value of the box anew, from the seeds, with the flags and costs loaded; focused,
  /// bound_ anew from the robot's value.
  void solve() const;
  /// The focused search's lower bound on the way from box cell (x, y) to the focus cell.
  double heuristic(std::int32_t x, std::int32_t y) const;
  /// A value read: the box cell k's, with every value computed first when k has none for want
  /// of the focus only.
  double read(std::size_t k) const {
    const double v = value_[k];  // a float's, exactly
    return v != kInfinity || !partial_ ? v : read_beyond(k);
  }
  /// read() of a cell without a value in a field with cells left out: the focus widened (at
  /// most kMostWidenings times a field), then if need be every value computed.
  double read_beyond(std::size_t k) const;
  /// A focused field that has cells without a value solved again with focus (infinite: every
  /// value), kept from then on.
  void refocus(double focus) const;
  /// update() gives up repairing, and solves the box anew, once more than the box's cells
  /// divided by this lost their values: an eighth, the cheaper way on BM_SwarmMemory (a
  /// quarter and a half were slower).
  static constexpr std::size_t kLossForNewField = 8;

  const MemoryMap* map_ = nullptr;
  std::int32_t x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  std::int32_t max_side_ = kMaxSide;  // most cells a side of this field's box
  std::array<bool, 4> cut_{};     // sides cut off: low x, low y, high x, high y
  std::array<bool, 4> source_{};  // the cut sides that hold sources (compute())
  // By side that holds sources (low x, low y, high x, high y) and cell along it, what the walls
  // known beyond the box add to the octile distance of the way from the cell to the goal
  // (coarse_sources()); infinite where the coarse field has no way; empty: nothing.
  std::array<std::vector<double>, 4> rim_extra_;
  // The values are mutable because a focused field computes the ones beyond its focus on the
  // first read that needs them: reading stays a const act, and gives what the box holds.
  // Held as floats, half a double's bytes: a field is most of what a robot holds (issue 14.4).
  // Every value is a float's, rounded from the double sum that made it (stored()), so that a
  // repair, a focus and the whole box compute the same bits.
  mutable std::vector<float> value_;
  /// A value as the field holds it.
  static double stored(double v) { return static_cast<float>(v); }
  /// The most a value may be for a focused field's bound to stand: the float's rounding of a
  /// step stays within the heuristic's slack (kFocusSlack of the least step) below it.
  double most_focused_value() const;
  /// What the focus's heuristic leaves off the least cost a cell may have.
  static constexpr double kFocusSlack = 0x1p-6;
  std::vector<std::uint8_t> flags_;  // per box cell, what the values were computed from
  // What flags_ was read at: the map's stamp and its layer's, and the virtual obstacles; a
  // repair reads again only the tiles changed since (issue 14.4).
  std::uint64_t read_stamp_ = 0, read_layer_stamp_ = 0;
  std::vector<VirtualObstacle> read_vos_;
  // The focus: the robot's box cell at compute(), the margin [m] (infinite: none), the metres
  // per cell of octile distance of heuristic() (kFocusSlack under the least cost any cell may
  // have, so that a step never lowers value + heuristic, whatever the rounding), and the bound on
  // value + heuristic below which every cell holds its value; partial_ when cells at or above
  // it hold none.
  std::int32_t fx_ = 0, fy_ = 0;
  mutable double focus_ = kInfinity;
  double focus_scale_ = 0.0;
  mutable double bound_ = kInfinity;
  mutable bool partial_ = false;
  mutable int widenings_ = 0;  // since compute()
  std::int32_t gx_ = 0, gy_ = 0;     // the goal's cell
  FieldRule rule_ = FieldRule::Plan;
  double vo_cost_ = 3.0, roomy_cost_ = 4.0, tight_cost_ = 16.0, unknown_cost_ = 1.0;
};

}  // namespace forage
