#include "forage/planning/bfo.hpp"

#include "forage/planning/safety.hpp"
#include "simd/gaussian.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace forage {

double bfo_obstacle_cost(double d, double h_obstacle, double w_obstacle) {
  d = std::max(d, 0.0);
  return h_obstacle * std::exp(-w_obstacle * d * d);
}

double bfo_goal_cost(Vec2 theta, Vec2 goal, double h_goal, double w_goal) {
  return -h_goal * std::exp(-w_goal * distance2(theta, goal));
}

namespace {

/// Beyond this exponent a Gaussian is below 1e-30 of its height: skipping it changes no
/// comparison the selection rule makes at the costs that matter, and saves the exp().
constexpr double kNegligibleExponent = 69.0;

double obstacle_cost(double d, const BfoParams& params, double d_max2) {
  return d > 0.0 && d * d > d_max2 ? 0.0 : bfo_obstacle_cost(d, params.h_obstacle, params.w_obstacle);
}

double clearance_of(Vec2 p, const Observation& obs) {
  double c = std::numeric_limits<double>::infinity();
  for (const SensedObstacle& o : obs.obstacles) c = std::min(c, surface_distance(o, p));
  return c;
}

/// clearance_of(p, obs) >= keep, testing only what may come within keep of p.
bool keeps_clear(Vec2 p, const Observation& obs, double keep) {
  const double reach = distance(p, obs.pose.position);
  for (const SensedObstacle& o : obs.obstacles) {
    if (may_come_within(o, reach, keep) && surface_distance(o, p) < keep) return false;
  }
  return true;
}

}  // namespace

std::vector<Vec2> bfo_candidates(Vec2 p, double step, std::size_t n, Rng& rng) {
  // Rng::uniform, not std::uniform_real_distribution, whose algorithm the standard leaves to
  // the library: the same seed gives the same candidates with any library. The angles first,
  // in the generator's order, then their sines and cosines in one vector call.
  thread_local std::vector<double> angle, sin, cos;
  angle.resize(n);
  sin.resize(n);
  cos.resize(n);
  for (double& a : angle) a = 2.0 * std::numbers::pi * rng.uniform();
  simd::sincos(angle, sin, cos);
  std::vector<Vec2> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = p + Vec2{cos[k], sin[k]} * step;
  return out;
}

namespace {

/// The foraging cost (bfo_cost) of one observation, its terms gathered once and then evaluated
/// at any points. The discs (sensed circles, other robots, virtual obstacles) go to the vector
/// kernel, the rest shape by shape; the sums differ from the thesis's formula in the last bits,
/// not more (tests/planning/bfo_test.cpp, gaussian_kernel_test.cpp). A point's cost does not
/// depend on the points it is evaluated with (the kernel's lanes are independent), so costs
/// evaluated in any batches have the same bits. The terms live in the thread's scratch: one
/// ForagingCost at a time on a thread.
class ForagingCost {
 public:
  ForagingCost(const Observation& obs, const BfoParams& params)
      : params_(params),
        d_max2_(kNegligibleExponent / params.w_obstacle),
        terms_{.h = params.h_obstacle,
               .w = params.w_obstacle,
               .cutoff2 = d_max2_,
               .goal_x = obs.goal.x,
               .goal_y = obs.goal.y,
               .h_goal = params.h_goal,
               .w_goal = params.w_goal} {
    discs_.clear();
    others_.clear();
    for (const SensedObstacle& o : obs.obstacles) {
      // The edges of the bounds limit where the body may go (the safety test) but do not repel:
      // the thesis's cost knows no arena, and a goal a few metres from an edge would otherwise
      // sit in the edge's Gaussian, out of the goal's weak reach near its centre.
      if (o.kind == SensedKind::Boundary) continue;
      if (const auto* c = std::get_if<Circle>(o.shape)) {
        discs_.add(c->center.x + o.offset.x, c->center.y + o.offset.y, c->radius);
      } else {
        others_.push_back(&o);
      }
    }
    for (const VirtualObstacle& v : obs.virtual_obstacles) discs_.add(v.center.x, v.center.y, v.radius);
  }
  ForagingCost(const ForagingCost&) = delete;
  ForagingCost& operator=(const ForagingCost&) = delete;

  /// out[k] = J at (xs[k], ys[k]).
  void operator()(std::span<const double> xs, std::span<const double> ys, std::span<double> out) const {
    simd::gaussian_costs(xs, ys, discs_, terms_, out);
    for (const SensedObstacle* o : others_) {
      for (std::size_t k = 0; k < xs.size(); ++k) {
        out[k] += obstacle_cost(surface_distance(*o, {xs[k], ys[k]}), params_, d_max2_);
      }
    }
  }
  double at(Vec2 p) const {
    double j = 0.0;
    (*this)({&p.x, 1}, {&p.y, 1}, {&j, 1});
    return j;
  }

 private:
  static thread_local simd::Discs discs_;
  static thread_local std::vector<const SensedObstacle*> others_;
  const BfoParams& params_;
  double d_max2_;
  simd::GaussianTerms terms_;
};
thread_local simd::Discs ForagingCost::discs_;
thread_local std::vector<const SensedObstacle*> ForagingCost::others_;

/// Whether the body may go to a candidate: it keeps the margin there, and all the way to it half
/// the margin, or at least does not come closer than it is now (a moving obstacle may have come
/// closer than the margin). The whole segment, not a sample of it: a corner between samples is
/// where a small margin is lost. Only obstacles within reach of the candidate circle are tested.
class CandidateSafety {
 public:
  CandidateSafety(const Observation& obs, const BfoParams& params, const Scale& scale)
      : p_(obs.pose.position),
        keep_(obs.robot_radius + params.margin),
        keep_mid_(std::min(obs.robot_radius + 0.5 * params.margin, clearance_of(p_, obs))) {
    near_.clear();
    for (const SensedObstacle& o : obs.obstacles) {
      const double extra = moving_allowance(o, scale);
      if (o.surface.distance < params.step + keep_ + extra) near_.emplace_back(&o, extra);
    }
  }
  CandidateSafety(const CandidateSafety&) = delete;
  CandidateSafety& operator=(const CandidateSafety&) = delete;

  bool operator()(Vec2 c) const {
    for (const auto& [o, extra] : near_) {
      if (surface_distance(*o, c) < keep_ + extra || swept_surface_distance(*o, p_, c) < keep_mid_ + extra) {
        return false;
      }
    }
    return true;
  }

 private:
  static thread_local std::vector<std::pair<const SensedObstacle*, double>> near_;
  Vec2 p_;
  double keep_, keep_mid_;
};
thread_local std::vector<std::pair<const SensedObstacle*, double>> CandidateSafety::near_;

}  // namespace

double bfo_cost(Vec2 theta, const Observation& obs, const BfoParams& params) {
  // The same sums as bfo_score's, so that a candidate's e_J is exactly a difference of these.
  return ForagingCost(obs, params).at(theta);
}

std::vector<ScoredCandidate> bfo_score(std::span<const Vec2> candidates, const Observation& obs,
                                       const BfoParams& params, const Scale& scale) {
  const Vec2 p = obs.pose.position;
  thread_local std::vector<double> xs, ys, costs;
  const std::size_t n = candidates.size() + 1;
  xs.resize(n);
  ys.resize(n);
  costs.resize(n);
  xs[0] = p.x;
  ys[0] = p.y;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    xs[k + 1] = candidates[k].x;
    ys[k + 1] = candidates[k].y;
  }
  ForagingCost(obs, params)(xs, ys, costs);
  const double j_here = costs[0];
  const double d_here = distance(p, obs.goal);
  const CandidateSafety safe(obs, params, scale);
  std::vector<ScoredCandidate> out;
  out.reserve(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Vec2 c = candidates[k];
    out.push_back({c, costs[k + 1] - j_here, distance(c, obs.goal) - d_here, safe(c)});
  }
  return out;
}

std::optional<std::size_t> bfo_choose(std::span<const Vec2> candidates, const Observation& obs,
                                      const BfoParams& params, const Scale& scale) {
  // The selection rule wants the least e_d among the admissible: so the candidates are taken in
  // order of e_d (ties by index, as bfo_select breaks them), only those with e_d < 0, and costs
  // and safety are evaluated a batch at a time until one is admissible. The first admissible
  // is bfo_select's choice, with the same bits: a point's cost does not depend on its batch.
  const Vec2 p = obs.pose.position;
  const double d_here = distance(p, obs.goal);
  using Item = std::pair<double, std::size_t>;
  thread_local std::vector<double> e_d;
  e_d.resize(candidates.size());
  double least = 0.0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    e_d[k] = distance(candidates[k], obs.goal) - d_here;
    least = std::min(least, e_d[k]);
  }
  // The order is needed only as far as the first admissible, mostly among the best few: the
  // candidates within about 23 degrees of the best direction (for a far goal; e_d <= 0.92 of
  // the least) are sorted first, the rest a batch at a time when they are reached. Without
  // branches: half the candidates go, at random.
  const double band = 0.92 * least;
  thread_local std::vector<Item> front, rest;
  front.resize(candidates.size());
  rest.resize(candidates.size());
  std::size_t f = 0, r = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const bool progress = e_d[k] < 0.0, in_band = e_d[k] <= band;
    front[f] = {e_d[k], k};
    rest[r] = {e_d[k], k};
    f += progress && in_band ? 1 : 0;
    r += progress && !in_band ? 1 : 0;
  }
  if (f + r == 0) return std::nullopt;
  std::sort(front.begin(), front.begin() + static_cast<std::ptrdiff_t>(f));
  std::size_t rest_sorted = 0;
  auto item = [&](std::size_t pos) -> const Item& {
    if (pos < f) return front[pos];
    const std::size_t i = pos - f;
    if (i == rest_sorted) {
      // The next 8 least of the rest, in order.
      const auto first = rest.begin() + static_cast<std::ptrdiff_t>(i);
      const auto end = rest.begin() + static_cast<std::ptrdiff_t>(r);
      const auto last = first + static_cast<std::ptrdiff_t>(std::min<std::size_t>(8, r - i));
      std::nth_element(first, last - 1, end);
      std::sort(first, last);
      rest_sorted = static_cast<std::size_t>(last - rest.begin());
    }
    return rest[i];
  };
  const ForagingCost cost(obs, params);
  std::optional<CandidateSafety> safe;
  // Batches of 8 points (two AVX2 vectors, four SSE2 ones); the first begins with the robot's.
  constexpr std::size_t kBatch = 8;
  std::array<double, kBatch> xs{}, ys{}, js{};
  std::array<std::size_t, kBatch> index{};
  double j_here = 0.0;
  for (std::size_t pos = 0; pos < f + r;) {
    const std::size_t first = pos == 0 ? 1 : 0;
    xs[0] = p.x;
    ys[0] = p.y;
    std::size_t n = first;
    for (; n < kBatch && pos < f + r; ++n, ++pos) {
      index[n] = item(pos).second;
      xs[n] = candidates[index[n]].x;
      ys[n] = candidates[index[n]].y;
    }
    cost(std::span(xs).first(n), std::span(ys).first(n), std::span(js).first(n));
    if (first == 1) j_here = js[0];
    for (std::size_t i = first; i < n; ++i) {
      if (!(js[i] - j_here <= 0.0)) continue;
      if (!safe) safe.emplace(obs, params, scale);
      if ((*safe)(candidates[index[i]])) return index[i];
    }
  }
  return std::nullopt;
}

std::optional<std::size_t> bfo_select(std::span<const ScoredCandidate> scored) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < scored.size(); ++i) {
    const ScoredCandidate& s = scored[i];
    if (!s.safe || !(s.e_j <= 0.0) || !(s.e_d < 0.0)) continue;
    if (!best || s.e_d < scored[*best].e_d) best = i;
  }
  return best;
}

bool blocked_by_moving(const Observation& obs, double step, double margin, const Scale& scale) {
  for (const SensedObstacle& o : obs.obstacles) {
    if (is_moving(o) && o.surface.distance < obs.robot_radius + step + margin + scale.body()) return true;
  }
  return false;
}

std::optional<Vec2> bfo_forage(const Observation& obs, const BfoParams& params, const Scale& scale, Rng& rng) {
  const auto candidates =
      bfo_candidates(obs.pose.position, params.step, static_cast<std::size_t>(params.bacteria), rng);
  const auto best = bfo_choose(candidates, obs, params, scale);
  if (!best) return std::nullopt;
  return candidates[*best];
}

Forager::Forager(const BfoParams& params, std::uint64_t seed, const Scale& scale)
    : params_(params), rng_(seed), scale_(scale) {}

void Forager::reset() {
  target_.reset();
  empty_attempts_ = 0;
  blocked_since_ = -1.0;
}

PlanStep Forager::step(const Observation& obs, bool& trapped) {
  return step(obs, trapped, [&](const Observation& o, Rng& rng) { return bfo_forage(o, params_, scale_, rng); });
}

bool Forager::held_by_traffic(const Observation& obs, const Chooser& choose, const Rng& rng) const {
  thread_local std::vector<SensedObstacle> still;
  still.clear();
  for (const SensedObstacle& o : obs.obstacles) {
    if (!is_moving(o)) still.push_back(o);
  }
  if (still.size() == obs.obstacles.size()) return false;
  Observation without = obs;
  without.obstacles = still;
  Rng again = rng;
  return choose(without, again).has_value();
}

PlanStep Forager::step(const Observation& obs, bool& trapped, const Chooser& choose) {
  const BfoParams& params = params_;
  const Vec2 p = obs.pose.position;
  trapped = false;
  PlanStep out;
  out.mode = "forage";
  // Keep the target while it is ahead, not yet within half a step, and still clear (a moving
  // obstacle may have come onto it). Half a step further than it was chosen means the robot has
  // been moved off its way (turning towards it moves it a little, which is not that): plan anew
  // from where it is.
  // A target that has fallen behind the robot (it drove past, faster than it could turn) is
  // given up too: circling round it would only orbit it.
  const double to_target = target_ ? distance(p, *target_) : 0.0;
  const bool ahead =
      target_ && std::abs(wrap_angle(angle_of(*target_ - p) - obs.pose.yaw)) < 0.5 * std::numbers::pi;
  if (target_ && ahead && to_target > 0.5 * params.step && to_target <= 1.5 * params.step &&
      keeps_clear(*target_, obs, obs.robot_radius + params.margin)) {
    out.target = *target_;
    return out;
  }
  const Rng before = rng_;
  target_ = choose(obs, rng_);
  if (target_) {
    empty_attempts_ = 0;
    blocked_since_ = -1.0;
    out.target = *target_;
    return out;
  }
  // Nothing admissible: hold still. Traffic in the way may clear; a static trap will not.
  out.target = p;
  out.mode = "hold";
  if (blocked_by_moving(obs, params.step, params.margin, scale_) || held_by_traffic(obs, choose, before)) {
    // Waiting is no place to be hit: what moves towards the robot is given way to.
    if (auto away = evade(obs, params.step, 0.5 * params.margin + 0.1 * obs.robot_radius, scale_)) {
      target_.reset();
      out.target = *away;
      out.mode = "evade";
      return out;
    }
    if (blocked_since_ < 0.0) blocked_since_ = obs.t;
    if (obs.t - blocked_since_ < params.wait_time) {
      out.mode = "wait";
      return out;
    }
  }
  if (++empty_attempts_ >= static_cast<int>(params.patience)) {
    trapped = true;
    reset();
  }
  return out;
}

BfoPlanner::BfoPlanner(const BfoParams& params, const PlannerContext& context)
    : forager_(params, context.seed, context.scale), scale_(context.scale), guard_(context.scale) {}

PlanStep BfoPlanner::step(const Observation& obs) {
  bool trapped = false;
  PlanStep out = forager_.step(obs, trapped);
  guard_.apply(obs, out);  // the arc it drives to the target (planning/safety.hpp)
  if (trapped) {
    out.status = PlanStatus::Stuck;
    out.local_minimum = true;
    out.mode = "stuck";
  }
  return out;
}

}  // namespace forage
