#include "forage/planning/swbfo.hpp"

#include "forage/planning/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace forage {

std::size_t retreat_index(std::span<const Vec2> path, Vec2 trap_point, double dis) {
  for (std::size_t k = path.size(); k-- > 0;) {
    if (distance(path[k], trap_point) > dis) return k;
  }
  return 0;
}

namespace {

std::uint64_t cell_key(std::int32_t ix, std::int32_t iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) | static_cast<std::uint32_t>(iy);
}

/// The weight of the obstacles' repulsion (e_J) against the step down the field: enough to keep
/// the robot off walls it passes, not so much that it swerves round every obstacle it senses.
constexpr double kFieldRepulsion = 0.3;

/// What may come within keep of a point within max of the robot: the sensed obstacles (other
/// robots only when robots is set), nearest first (a NaN distance first of all, as nearest).
void obstacles_near_run(const Observation& obs, double max, double keep, bool robots,
                    std::vector<const SensedObstacle*>& near) {
  near.clear();
  for (const SensedObstacle& o : obs.obstacles) {
    if ((robots || o.kind != SensedKind::Robot) && may_come_within(o, max, keep)) near.push_back(&o);
  }
  auto key = [](const SensedObstacle* o) {
    const double d = o->surface.distance;
    return std::isnan(d) ? -std::numeric_limits<double>::infinity() : d;
  };
  std::sort(near.begin(), near.end(),
            [&](const SensedObstacle* x, const SensedObstacle* y) { return key(x) < key(y); });
}

/// How far the body's centre can go from the robot along the unit direction dir, in strides of
/// half a radius up to max, keeping keep from every obstacle of near (as obstacles_near_run(obs,
/// max, keep, ...) lists them). A point s from the robot is tested only against those that may
/// come within keep of it (may_come_within(o, s, keep)): near's nearest ones, more of them as s
/// grows. The others cannot stop the run there, so the answer is the one every obstacle's test
/// would give.
double free_run(const Observation& obs, std::span<const SensedObstacle* const> near, Vec2 dir, double max,
                double keep) {
  const Vec2 p = obs.pose.position;
  const double stride = 0.5 * obs.robot_radius;  // [m]
  double run = 0.0;
  std::size_t live = 0;
  while (run + stride <= max) {
    const double s = run + stride;
    const Vec2 q = p + dir * s;
    while (live < near.size() && may_come_within(*near[live], s, keep)) ++live;
    for (std::size_t k = 0; k < live; ++k) {
      if (surface_distance(*near[k], q) < keep) return run;
    }
    run += stride;
  }
  return run;
}

/// The end of the longest straight line from the robot, up to dis, along which the body keeps
/// its margin from every sensed obstacle; ties go to the direction most away from the goal.
Vec2 free_space_escape(const Observation& obs, double dis, double margin);

}  // namespace

SwbfoPlanner::SwbfoPlanner(const SwbfoParams& params, const PlannerContext& context)
    : params_(params),
      context_(context),
      guard_(context.scale),
      forager_(params, context.seed, context.scale),
      map_(context.bounds, params.map_resolution) {}

void SwbfoPlanner::reset_progress(const Observation& obs) {
  best_goal_distance_ = distance(obs.pose.position, obs.goal);
  best_time_ = obs.t;
}

bool SwbfoPlanner::stalled(const Observation& obs) {
  const double d_goal = distance(obs.pose.position, obs.goal);
  if (d_goal < best_goal_distance_ - params_.progress_distance) {
    best_goal_distance_ = d_goal;
    best_time_ = obs.t;
  }
  return obs.t - best_time_ > params_.progress_window;
}

double SwbfoPlanner::first_window(const Observation& obs) { return 2.0 * obs.sensor_range; }

PlanStep SwbfoPlanner::step(const Observation& obs) {
  if (path_.empty()) {
    path_.push_back(obs.pose.position);
    reset_progress(obs);
  }
  if (params_.memory == 0.0) {
    PlanStep out = retreating_ ? retreat(obs) : forage(obs);
    guard_.apply(obs, out);
    return out;
  }
  std::vector<MapCell> fresh;
  remember(obs, fresh);
  PlanStep out = descend(obs);
  if (obs.swarm_map != nullptr) {
    // What the swarm's layer already holds needs no sharing again.
    const MapLayer& layer = *obs.swarm_map;
    std::erase_if(fresh, [&](const MapCell& c) { return (c.flags & ~layer.flags(c.ix, c.iy)) == 0; });
  }
  // Share what was learnt: the cells this robot mapped or closed (the swarm's own come back
  // marked with their robot and are not sent again).
  if (out.mapped.empty()) out.mapped = std::move(fresh);
  else out.mapped.insert(out.mapped.end(), fresh.begin(), fresh.end());
  return out;
}

std::size_t SwbfoPlanner::memory_bytes() const {
  constexpr std::size_t kNode = 2 * sizeof(void*) + sizeof(std::uint64_t);  // a node of way_cells_
  return map_.memory_bytes() + field_.memory_bytes() + path_.capacity() * sizeof(Vec2) +
         changed_.capacity() * sizeof(std::uint64_t) + way_cells_.size() * kNode +
         way_cells_.bucket_count() * sizeof(void*) + way_flags_.capacity() * sizeof(WayFlags) +
         way_tiles_.capacity() * sizeof(WayTile) + known_vos_.capacity() * sizeof(VirtualObstacle) +
         last_candidates_.capacity() * sizeof(Vec2);
}

void SwbfoPlanner::finished() {
  // Swapped with empty ones, not cleared: clear() keeps the capacity.
  field_ = GoalField{};
  field_valid_ = false;
  std::unordered_set<std::uint64_t>().swap(way_cells_);
  std::vector<WayFlags>().swap(way_flags_);
  std::vector<WayTile>().swap(way_tiles_);
  std::vector<std::uint64_t>().swap(changed_);
  changed_checked_ = 0;
  std::vector<Vec2>().swap(last_candidates_);
}

void SwbfoPlanner::remember(const Observation& obs, std::vector<MapCell>& fresh) {
  const Vec2 p = obs.pose.position;
  const std::size_t before = fresh.size();
  const double body = context_.scale.body();
  if (obs.lidar()) {
    remember_scan(obs, fresh);
  } else if (!mapped_once_ || distance(p, mapped_at_) >= body) {
    // Map again once the robot has moved a body diameter: the view changes little in less.
    map_.sense(obs, obs.robot_radius + params_.margin, &fresh);
    mapped_once_ = true;
    mapped_at_ = p;
  }
  for (std::size_t k = before; k < fresh.size(); ++k) {
    // Under the lidar the scan marks seen ground too, and clears what it unlearns: both only
    // make ways cheaper, taken in at the next refresh.
    if (fresh[k].flags & (kMapSolid | kMapTight | kMapRoomy)) note_change(fresh[k].ix, fresh[k].iy, true);
    else seen_changed_ = true;
  }
  // What it has seen, every two body diameters: ground known to be free is cheaper than ground
  // assumed free. Only up to a diameter short of the range, where the view is sure.
  if (!obs.lidar() && (!seen_once_ || distance(p, seen_at_) >= 2.0 * body)) {
    map_.see(p, std::max(obs.sensor_range - body, 0.5 * obs.sensor_range), &fresh);
    seen_once_ = true;
    seen_at_ = p;
  }
  if (obs.swarm_map != nullptr) {
    // The swarm's map is read in place (the closed ways too, until the robot tries its own
    // again: then it tries the swarm's). What changed on it since the field is found by tile,
    // in way_touched(); newly seen ground there is taken in at the next refresh.
    map_.set_overlay(obs.swarm_map, closed_cleared_ ? static_cast<std::uint8_t>(~kMapClosed) : std::uint8_t{0xff});
    if (obs.swarm_map->stamp() > field_layer_stamp_) {
      map_changed_ = true;
      seen_changed_ = true;
    }
  }
  if (map_.memory_bytes() > forget_check_bytes_) {
    // The memory bound: what no field can read. A field's box lies within kMaxSide cells of the
    // robot; with the swarm's layer, every own cell beyond the view is in the layer already.
    const auto [ix, iy] = map_.cell_of(p);
    const double view = map_.view_range(obs.sensor_range) / map_.resolution();
    const auto reach = obs.swarm_map != nullptr ? static_cast<std::int32_t>(std::ceil(view)) + 1 : GoalField::kMaxSide;
    map_.forget_beyond(ix, iy, reach);
    forget_check_bytes_ = 2 * map_.memory_bytes();
  }
  for (; shared_read_ < obs.shared_map.size(); ++shared_read_) {
    const MapCell& c = obs.shared_map[shared_read_];
    if (c.robot == context_.robot_index) continue;
    const std::uint8_t had = map_.flags(c.ix, c.iy);
    if (!map_.add(c.ix, c.iy, c.flags)) continue;
    // Newly seen ground only makes ways cheaper, and is taken in at the next refresh; a cell
    // that blocks or costs more may lengthen the way.
    if ((c.flags & ~had) == kMapSeen) seen_changed_ = true;
    else note_change(c.ix, c.iy, false);
  }
  for (const VirtualObstacle& v : obs.virtual_obstacles) {
    const bool known = std::any_of(known_vos_.begin(), known_vos_.end(), [&](const VirtualObstacle& k) {
      return k.robot == v.robot && k.t == v.t && k.center == v.center;
    });
    if (!known) {
      known_vos_.push_back(v);
      vos_changed_ = true;
    }
  }
}

void SwbfoPlanner::remember_scan(const Observation& obs, std::vector<MapCell>& fresh) {
  // Every tick would mark the same cells again: once the robot has moved half a cell or turned
  // a tenth of a radian, and at least once a second while it stands (moving things go by).
  const Vec2 p = obs.pose.position;
  if (mapped_once_ && distance(p, mapped_at_) < 0.25 * context_.scale.body() &&
      std::abs(wrap_angle(obs.pose.yaw - mapped_yaw_)) < 0.3 && obs.t - mapped_time_ < 1.0) {
    return;
  }
  // Four standard deviations of the range noise, and the 2% of a cell a grid's ray stops short.
  const double noise_margin = 4.0 * obs.scan.noise + 0.02 * obs.robot_radius;
  map_.integrate_scan(obs, obs.robot_radius + params_.margin, noise_margin, &fresh);
  mapped_once_ = true;
  mapped_at_ = p;
  mapped_yaw_ = obs.pose.yaw;
  mapped_time_ = obs.t;
}

void SwbfoPlanner::note_change(std::int32_t ix, std::int32_t iy, bool own) {
  map_changed_ = true;
  sensed_closure_ = sensed_closure_ || own;
  changed_.push_back(cell_key(ix, iy));
}

bool SwbfoPlanner::way_touched() const {
  // Cells that become blocked only lengthen ways: the field's way from the robot stays the
  // shortest unless one of them lies on it.
  // Those checked at an earlier call lay off the way, which has not changed since.
  for (; changed_checked_ < changed_.size(); ++changed_checked_) {
    if (way_cells_.contains(changed_[changed_checked_])) return true;
  }
  // The swarm's layer: in a tile of the way that gained a blocking or dearer cell, a way cell
  // whose flags (but seen) differ from those the field was computed with.
  if (layer_ != nullptr && layer_->stamp() > field_layer_stamp_) {
    for (const WayTile& w : way_tiles_) {
      const MapLayer::Tile* t = layer_->tile(w.tx, w.ty);
      if (t == nullptr || t->blocking_stamp <= field_layer_stamp_) continue;
      for (std::size_t k = w.begin; k < w.end; ++k) {
        const WayFlags& c = way_flags_[k];
        if (((map_.flags(c.ix, c.iy) ^ c.flags) & ~kMapSeen) != 0) return true;
      }
    }
  }
  return false;
}

PlanStep SwbfoPlanner::forage(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  if (distance(p, path_.back()) >= params_.record_spacing) path_.push_back(p);

  const bool no_progress = stalled(obs);
  bool trapped = false;
  PlanStep out = forager_.step(obs, trapped);
  if (trapped || no_progress) return start_retreat(obs);
  return out;
}

namespace {

Vec2 free_space_escape(const Observation& obs, double dis, double margin) {
  const Vec2 p = obs.pose.position;
  const double keep = obs.robot_radius + margin;
  const Vec2 to_goal = normalized(obs.goal - p);
  constexpr int kDirections = 72;
  Vec2 best = p;
  double best_length = 0.0;
  double best_away = -2.0;
  thread_local std::vector<const SensedObstacle*> near;
  obstacles_near_run(obs, dis, keep, true, near);
  for (int k = 0; k < kDirections; ++k) {
    const Vec2 dir = from_angle(2.0 * 3.14159265358979323846 * k / kDirections);
    const double length = free_run(obs, near, dir, dis, keep);
    // The longest free ray; among equally long ones, the one that points most away from the
    // goal, the way the robot would have come.
    const double away = -dot(dir, to_goal);
    if (length > best_length + 1e-9 || (length > best_length - 1e-9 && away > best_away)) {
      best = p + dir * length;
      best_length = length;
      best_away = away;
    }
  }
  return best;
}

}  // namespace

bool SwbfoPlanner::is_jam(const Observation& obs) const {
  // A jam of robots is no place to avoid: it clears when they move. The robot still backs up to
  // make room, but leaves no virtual obstacle for the swarm.
  // Likewise a trap with neither a static obstacle nor a virtual obstacle in sensor range is
  // made of robots alone: marking it would only seed virtual obstacles on open ground.
  bool jammed = false;
  bool static_obstacle = false;
  for (const SensedObstacle& o : obs.obstacles) {
    if (o.kind == SensedKind::Robot &&
        o.surface.distance < obs.robot_radius + params_.step + params_.margin + context_.scale.body()) {
      jammed = true;
    }
    if (o.kind == SensedKind::Obstacle && !is_moving(o)) static_obstacle = true;
  }
  return jammed || (!static_obstacle && obs.virtual_obstacles.empty());
}

std::optional<VirtualObstacle> SwbfoPlanner::virtual_obstacle_at(Vec2 trap_point, const Observation& obs) const {
  // A virtual obstacle over the goal would make the goal itself repel: keep the goal outside it,
  // with room for the body and the margin.
  const double room = distance(trap_point, obs.goal) - obs.robot_radius - params_.margin;
  const double radius = std::min(params_.vo_radius, room);
  if (radius <= 0.0) return std::nullopt;
  return VirtualObstacle{.center = trap_point, .radius = radius};
}

PlanStep SwbfoPlanner::start_retreat(const Observation& obs) {
  trap_point_ = obs.pose.position;
  jammed_ = is_jam(obs);
  retreat_goal_ = retreat_index(path_, trap_point_, params_.dis);
  if (distance(path_[retreat_goal_], trap_point_) <= params_.dis) {
    // No recorded path long enough to back up along (a trap at the start, say): back up instead
    // along the longest free straight line the sensor shows, up to dis.
    const Vec2 escape = free_space_escape(obs, params_.dis, params_.margin);
    if (distance(escape, trap_point_) > distance(path_[retreat_goal_], trap_point_)) {
      path_ = {escape, trap_point_};
      retreat_goal_ = 0;
    }
  }
  waypoint_ = path_.size() - 1;
  retreating_ = true;
  PlanStep out = retreat(obs);
  out.local_minimum = true;
  return out;
}

double SwbfoPlanner::field_near(Vec2 p) const {
  // The robot's own cell may be one its centre should not use (it stands close to a wall):
  // then the best of the cells around it, as the field would continue into it.
  double v = field_.at(p);
  if (std::isfinite(v)) return v;
  const double h = map_.resolution();
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const Vec2 q = p + Vec2{dx * h, dy * h};
      v = std::min(v, field_.at(q) + distance(p, q));
    }
  }
  return v;
}

std::pair<Vec2, double> SwbfoPlanner::waypoint(const Observation& obs) const {
  // The field's values are grid distances, whose way down runs in eight directions only. The
  // robot heads instead for the farthest point of that way it can see in a straight line over
  // its map (string pulling, as any-angle planners do), and the field takes over from there.
  const Vec2 p = obs.pose.position;
  constexpr std::uint8_t kBlocking = kMapSolid | kMapTight | kMapClosed;
  if (map_.clear_line(p, obs.goal, kBlocking)) return {obs.goal, 0.0};
  Vec2 best = p;
  double best_value = field_near(p);
  // Every fourth cell of the way down (descent(p, 400)), and its last: the farthest seen of
  // those. The way is walked only as far as the robot sees along it.
  constexpr std::size_t kWayCells = 400;
  std::int32_t x = 0, y = 0;
  double v = GoalField::kInfinity;
  if (!field_.descent_start(p, x, y, v)) return {best, best_value};
  for (std::size_t taken = 0;;) {
    std::size_t group = 0;
    while (group < 4 && taken < kWayCells && field_.step_down(x, y, v)) {
      ++group;
      ++taken;
    }
    if (group == 0) break;
    const Vec2 w = map_.center(x, y);
    if (!map_.clear_line(p, w, kBlocking)) break;
    best = w;
    best_value = field_.at(w);
  }
  return {best, best_value};
}

std::optional<Vec2> SwbfoPlanner::choose_down_field(const Observation& obs, Rng& rng) {
  const Vec2 p = obs.pose.position;
  last_candidates_ = bfo_candidates(p, params_.step, static_cast<std::size_t>(params_.bacteria), rng);
  // e_J without the goal's Gaussian: obstacles and virtual obstacles only; the goal's pull is
  // the field's.
  BfoParams repel = params_;
  repel.h_goal = 0.0;
  const auto scored = bfo_score(last_candidates_, obs, repel, context_.scale);
  const auto [w, w_value] = waypoint(obs);
  // The candidates are a step from the robot, which sees the waypoint: the straight distance to
  // it, then the field. Only when it sees no point of the way, the field itself.
  const bool sees = w != p;
  auto to_goal = [&](Vec2 c) { return sees ? distance(c, w) + w_value : field_.at(c); };
  const double here = sees ? distance(p, w) + w_value : field_near(p);
  std::optional<Vec2> best;
  double best_score = 0.0;
  for (const ScoredCandidate& c : scored) {
    if (!c.safe) continue;
    const double e_field = to_goal(c.point) - here;
    // Admissible: a real step down the field (a tenth of a step at least).
    if (!(e_field < -0.1 * params_.step)) continue;
    const double score = e_field + (obs.lidar() ? 0.0 : kFieldRepulsion) * c.e_j;
    if (!best || score < best_score) {
      best = c.point;
      best_score = score;
    }
  }
  return best;
}

double SwbfoPlanner::stopping_speed(const Observation& obs) const {
  // The field turns the robot sharply where the way turns (corners of corridors). Going straight
  // on while it brakes for the turn, it must not reach an obstacle: the speed from which it can
  // stop within the free run ahead of its heading.
  // It looks three body diameters ahead and keeps a fifth of its radius; a tenth of its top
  // speed is always allowed, to creep past what stands close beside its heading.
  const Scale& s = context_.scale;
  const double reach = 3.0 * s.body();
  const double keep = 1.2 * obs.robot_radius;
  thread_local std::vector<const SensedObstacle*> near;
  obstacles_near_run(obs, reach, keep, false, near);
  const double run = free_run(obs, near, from_angle(obs.pose.yaw), reach, keep);
  return std::max(0.1 * s.max_speed, std::sqrt(2.0 * s.max_accel * std::max(run - 0.5 * s.radius, 0.0)));
}

void SwbfoPlanner::close_way(const Observation& obs, std::vector<MapCell>& fresh) {
  // The way the field wanted: the candidate lowest on it, safe or not. Close the cells around it
  // that the body would need, so that the field goes round.
  const Vec2 p = obs.pose.position;
  Vec2 want = p;
  double lowest = GoalField::kInfinity;
  for (Vec2 c : last_candidates_) {
    const double v = field_.at(c);
    if (v < lowest) {
      lowest = v;
      want = c;
    }
  }
  const double reach = obs.robot_radius + params_.margin;
  const auto [x0, y0] = map_.cell_of(want - Vec2{reach, reach});
  const auto [x1, y1] = map_.cell_of(want + Vec2{reach, reach});
  for (std::int32_t iy = y0; iy <= y1; ++iy) {
    for (std::int32_t ix = x0; ix <= x1; ++ix) {
      if (distance(map_.center(ix, iy), want) > reach) continue;
      // Never the robot's own cell: it stands there.
      if (map_.cell_of(p) == std::pair{ix, iy}) continue;
      map_.add(ix, iy, kMapClosed, &fresh);
    }
  }
  field_valid_ = false;
}

PlanStep SwbfoPlanner::descend(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  // A field cut round the robot sees no wall beyond its box: when the robot has come no closer
  // to its goal within progress_window, the window doubles, and a new field takes in more of
  // what the robot knows.
  if (stalled(obs) && field_valid_ && field_.cut() && std::isfinite(window_margin_)) {
    grow_window();
    field_valid_ = false;
    best_time_ = obs.t;
  }
  // A new field when the map has changed (at most once in two body times: a second for the
  // reference robot), or when the robot has left it.
  bool trap = false;
  const double body_time = context_.scale.body_time();
  if (!field_valid_ || !field_.covers(p) || field_.near_cut(p) || vos_changed_ ||
      (map_changed_ && obs.t - field_time_ >= 2.0 * body_time && way_touched()) ||
      (seen_changed_ && obs.t - field_time_ >= 10.0 * body_time)) {
    const double before = field_valid_ ? field_near(p) : GoalField::kInfinity;
    refresh_field(obs);
    // The way ahead was found closed: the robot stands in a pocket, the thesis's local minimum.
    // The map already steers it out; the virtual obstacle marks the place, as SWBFO does, for
    // the swarm and in its own field.
    const double after = field_near(p);
    // Only what it sensed itself: a closure the swarm told it of, far off, is no trap it is in.
    trap = sensed_closure_ && std::isfinite(before) && std::isfinite(after) && after - before > params_.dis;
    sensed_closure_ = false;
    map_changed_ = false;
    vos_changed_ = false;
    seen_changed_ = false;
    changed_.clear();
    changed_checked_ = 0;
  }
  if (!std::isfinite(field_near(p))) refresh_field(obs);  // it has moved into a cell off the field
  if (!std::isfinite(field_near(p))) {
    // Even the optimistic field, which only the solid cells it has sensed may block, has no way:
    // the goal is cut off from the robot.
    PlanStep out;
    out.target = p;
    out.status = PlanStatus::Unreachable;
    out.mode = "unreachable";
    return out;
  }
  bool trapped = false;
  PlanStep out = forager_.step(obs, trapped, [&](const Observation& o, Rng& rng) { return choose_down_field(o, rng); });
  out.max_speed = std::min({out.max_speed, regulated_speed(obs, context_.scale), stopping_speed(obs)});
  if (out.mode == "forage") out.mode = "descend";
  // A new field may turn the way round. Turning at speed sweeps the body sideways, along an
  // arc the safety test of the target never saw: brake first, in a straight line, then turn.
  const double turn = std::abs(wrap_angle(angle_of(out.target - p) - obs.pose.yaw));
  if (distance(out.target, p) > 1e-9 && turn > 1.0 && norm(obs.velocity) > 0.125 * context_.scale.max_speed) {
    out.target = p;
    out.mode = "brake";
  }
  guard_.apply(obs, out);
  if (trapped) {
    close_way(obs, out.mapped);
    out.local_minimum = true;
    out.mode = "close";
  } else if (trap) {
    out.local_minimum = true;
    out.mode = "trap";
    if (!is_jam(obs)) {
      if (auto vo = virtual_obstacle_at(p, obs)) out.proposed.push_back(*vo);
    }
  }
  return out;
}

void SwbfoPlanner::grow_window() {
  // Doubled, and infinite (every known cell) once it would pass the arena's extent.
  const Aabb& b = context_.bounds;
  const double extent = std::max(b.max.x - b.min.x, b.max.y - b.min.y);
  window_margin_ = window_margin_ * 2.0 > extent ? GoalField::kInfinity : window_margin_ * 2.0;
}

void SwbfoPlanner::refresh_field(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  // Over a window round the robot and its goal first, grown while it holds no way: a field over
  // the whole arena would cost the arena's cells every second.
  if (window_margin_ == 0.0) window_margin_ = first_window(obs);
  // The last field repaired where the map changed, rather than computed anew, while it is a
  // planned one for this goal and the robot stays well inside it (issue 14.4).
  const bool repaired = field_valid_ && field_.rule() == FieldRule::Plan && field_.goal_cell() == map_.cell_of(obs.goal) &&
                        field_.covers(p) && !field_.near_cut(p) && field_.update(map_, known_vos_, field_.cells() / 8) &&
                        std::isfinite(field_near(p));
  // Once the window has grown (the box held no way, or brought no progress), a cut box's sides
  // take in the walls known beyond it as well.
  auto grown = [&] { return window_margin_ > first_window(obs); };
  // Focused on the robot: what it reads until the next refresh lies on the way down from it,
  // which any focus holds, and round it, among its candidates a step away, which a focus of two
  // steps holds over free ground. Any other value is computed when read (the focus widened), so
  // the focus decides what is computed first, not what is read: one sensor range computed twice
  // the cells, for the same reads (PERFORMANCE.md, "Issue 14, tenth pass").
  const double focus = 2.0 * params_.step;
  for (; !repaired;) {
    field_.compute(map_, obs.goal, p, known_vos_, FieldRule::Plan, 3.0, 4.0, 16.0, window_margin_,
                   params_.unknown_cost, grown(), focus);
    if (std::isfinite(field_near(p)) || !std::isfinite(window_margin_)) break;
    grow_window();
  }
  // No way with room for the body and its margin: the optimistic way through narrow places
  // (and unseen gaps next to them) still leads where there is something to learn; then the ways
  // it closed itself, tried again; then the way between solid cells that only touch at a corner.
  // The last has none only when the solid cells cut the robot off from its goal.
  auto explore = [&] {
    field_.compute(map_, obs.goal, p, known_vos_, FieldRule::Explore, 3.0, 4.0, 16.0, GoalField::kInfinity,
                   params_.unknown_cost, grown(), focus);
  };
  if (!repaired && !std::isfinite(field_near(p))) explore();
  if (!repaired && !std::isfinite(field_near(p))) {
    map_.clear_closed();
    if (obs.swarm_map != nullptr && !closed_cleared_) {
      closed_cleared_ = true;  // the swarm's closed ways too, from now on
      map_.set_overlay(obs.swarm_map, static_cast<std::uint8_t>(~kMapClosed));
    }
    explore();
  }
  if (!repaired && !std::isfinite(field_near(p))) field_.compute(map_, obs.goal, p, {}, FieldRule::Solid);
  field_valid_ = true;
  field_time_ = obs.t;
  // The cells of the way down and their neighbours, for way_touched().
  way_cells_.clear();
  changed_checked_ = 0;
  way_tiles_.clear();
  way_flags_.clear();
  layer_ = obs.swarm_map;
  field_layer_stamp_ = layer_ != nullptr ? layer_->stamp() : 0;
  for (Vec2 w : field_.descent(p, 4000)) {
    const auto [ix, iy] = map_.cell_of(w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!way_cells_.insert(cell_key(ix + dx, iy + dy)).second) continue;
        if (layer_ != nullptr && map_.inside(ix + dx, iy + dy)) {
          way_flags_.push_back({.ix = ix + dx, .iy = iy + dy, .flags = map_.flags(ix + dx, iy + dy)});
        }
      }
    }
  }
  // The way's cells by tile, for way_touched()'s look at the layer's tiles.
  std::sort(way_flags_.begin(), way_flags_.end(), [](const WayFlags& u, const WayFlags& v) {
    const auto ku = cell_key(u.ix / MapLayer::kTile, u.iy / MapLayer::kTile);
    const auto kv = cell_key(v.ix / MapLayer::kTile, v.iy / MapLayer::kTile);
    return ku != kv ? ku < kv : cell_key(u.ix, u.iy) < cell_key(v.ix, v.iy);
  });
  for (std::size_t k = 0; k < way_flags_.size(); ++k) {
    const std::int32_t tx = way_flags_[k].ix / MapLayer::kTile, ty = way_flags_[k].iy / MapLayer::kTile;
    if (way_tiles_.empty() || way_tiles_.back().tx != tx || way_tiles_.back().ty != ty) {
      way_tiles_.push_back({.tx = tx, .ty = ty, .begin = k, .end = k});
    }
    way_tiles_.back().end = k + 1;
  }
}

bool SwbfoPlanner::path_blocked(const Observation& obs, Vec2 waypoint) const {
  const Vec2 p = obs.pose.position;
  const double keep = obs.robot_radius + params_.margin;
  for (const SensedObstacle& o : obs.obstacles) {
    if (!is_moving(o)) continue;
    const double extra = moving_allowance(o, context_.scale);
    // The whole way to the waypoint, not only its end: it may pass right by a robot that stands
    // beside the robot now.
    for (double f : {0.25, 0.5, 0.75, 1.0}) {
      if (surface_distance(o, p + (waypoint - p) * f) < keep + extra) return true;
    }
  }
  return false;
}

PlanStep SwbfoPlanner::retreat(const Observation& obs) {
  const Vec2 p = obs.pose.position;
  // Waypoints are record_spacing apart: move on once within that of the current one.
  while (waypoint_ > retreat_goal_ && distance(p, path_[waypoint_]) < params_.record_spacing) --waypoint_;
  PlanStep out;
  out.mode = "retreat";
  out.max_speed = regulated_speed(obs, context_.scale);
  if (waypoint_ > retreat_goal_ || distance(p, path_[waypoint_]) >= params_.record_spacing) {
    // The path was free when the robot came; another robot may stand on it now. Wait for it,
    // and after wait_time end the retreat where the robot is.
    if (!path_blocked(obs, path_[waypoint_])) {
      retreat_blocked_since_ = -1.0;
      out.target = path_[waypoint_];
      return out;
    }
    if (auto away = evade(obs, params_.step, 0.5 * params_.margin + 0.1 * obs.robot_radius, context_.scale)) {
      out.target = *away;
      out.mode = "evade";
      return out;
    }
    if (retreat_blocked_since_ < 0.0) retreat_blocked_since_ = obs.t;
    if (obs.t - retreat_blocked_since_ < params_.wait_time) {
      out.target = p;
      out.mode = "wait";
      return out;
    }
  }
  retreat_blocked_since_ = -1.0;
  // Arrived (or gave up waiting): drop the virtual obstacle at the trap point and forage again from here.
  path_.resize(retreat_goal_ + 1);
  retreating_ = false;
  forager_.reset();
  reset_progress(obs);
  if (!jammed_) {
    if (auto vo = virtual_obstacle_at(trap_point_, obs)) out.proposed.push_back(*vo);
  }
  out.target = p;
  out.mode = "forage";
  return out;
}

}  // namespace forage
