// BFO's and SWBFO's equations on hand-computed cases (thesis eqs. 4.1-4.6 and 15).

#include "forage/planning/bfo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "forage/planning/swbfo.hpp"

namespace forage {
namespace {

constexpr double kTol = 1e-12;

/// An observation at p with one sensed disc.
struct OneDisc {
  Shape disc;
  SensedObstacle sensed;
  Observation obs;

  OneDisc(Vec2 p, Vec2 goal, Circle c, Vec2 velocity = {}) : disc(c) {
    sensed.shape = &disc;
    sensed.velocity = velocity;
    sensed.surface = closest_point(disc, p);
    obs.pose = {p, 0.0};
    obs.goal = goal;
    obs.obstacles = {&sensed, 1};
  }
};

TEST(Bfo, ObstacleCostIsAGaussianOfTheSurfaceDistance) {  // eqs. 4.2-4.3
  EXPECT_NEAR(bfo_obstacle_cost(0.0, 2.0, 0.5), 2.0, kTol);
  EXPECT_NEAR(bfo_obstacle_cost(2.0, 2.0, 0.5), 2.0 * std::exp(-2.0), kTol);
  EXPECT_NEAR(bfo_obstacle_cost(-1.0, 2.0, 0.5), 2.0, kTol);  // inside counts as on the surface
}

TEST(Bfo, GoalCostIsANegativeGaussian) {  // eq. 4.4
  EXPECT_NEAR(bfo_goal_cost({3.0, 4.0}, {0.0, 0.0}, 10.0, 0.01), -10.0 * std::exp(-0.25), kTol);
  EXPECT_NEAR(bfo_goal_cost({1.0, 1.0}, {1.0, 1.0}, 10.0, 0.01), -10.0, kTol);
}

TEST(Bfo, CostSumsSensedAndVirtualObstaclesAndTheGoal) {
  OneDisc w({0.0, 0.0}, {10.0, 0.0}, Circle{{5.0, 0.0}, 1.0});
  const VirtualObstacle vo{.center = {0.0, 5.0}, .radius = 2.0};
  w.obs.virtual_obstacles = {&vo, 1};
  BfoParams p;
  p.h_obstacle = 1.0;
  p.w_obstacle = 0.1;
  p.h_goal = 3.0;
  p.w_goal = 0.001;
  // theta = (2, 0): disc surface at 2 m, VO rim at sqrt(4 + 25) - 2, goal at 8 m.
  const double expected = std::exp(-0.1 * 4.0) + std::exp(-0.1 * std::pow(std::sqrt(29.0) - 2.0, 2)) -
                          3.0 * std::exp(-0.001 * 64.0);
  EXPECT_NEAR(bfo_cost({2.0, 0.0}, w.obs, p), expected, kTol);
}

TEST(Bfo, CandidatesLieOnTheStepCircleAndDependOnlyOnTheSeed) {  // eq. 4.1
  Rng a(42), b(42), c(43);
  const auto ca = bfo_candidates({1.0, 2.0}, 1.5, 100, a);
  const auto cb = bfo_candidates({1.0, 2.0}, 1.5, 100, b);
  const auto cc = bfo_candidates({1.0, 2.0}, 1.5, 100, c);
  ASSERT_EQ(ca.size(), 100u);
  for (const Vec2& v : ca) EXPECT_NEAR(distance(v, {1.0, 2.0}), 1.5, 1e-12);
  EXPECT_EQ(ca, cb);
  EXPECT_NE(ca, cc);
  // Directions spread over the circle: every quadrant is hit.
  int quadrants[4] = {};
  for (const Vec2& v : ca) ++quadrants[(v.x > 1.0 ? 1 : 0) + (v.y > 2.0 ? 2 : 0)];
  for (int q : quadrants) EXPECT_GT(q, 10);
}

TEST(Bfo, ErrorsAreCostAndDistanceDifferences) {  // eqs. 4.5-4.6
  OneDisc w({0.0, 0.0}, {0.0, 10.0}, Circle{{5.0, 0.0}, 1.0});
  const BfoParams p;
  const Vec2 cands[] = {{0.0, 1.0}, {0.0, -1.0}};
  const auto scored = bfo_score(cands, w.obs, p, Scale{});
  ASSERT_EQ(scored.size(), 2u);
  EXPECT_NEAR(scored[0].e_d, 9.0 - 10.0, kTol);
  EXPECT_NEAR(scored[1].e_d, 11.0 - 10.0, kTol);
  EXPECT_NEAR(scored[0].e_j, bfo_cost({0.0, 1.0}, w.obs, p) - bfo_cost({0.0, 0.0}, w.obs, p), kTol);
}

TEST(Bfo, SelectsTheAdmissibleCandidateClosestToTheGoal) {
  const std::vector<ScoredCandidate> s = {
      {{0, 0}, -0.1, -0.5, true},   // admissible
      {{0, 0}, -0.1, -0.9, true},   // admissible, best
      {{0, 0}, 0.2, -1.0, true},    // cost rises: not admissible
      {{0, 0}, -0.3, 0.1, true},    // moves away from the goal: not admissible
      {{0, 0}, -0.5, -1.0, false},  // would touch an obstacle
  };
  EXPECT_EQ(bfo_select(s), std::optional<std::size_t>(1));
  EXPECT_EQ(bfo_select(std::span(s).subspan(2)), std::nullopt);
}

TEST(Bfo, ChoosingInOrderOfProgressPicksWhatSelectingAmongAllScoresPicks) {
  // bfo_choose scores only until the first admissible candidate in order of e_d: it must pick
  // the very index bfo_select picks from every candidate's score, on cluttered observations
  // with discs, a wall, robots that move and virtual obstacles, and when nothing is admissible.
  Rng rng(7);
  int chosen = 0, none = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 p{10.0 * rng.uniform(), 10.0 * rng.uniform()};
    const Vec2 goal{-20.0 + 60.0 * rng.uniform(), -20.0 + 60.0 * rng.uniform()};
    std::vector<Shape> shapes;
    const int discs = static_cast<int>(30 * rng.uniform());
    for (int i = 0; i < discs; ++i) {
      shapes.emplace_back(Circle{{p.x - 6.0 + 12.0 * rng.uniform(), p.y - 6.0 + 12.0 * rng.uniform()},
                                 0.2 + 1.5 * rng.uniform()});
    }
    shapes.emplace_back(Wall{{{p.x - 3.0, p.y + 1.0 + 2.0 * rng.uniform()}, {p.x + 3.0, p.y + 1.5}}, 0.3});
    std::vector<SensedObstacle> sensed(shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      sensed[i].shape = &shapes[i];
      sensed[i].id = static_cast<std::uint32_t>(i);
      if (i % 3 == 1) {
        sensed[i].kind = SensedKind::Robot;
        sensed[i].velocity = {rng.uniform() - 0.5, rng.uniform() - 0.5};
      }
      sensed[i].surface = closest_point(shapes[i], p);
    }
    std::vector<VirtualObstacle> vos;
    for (int i = 0; i < trial % 4; ++i) {
      vos.push_back({.center = {p.x - 4.0 + 8.0 * rng.uniform(), p.y - 4.0 + 8.0 * rng.uniform()}, .radius = 1.0});
    }
    Observation obs;
    obs.pose = {p, 0.0};
    obs.goal = goal;
    obs.obstacles = sensed;
    obs.virtual_obstacles = vos;
    BfoParams params;
    params.h_obstacle = 0.5 + 2.0 * rng.uniform();
    params.w_obstacle = 0.05 + 2.0 * rng.uniform();
    params.h_goal = 1.0 + 5.0 * rng.uniform();
    params.w_goal = 1e-4 + 1e-2 * rng.uniform();
    const auto cands = bfo_candidates(p, params.step, 100, rng);
    const auto expected = bfo_select(bfo_score(cands, obs, params, Scale{}));
    ASSERT_EQ(bfo_choose(cands, obs, params, Scale{}), expected) << "trial " << trial;
    (expected ? chosen : none) += 1;
  }
  // Both outcomes were exercised.
  EXPECT_GT(chosen, 200);
  EXPECT_GT(none, 100);
}

TEST(Bfo, NeverChoosesACandidateThatBringsTheBodyIntoAnObstacle) {
  // The goal is straight through a disc 1.2 m ahead: the candidates towards it are unsafe.
  OneDisc w({0.0, 0.0}, {0.0, 50.0}, Circle{{0.0, 2.7}, 1.0});
  const BfoParams p;
  Rng rng(1);
  const auto cands = bfo_candidates({0.0, 0.0}, p.step, 400, rng);
  for (const ScoredCandidate& c : bfo_score(cands, w.obs, p, Scale{})) {
    if (c.safe) {
      EXPECT_GE(distance(c.point, {0.0, 2.7}) - 1.0, w.obs.robot_radius + p.margin - 1e-12);
    }
  }
}

TEST(Bfo, DeclaresStuckInFrontOfAWallAfterPatience) {
  // A wall across the way, the robot right at the margin: nothing admissible.
  Shape wall = Wall{{{-20.0, 1.6}, {20.0, 1.6}}, 1.0};
  SensedObstacle sensed{.shape = &wall, .surface = closest_point(wall, {0.0, 0.0})};
  Observation obs;
  obs.pose = {{0.0, 0.0}, 1.57};
  obs.goal = {0.0, 30.0};
  obs.obstacles = {&sensed, 1};
  BfoPlanner planner({}, {});
  int steps = 0;
  PlanStep s;
  do {
    s = planner.step(obs);
    ++steps;
  } while (s.status == PlanStatus::Moving && steps < 100);
  EXPECT_EQ(s.status, PlanStatus::Stuck);
  EXPECT_TRUE(s.local_minimum);
  EXPECT_EQ(steps, 5);  // default patience
}

TEST(Bfo, ARowOfRobotsIsTrafficNotATrap) {
  // A row of discs 0.2 m apart ahead, their surfaces 1.5 m off (within the reach at which a
  // moving obstacle stands in the way, blocked_by_moving) or 3.5 m (beyond it): either way
  // their Gaussians leave no candidate admissible. Static discs are a trap, declared after
  // patience. Robots are traffic, even beyond that reach: without them a candidate would be
  // admissible, so the planner waits (wait_time) instead.
  const BfoParams p;
  for (const double row : {2.0, 4.0}) {
    for (const bool robots : {false, true}) {
      std::vector<Shape> discs;
      for (double x = -8.4; x <= 8.5; x += 1.2) discs.push_back(Circle{{x, row}, 0.5});
      std::vector<SensedObstacle> sensed;
      for (const Shape& d : discs) {
        sensed.push_back({.kind = robots ? SensedKind::Robot : SensedKind::Obstacle, .shape = &d,
                          .surface = closest_point(d, {0.0, 0.0})});
      }
      Observation obs;
      obs.pose = {{0.0, 0.0}, 1.57};
      obs.goal = {0.0, 30.0};
      obs.obstacles = sensed;
      ASSERT_EQ(blocked_by_moving(obs, p.step, p.margin, Scale{}), robots && row < 3.0) << row;
      BfoPlanner planner(p, {});
      int steps = 0;
      PlanStep s;
      do {
        obs.t = 0.05 * steps++;
        s = planner.step(obs);
      } while (s.status == PlanStatus::Moving && steps < 100);
      if (robots) {
        EXPECT_EQ(s.status, PlanStatus::Moving) << row;
        EXPECT_EQ(s.mode, "wait") << row;  // 5 s of the 10 s wait_time
      } else {
        EXPECT_EQ(s.status, PlanStatus::Stuck) << row;
        EXPECT_EQ(steps, 5) << row;  // default patience
      }
    }
  }
}

TEST(Swbfo, RetreatPointIsTheFirstPointMoreThanDisBack) {  // thesis eq. 15
  const std::vector<Vec2> path = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}};
  EXPECT_EQ(retreat_index(path, {0, 5}, 2.5), 2u);
  EXPECT_EQ(retreat_index(path, {0, 5}, 3.0), 1u);   // "more than": the point exactly 3 m back is not
  EXPECT_EQ(retreat_index(path, {0, 5}, 10.0), 0u);  // too short a history: its start
}

TEST(Swbfo, RetreatsAlongItsPathThenPlacesAVirtualObstacleAtTheTrap) {
  Shape wall = Wall{{{-20.0, 11.6}, {20.0, 11.6}}, 1.0};
  SwbfoParams p;
  p.dis = 3.0;
  p.memory = 0;  // the thesis's method: retreat along the path (memory steers out instead)
  SwbfoPlanner planner(p, {});
  Observation obs;
  obs.goal = {0.0, 30.0};
  // Drive it up the y axis by hand towards the wall, recording its path, until it reports the
  // local minimum in front of the wall (where the wall's cost rises faster than the goal's falls).
  SensedObstacle sensed{.shape = &wall};
  obs.obstacles = {&sensed, 1};
  double t = 0.0;
  PlanStep s;
  double trap_y = 0.0;
  for (double y = 0.0; y <= 11.0; y += 0.25) {
    obs.pose = {{0.0, y}, 1.57};
    sensed.surface = closest_point(wall, obs.pose.position);
    for (int k = 0; k < 6 && s.mode != "retreat"; ++k) {  // patience is 5 attempts
      obs.t = (t += 0.1);
      s = planner.step(obs);
    }
    if (s.mode == "retreat") {
      trap_y = y;
      break;
    }
  }
  ASSERT_EQ(s.mode, "retreat");
  EXPECT_TRUE(s.local_minimum);
  EXPECT_GT(trap_y, 3.0);
  EXPECT_LT(s.target.y, trap_y);  // back down its own path
  // Walk it back along the targets it gives.
  std::vector<VirtualObstacle> placed;
  for (int i = 0; i < 200 && placed.empty(); ++i) {
    obs.t = (t += 0.1);
    obs.pose.position = s.target;
    sensed.surface = closest_point(wall, obs.pose.position);
    s = planner.step(obs);
    placed = s.proposed;
  }
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_NEAR(placed[0].center.y, trap_y, 1e-9);  // at the trap point p_vo
  EXPECT_DOUBLE_EQ(placed[0].radius, p.vo_radius);
  EXPECT_GT(distance(obs.pose.position, placed[0].center), p.dis);  // from more than dis back
}

TEST(Swbfo, ParametersIncludeBfosAndItsOwn) {
  PlannerConfig c{.name = "swbfo", .params = {{"bacteria", 50}, {"dis", 4.0}, {"vo_radius", 2.0}}};
  EXPECT_NO_THROW(read_params<SwbfoParams>(c, kSwbfoParamTable));
  const SwbfoParams p = read_params<SwbfoParams>(c, kSwbfoParamTable);
  EXPECT_EQ(p.bacteria, 50);
  EXPECT_EQ(p.dis, 4.0);
  EXPECT_EQ(p.vo_radius, 2.0);
  c.params = {{"vo_radius", 0.0}};
  EXPECT_THROW(read_params<SwbfoParams>(c, kSwbfoParamTable), InputError);
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

TEST(Rng, IsDeterministicAndUniform) {
  Rng r(0);
  Rng again(0);
  Rng other(1);
  const std::uint64_t first = r();
  EXPECT_EQ(again(), first);
  EXPECT_NE(other(), first);
  // Ten equal bins over 100,000 draws: chi-square with 9 degrees of freedom stays below 27.9
  // (p = 0.001) for a uniform generator.
  int bins[10] = {};
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++bins[static_cast<int>(u * 10.0)];
  }
  double chi2 = 0.0;
  for (int b : bins) chi2 += (b - 10000.0) * (b - 10000.0) / 10000.0;
  EXPECT_LT(chi2, 27.9);
}

}  // namespace
}  // namespace forage
