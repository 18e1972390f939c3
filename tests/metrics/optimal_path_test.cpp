// The shortest path of a disc with the map known: hand-computed cases, then the thesis
// scenarios against an independent computation (Theta* on a grid over the exact clearance
// field, written here and sharing nothing with the visibility graph but World::clearance).

#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "forage/metrics/optimal_path.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Aabb kBox{{-50, -50}, {50, 50}};

std::vector<Obstacle> circles(std::initializer_list<Circle> cs) {
  std::vector<Obstacle> out;
  for (const Circle& c : cs) out.push_back({c, {}});
  return out;
}

TEST(OptimalPath, FreeSpaceIsTheStraightLine) {
  const auto path = shortest_path(kBox, {}, {-10, -20}, {20, 20}, 0.5);
  ASSERT_TRUE(path);
  EXPECT_DOUBLE_EQ(path->length, 50.0);
  ASSERT_EQ(path->points.size(), 2u);
}

TEST(OptimalPath, AroundOneDiscOnTheLineIsTangentArcTangent) {
  // Start and goal at distance L from the centre, inflated radius R = 8 + 0.5: two tangents of
  // sqrt(L^2 - R^2) and the arc between the tangent points, of angle pi - 2 acos(R / L).
  const double L = 40.0;
  const double R = 8.5;
  const double exact = 2.0 * std::sqrt(L * L - R * R) + R * (kPi - 2.0 * std::acos(R / L));
  const auto obstacles = circles({{{0, 0}, 8.0}});
  const auto path = shortest_path(kBox, obstacles, {0, -L}, {0, L}, 0.5);
  ASSERT_TRUE(path);
  EXPECT_GE(path->length, exact - 1e-9);        // every path found is collision-free
  EXPECT_LE(path->length, exact * (1 + 1e-3));  // the stated 0.1% bound
  EXPECT_LE(path->length, exact + R * (kPi - 2.0 * std::acos(R / L)) * 8.1e-4);  // arcs' factor only
  // Coarser polygons: still never shorter, further off.
  const auto coarse = shortest_path(kBox, obstacles, {0, -L}, {0, L}, 0.5, {.arc_segments = 8});
  ASSERT_TRUE(coarse);
  EXPECT_GE(coarse->length, exact - 1e-9);
  EXPECT_GT(coarse->length - exact, path->length - exact);
}

TEST(OptimalPath, ParamsValidate) {
  EXPECT_NO_THROW(OptimalPathParams{}.validate());
  EXPECT_THROW((OptimalPathParams{.margin = -0.1}).validate(), InputError);
  EXPECT_THROW((OptimalPathParams{.arc_segments = 6}).validate(), InputError);
  EXPECT_THROW((OptimalPathParams{.arc_segments = 65}).validate(), InputError);
}

TEST(OptimalPath, AMarginKeepsTheBodyFurtherAway) {
  const auto obstacles = circles({{{-6, 0}, 5.0}, {{6, 0}, 5.0}});
  // 2 m gap: a body of 0.9 passes, not with 0.2 m more margin.
  EXPECT_DOUBLE_EQ(shortest_path(kBox, obstacles, {0, -30}, {0, 30}, 0.9)->length, 60.0);
  EXPECT_GT(shortest_path(kBox, obstacles, {0, -30}, {0, 30}, 0.9, {.margin = 0.2})->length, 62.0);
}

TEST(OptimalPath, AroundASquareWrapsTwoRoundedCorners) {
  // Square [-5, 5]^2, body 0.5, start (0, -20), goal (0, 20): by symmetry the path goes round
  // the right side: tangent to the inflated corner (5, -5), a quarter-ish arc, 10 m along
  // x = 5.5, and the mirror image.
  const std::vector<Obstacle> obstacles = {{Polygon{{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}}, {}}};
  const double rho = 0.5;
  const Vec2 s{0, -20};
  const Vec2 c{5, -5};
  const double d = distance(s, c);
  const double phi = angle_of(s - c);
  const double arc = 0.0 - (phi + std::acos(rho / d));
  const double exact = 2.0 * (std::sqrt(d * d - rho * rho) + rho * arc) + 10.0;
  const auto path = shortest_path(kBox, obstacles, s, {0, 20}, rho);
  ASSERT_TRUE(path);
  EXPECT_GE(path->length, exact - 1e-9);
  EXPECT_NEAR(path->length, exact, 1e-3 * exact);
}

TEST(OptimalPath, EnclosedGoalHasNoPath) {
  const std::vector<Obstacle> ring = {{Wall{{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}, {-10, -10}}, 1.0}, {}}};
  EXPECT_FALSE(shortest_path(kBox, ring, {0, -30}, {0, 0}, 0.5));
  EXPECT_FALSE(shortest_path(kBox, ring, {0, 0}, {0, -30}, 0.5));
  // A goal inside a polygon, or closer than the radius to an obstacle, cannot be reached.
  const std::vector<Obstacle> block = {{Polygon{{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}}, {}}};
  EXPECT_FALSE(shortest_path(kBox, block, {0, -30}, {0, 0}, 0.5));
  EXPECT_FALSE(shortest_path(kBox, block, {0, -30}, {0, 5.2}, 0.5));
}

TEST(OptimalPath, AGapPassesOnlyWhenTheBodyFits) {
  // Two discs r 5 at x = +-6: a 2 m gap. A body of radius 0.9 passes straight through, one of
  // 1.1 must go round.
  const auto obstacles = circles({{{-6, 0}, 5.0}, {{6, 0}, 5.0}});
  const auto thin = shortest_path(kBox, obstacles, {0, -30}, {0, 30}, 0.9);
  ASSERT_TRUE(thin);
  EXPECT_DOUBLE_EQ(thin->length, 60.0);
  const auto wide = shortest_path(kBox, obstacles, {0, -30}, {0, 30}, 1.1);
  ASSERT_TRUE(wide);
  EXPECT_GT(wide->length, 62.0);
}

TEST(OptimalPath, TheBoundsAreWalls) {
  // A wall across the map whose inflated end reaches 50.2 > 50 with a body of 0.5: no way
  // round. A body of 0.2 leaves a gap of 0.1 m.
  const std::vector<Obstacle> wall = {{Wall{{{-60, 0}, {49.2, 0}}, 1.0}, {}}};
  EXPECT_FALSE(shortest_path(kBox, wall, {0, -30}, {0, 30}, 0.5));
  EXPECT_TRUE(shortest_path(kBox, wall, {0, -30}, {0, 30}, 0.2));
}

TEST(OptimalPath, MovingObstaclesAreIgnored) {
  const Scenario s = test::thesis("s1-one-moving");
  const auto path = shortest_path(s.bounds, s.obstacles, s.robots[0].start, s.goal_of(0), s.robot.radius);
  ASSERT_TRUE(path);
  EXPECT_DOUBLE_EQ(path->length, distance(s.robots[0].start, s.goal_of(0)));
}

TEST(OptimalPath, OptimalLengthStopsAtTheGoalTolerance) {
  Scenario s = test::thesis("s1-one-moving");
  const double straight = distance(s.robots[0].start, s.goal_of(0));
  EXPECT_NEAR(*optimal_length(s, 0), straight - s.goal_tolerance(), 1e-9);
  const OptimalPath bend{.length = 20.0, .points = {{0, 0}, {10, 0}, {10, 10}}};
  EXPECT_NEAR(length_to_goal_disc(bend, 2.0), 18.0, 1e-12);
  EXPECT_NEAR(length_to_goal_disc(bend, 10.5), 10.0 - std::sqrt(10.5 * 10.5 - 100.0), 1e-12);
  EXPECT_DOUBLE_EQ(length_to_goal_disc(bend, 20.0), 0.0);
}

// --- the independent computation ------------------------------------------------------------

/// Whether the body can slide from p to q: sphere tracing along the segment over the exact
/// clearance field, each step as long as the clearance beyond the body allows.
bool line_of_sight(const World& world, double r, Vec2 p, Vec2 q) {
  const double length = distance(p, q);
  const Vec2 dir = normalized(q - p);
  double s = 0.0;
  while (true) {
    const double free = world.clearance(p + s * dir, r + 20.0, 0.0) - r;
    if (free < -1e-9) return false;
    if (s >= length) return true;
    s = std::min(length, s + std::max(free, 0.01));
  }
}

/// Theta* (Nash et al. 2007) on a grid of step h over the bounds: any-angle paths through free
/// grid nodes, a node's parent replaced by its grandparent whenever the latter is in sight.
double theta_star_length(const Scenario& s, std::size_t robot, double h) {
  std::vector<Obstacle> statics;
  for (const Obstacle& o : s.obstacles) {
    if (!o.is_moving()) statics.push_back(o);
  }
  const World world(s.bounds, statics);
  const double r = s.robot.radius;
  const int nx = static_cast<int>(std::floor((s.bounds.max.x - s.bounds.min.x) / h)) + 1;
  const int ny = static_cast<int>(std::floor((s.bounds.max.y - s.bounds.min.y) / h)) + 1;
  auto at = [&](int id) { return s.bounds.min + Vec2{(id % nx) * h, (id / nx) * h}; };
  auto id_of = [&](Vec2 p) {
    const int i = static_cast<int>(std::lround((p.x - s.bounds.min.x) / h));
    const int j = static_cast<int>(std::lround((p.y - s.bounds.min.y) / h));
    return j * nx + i;
  };
  const int start = id_of(s.robots[robot].start);
  const int goal = id_of(s.goal_of(robot));
  const Vec2 goal_p = at(goal);
  std::vector<double> g(static_cast<std::size_t>(nx * ny), 1e300);
  std::vector<int> parent(g.size(), -1);
  std::vector<signed char> state(g.size(), 0);  // 0 unknown, 1 free, -1 blocked, 2 closed
  auto free_node = [&](int id) {
    if (state[id] == 0) state[id] = world.clearance(at(id), r + 1.0, 0.0) >= r ? 1 : -1;
    return state[id] != -1;
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[start] = 0.0;
  parent[start] = start;
  open.push({distance(at(start), goal_p), start});
  while (!open.empty()) {
    const int u = open.top().second;
    open.pop();
    if (state[u] == 2) continue;
    state[u] = 2;
    if (u == goal) return g[u] + distance(at(goal), s.goal_of(robot)) + distance(at(start), s.robots[robot].start);
    const int ui = u % nx;
    const int uj = u / nx;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int i = ui + di;
        const int j = uj + dj;
        if ((di == 0 && dj == 0) || i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const int w = j * nx + i;
        if (state[w] == 2 || !free_node(w)) continue;
        const int pu = parent[u];
        if (line_of_sight(world, r, at(pu), at(w))) {
          const double d = g[pu] + distance(at(pu), at(w));
          if (d < g[w]) {
            g[w] = d;
            parent[w] = pu;
            open.push({d + distance(at(w), goal_p), w});
          }
        } else if (line_of_sight(world, r, at(u), at(w))) {
          const double d = g[u] + distance(at(u), at(w));
          if (d < g[w]) {
            g[w] = d;
            parent[w] = u;
            open.push({d + distance(at(w), goal_p), w});
          }
        }
      }
    }
  }
  return -1.0;
}

TEST(OptimalPath, AgreesWithThetaStarOnTheThesisScenarios) {
  for (const auto& file : test::thesis_scenarios()) {
    const Scenario s = io::load_scenario(file);
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const auto path = shortest_path(s.bounds, s.obstacles, s.robots[i].start, s.goal_of(i), s.robot.radius);
      ASSERT_TRUE(path) << s.name;
      const double independent = theta_star_length(s, i, 0.25);
      ASSERT_GT(independent, 0.0) << s.name;
      const double diff = (path->length - independent) / independent;
      std::printf("%-16s %-3s visibility graph %9.4f m, Theta* %9.4f m, difference %+.3f%%\n", s.name.c_str(),
                  s.robots[i].name.c_str(), path->length, independent, 100.0 * diff);
      EXPECT_LT(std::abs(diff), 0.02) << s.name << " " << s.robots[i].name;
      // Theta* paths are feasible too, so the visibility graph should not be the longer one.
      EXPECT_LE(path->length, independent * (1.0 + 1e-3)) << s.name << " " << s.robots[i].name;
    }
  }
}

}  // namespace
}  // namespace forage
