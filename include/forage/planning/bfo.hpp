#pragma once
// Bacterial foraging path planning (planner `bfo`), the thesis's baseline: Hossain & Ferdous
// 2015, after Mohajer et al. 2013 (RPOA), thesis eqs. 4.1-4.6.
//
// Each planning step places `bacteria` candidates on the circle of radius `step` around the
// robot, in random directions (eq. 4.1), and scores each by a Gaussian cost (eqs. 4.2-4.4):
//
//   J(θ) = Σ_sensed H_o·exp(-W_o·d(θ)²)  -  H_g·exp(-W_g·|θ - goal|²)
//
// where d is the distance from θ to the obstacle's surface. With the errors
//   e_J = J(θ) - J(p)            (eq. 4.6)      e_d = |θ - goal| - |p - goal|   (eq. 4.5)
// a candidate is admissible when e_J < 0 and e_d < 0, and the robot heads for the admissible
// candidate with the smallest e_d. None admissible means a local minimum: `bfo` declares stuck.
//
// Departures from the thesis (docs/algorithms/bfo.md):
// - candidates that would bring the body within `margin` of an obstacle (at the candidate or
//   halfway to it) are never chosen: the thesis's point robot had no body;
// - e_J <= 0 is accepted where the cost is flat to double precision (both J values equal), far
//   from every obstacle, where the goal Gaussian has underflowed; the strict test would stop
//   the robot in open space for no reason;
// - a trap is declared only after `patience` consecutive planning attempts, each with fresh
//   random candidates, find nothing admissible, and not while a moving obstacle (another robot,
//   say) is what blocks the way, for up to `wait_time`;
// - the robot is a differential-drive body: the chosen candidate is a target for the tracking
//   controller, and a new plan is made when the robot is within half a step of it.

#include <functional>
#include <optional>
#include "forage/planning/rng.hpp"
#include <span>
#include <vector>

#include "forage/planning/params.hpp"
#include "forage/planning/planner.hpp"
#include "forage/planning/safety.hpp"
#include "forage/planning/regulation.hpp"

namespace forage {

struct BfoParams {
  double bacteria = 100;       ///< candidates per planning step [-], 1..10000; more samples the circle finer, costs linearly
  double step = 1.0;           ///< chemotactic step, the candidate circle's radius [m], > 0; default one body diameter; larger is faster but coarser near obstacles
  double h_obstacle = 1.0;     ///< H_o, height of an obstacle's Gaussian [-], > 0
  double w_obstacle = 0.08;    ///< W_o, width parameter of an obstacle's Gaussian [1/m^2], > 0; default 0.08 / body diameter^2 (1/e at 3.5 diameters; swbfo's is narrower); smaller reacts from further away and closes wider gaps
  double h_goal = 10.0;        ///< H_g, depth of the goal's Gaussian [-], > 0; larger pulls harder through gaps
  double w_goal = 5e-5;        ///< W_g, width parameter of the goal's Gaussian [1/m^2], > 0; default 5e-5 / body diameter^2: its pull 2·H_g·W_g·D·exp(-W_g·D²) peaks at D = 1/sqrt(2·W_g) = 100 diameters; keep W_g·D² well below 700
  double margin = 0.2;         ///< clearance kept between body and obstacles [m], >= 0; default 0.4 radius: swbfo's guard (planning/safety.hpp) keeps the arcs the segments do not see clear, so no more is needed
  double patience = 5;         ///< consecutive empty planning attempts before a trap is declared [-], >= 1
  double wait_time = 10.0;     ///< how long to wait for a moving obstacle that blocks the way [s], >= 0; default 20 body times (diameter / top speed)
};

inline constexpr ParamSpec<BfoParams> kBfoParamTable[] = {
    {"bacteria", &BfoParams::bacteria, 1.0, 10000.0, false, "-", "candidates per planning step"},
    {"step", &BfoParams::step, 0.0, kNoLimit, true, "m", "chemotactic step, the candidate circle's radius",
     "2·radius", [](const Scale& s) { return s.body(); }},
    {"h_obstacle", &BfoParams::h_obstacle, 0.0, kNoLimit, true, "-", "height of an obstacle's Gaussian"},
    {"w_obstacle", &BfoParams::w_obstacle, 0.0, kNoLimit, true, "1/m^2", "width parameter of an obstacle's Gaussian",
     "0.08 / (2·radius)^2", [](const Scale& s) { return 0.08 / (s.body() * s.body()); }},
    {"h_goal", &BfoParams::h_goal, 0.0, kNoLimit, true, "-", "depth of the goal's Gaussian"},
    {"w_goal", &BfoParams::w_goal, 0.0, kNoLimit, true, "1/m^2", "width parameter of the goal's Gaussian",
     "5e-5 / (2·radius)^2", [](const Scale& s) { return 5e-5 / (s.body() * s.body()); }},
    {"margin", &BfoParams::margin, 0.0, kNoLimit, false, "m", "clearance kept between body and obstacles",
     "0.4·radius", [](const Scale& s) { return 0.4 * s.radius; }},
    {"patience", &BfoParams::patience, 1.0, 1e6, false, "-", "empty planning attempts before a trap"},
    {"wait_time", &BfoParams::wait_time, 0.0, 1e6, false, "s", "wait for a moving obstacle in the way",
     "20·(2·radius) / max_wheel_speed", [](const Scale& s) { return 20.0 * s.body_time(); }},
};

/// Eqs. 4.2-4.3: one obstacle's repulsion at surface distance d [m] (d < 0, inside, counts as 0).
double bfo_obstacle_cost(double d, double h_obstacle, double w_obstacle);
/// Eq. 4.4: the goal's attraction at θ.
double bfo_goal_cost(Vec2 theta, Vec2 goal, double h_goal, double w_goal);
/// J(θ): every sensed obstacle and every known virtual obstacle (a disc) repels, the goal attracts.
double bfo_cost(Vec2 theta, const Observation& obs, const BfoParams& params);

/// Eq. 4.1: n candidates on the circle of radius step around p, in uniformly random directions.
std::vector<Vec2> bfo_candidates(Vec2 p, double step, std::size_t n, Rng& rng);

struct ScoredCandidate {
  Vec2 point;
  double e_j = 0.0;  ///< eq. 4.6
  double e_d = 0.0;  ///< eq. 4.5
  bool safe = true;  ///< body keeps the margin at the candidate and on the way to it
};

/// Scores candidates against the observation.
std::vector<ScoredCandidate> bfo_score(std::span<const Vec2> candidates, const Observation& obs,
                                       const BfoParams& params, const Scale& scale);

/// The selection rule: the safe candidate with e_J < 0 (or a flat e_J = 0) and e_d < 0 that
/// has the smallest e_d; none when no candidate is admissible.
std::optional<std::size_t> bfo_select(std::span<const ScoredCandidate> scored);

/// bfo_select(bfo_score(candidates, ...)), the same index, for a fraction of the work: the
/// candidates are scored in order of e_d, and only until the first admissible one.
std::optional<std::size_t> bfo_choose(std::span<const Vec2> candidates, const Observation& obs,
                                      const BfoParams& params, const Scale& scale);

/// True when a sensed moving obstacle (another robot, say) is within reach of the candidate
/// circle, or a body diameter beyond it: then an empty plan may only mean "wait".
bool blocked_by_moving(const Observation& obs, double step, double margin, const Scale& scale);

/// One BFO foraging decision, shared by `bfo` and `swbfo`: samples, scores and selects.
std::optional<Vec2> bfo_forage(const Observation& obs, const BfoParams& params, const Scale& scale, Rng& rng);

/// The foraging loop that `bfo` and `swbfo` share: it keeps its target until the robot is
/// within half a step of it (or the target is no longer safe), then plans anew; with nothing
/// admissible it holds still, and reports a trap after `patience` consecutive empty attempts.
/// But when what holds it is traffic, it first gives way to what moves towards it or waits, up
/// to wait_time. Traffic: a moving obstacle within reach (blocked_by_moving), or moving
/// obstacles alone, when the same candidates would leave one admissible without them. A
/// crowd's Gaussians otherwise read as a local minimum a few metres before any robot is near.
class Forager {
 public:
  Forager(const BfoParams& params, std::uint64_t seed, const Scale& scale);
  /// Picks the next target for an observation, or none when nothing is admissible (bfo_forage,
  /// for `bfo`). It may be asked twice a step, the second time with the same generator's state
  /// and the moving obstacles left out, and must then draw the same candidates.
  using Chooser = std::function<std::optional<Vec2>(const Observation&, Rng&)>;
  /// The step towards the next target; trapped is set with a hold when a trap is declared.
  PlanStep step(const Observation& obs, bool& trapped);
  /// The same loop with another choice of target (swbfo's memory mode).
  PlanStep step(const Observation& obs, bool& trapped, const Chooser& choose);
  /// Forgets the target and the counters (after a retreat, say).
  void reset();

 private:
  /// True when obs senses a moving obstacle and choose, with rng as it was before this step's
  /// choice, finds a target once the moving obstacles are left out.
  bool held_by_traffic(const Observation& obs, const Chooser& choose, const Rng& rng) const;

  BfoParams params_;
  Rng rng_;
  Scale scale_;
  std::optional<Vec2> target_;
  int empty_attempts_ = 0;
  double blocked_since_ = -1.0;
};

class BfoPlanner final : public LocalPlanner {
 public:
  BfoPlanner(const BfoParams& params, const PlannerContext& context);
  std::string_view name() const override { return "bfo"; }
  PlanStep step(const Observation& obs) override;

 private:
  Forager forager_;
  Scale scale_;
  StepGuard guard_;
};

}  // namespace forage
