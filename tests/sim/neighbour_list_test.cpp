// Issue 14.1: a robot's neighbour list of static obstacles is sound. Sensing from it gives the
// hits a full query gives, and both give every obstacle that brute force finds within range,
// along random walks through worlds of every shape, with moving obstacles, whatever the skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <string>

#include "forage/sim/robot_step.hpp"

namespace forage {
namespace {

/// A world of n random obstacles of every kind in [0, side]^2, a few of them moving.
World mixed_world(std::uint64_t seed, std::size_t n, double side) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> at(0.0, side);
  std::uniform_real_distribution<double> size(0.2, 3.0);
  std::vector<Obstacle> obstacles;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 c{at(rng), at(rng)};
    const double s = size(rng);
    Obstacle o;
    switch (k % 4) {
      case 0: o.shape = Circle{c, s}; break;
      case 1: o.shape = Wall{.points = {c, c + Vec2{3.0 * s, s}}, .thickness = 0.3}; break;
      case 2: o.shape = Polygon{{c, c + Vec2{s, 0.0}, c + Vec2{0.5 * s, s}}}; break;
      default: o.shape = Wall{.points = {c, c + Vec2{0.0, 20.0 * s}}, .thickness = 0.5}; break;  // long: many cells
    }
    if (k % 17 == 0) o.velocity = {0.3, -0.2};
    obstacles.push_back(std::move(o));
  }
  return World({{0.0, 0.0}, {side, side}}, std::move(obstacles));
}

/// Every obstacle within range of p at t, by testing each one.
std::vector<std::uint32_t> brute_force(const World& world, Vec2 p, double range, double t) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < world.obstacles().size(); ++i) {
    if (world.closest_point(i, p, t).distance <= range) out.push_back(i);
  }
  return out;
}

TEST(NeighbourList, SensesWhatAFullQueryAndBruteForceSenseAlongRandomWalks) {
  const double range = 6.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const World world = mixed_world(seed, 400, 120.0);
    for (const double skin : {0.0, 0.05, 0.6, 3.0}) {
      NeighbourList list(skin);
      std::mt19937_64 rng(seed * 31 + 7);
      std::uniform_real_distribution<double> turn(-0.6, 0.6);
      std::uniform_real_distribution<double> stride(0.0, 0.4);  // up to whole skins in one step
      Vec2 p{60.0, 60.0};
      double heading = 0.0;
      std::vector<ObstacleHit> listed, full;
      for (int step = 0; step < 600; ++step) {
        heading += turn(rng);
        p = p + from_angle(heading) * stride(rng);
        p = {std::clamp(p.x, 1.0, 119.0), std::clamp(p.y, 1.0, 119.0)};
        const double t = 0.05 * step;
        world.query_among(p, range, t, list.around(world, p, range), listed);
        world.query(p, range, t, full);
        ASSERT_EQ(listed.size(), full.size()) << "seed " << seed << " skin " << skin << " step " << step;
        std::vector<std::uint32_t> ids;
        for (std::size_t k = 0; k < listed.size(); ++k) {
          ASSERT_EQ(listed[k].index, full[k].index);
          ASSERT_EQ(listed[k].surface.distance, full[k].surface.distance);
          ASSERT_EQ(listed[k].surface.point, full[k].surface.point);
          ids.push_back(listed[k].index);
        }
        ASSERT_EQ(ids, brute_force(world, p, range, t)) << "seed " << seed << " skin " << skin << " step " << step;
      }
      if (skin >= 0.6) {
        EXPECT_LT(list.rebuilds(), 400u) << "skin " << skin << ": the list is taken again too often";
      }
    }
  }
}

TEST(NeighbourList, GivesTheWorldsClearanceWhereverItCoversTheBody) {
  // advance() tests the body at each arc point against the list when covering() says it holds
  // everything within reach there: the clearance must then be the world's, to the bit, and the
  // list must say so for points near where it was taken, and not far from it.
  const double range = 6.0, r = 0.5;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const World world = mixed_world(seed, 400, 120.0);
    NeighbourList list(1.0);
    EXPECT_FALSE(list.covering({60.0, 60.0}, r)) << "no list taken yet";
    std::mt19937_64 rng(seed * 13 + 1);
    std::uniform_real_distribution<double> offset(-8.0, 8.0);
    Vec2 p{60.0, 60.0};
    int covered = 0, uncovered = 0;
    for (int step = 0; step < 400; ++step) {
      p = {std::clamp(p.x + 0.3 * offset(rng), 1.0, 119.0), std::clamp(p.y + 0.3 * offset(rng), 1.0, 119.0)};
      const double t = 0.05 * step;
      list.around(world, p, range);
      const Vec2 q = p + Vec2{offset(rng), offset(rng)};
      const auto statics = list.covering(q, r);
      if (!statics) {
        ++uncovered;
        continue;
      }
      ++covered;
      ASSERT_EQ(world.clearance_among(q, r, t, *statics), world.clearance(q, r, t)) << "seed " << seed << " step " << step;
      if (const auto wide = list.covering(q, 3.0)) {
        ASSERT_EQ(world.clearance_among(q, 3.0, t, *wide), world.clearance(q, 3.0, t)) << "a range of 3 m";
      }
    }
    EXPECT_GT(covered, 100);
    EXPECT_GT(uncovered, 20);
  }
}

TEST(VirtualObstacleList, GivesTheBoardsAnswerAsVirtualObstaclesArePublishedAndDelivered) {
  // Robots walk while virtual obstacles are published round them, on a board where everyone
  // knows everything at once and on one with a communication range and a latency: each tick
  // the list's answer must be the board's query, element for element and in its order.
  const double range = 6.0;
  for (const bool local : {false, true}) {
    SwarmParams swarm;
    if (local) {
      swarm.comm_range = 20.0;
      swarm.latency = 0.3;
    }
    constexpr std::uint32_t kRobots = 4;
    LocalBoard board(swarm, kRobots);
    std::vector<VirtualObstacleList> lists(kRobots, VirtualObstacleList(1.5));
    std::vector<Vec2> at(kRobots, Vec2{50.0, 50.0});
    std::mt19937_64 rng(local ? 5 : 3);
    std::uniform_real_distribution<double> step(-0.4, 0.4), spot(-12.0, 12.0), unit(0.0, 1.0);
    std::vector<VirtualObstacle> got, want;
    std::size_t answered = 0;
    for (int tick = 0; tick < 800; ++tick) {
      const double t = 0.05 * tick;
      for (std::uint32_t i = 0; i < kRobots; ++i) {
        at[i] = at[i] + Vec2{step(rng), step(rng)} * (1.0 + i);
        lists[i].around(board, i, at[i], range, got);
        board.query(i, at[i], range, want);
        ASSERT_EQ(got.size(), want.size()) << "robot " << i << " tick " << tick;
        for (std::size_t k = 0; k < got.size(); ++k) {
          ASSERT_EQ(got[k].center, want[k].center);
          ASSERT_EQ(got[k].robot, want[k].robot);
          ASSERT_EQ(got[k].t, want[k].t);
        }
        answered += got.size();
      }
      if (unit(rng) < 0.2) {
        const std::uint32_t by = static_cast<std::uint32_t>(unit(rng) * kRobots) % kRobots;
        const VirtualObstacle v{.center = at[by] + Vec2{spot(rng), spot(rng)}, .radius = 0.5 + 2.0 * unit(rng), .robot = by, .t = t};
        board.publish({&v, 1});
      }
      const std::vector<std::uint8_t> in_world(kRobots, 1);
      board.exchange(t, at, in_world);
    }
    EXPECT_GT(answered, 500u);
    for (const VirtualObstacleList& l : lists) EXPECT_LT(l.rebuilds(), 700u) << "the list is taken again too often";
  }
}

/// The robots other than i within range of p: brute force over every body in the world.
std::vector<std::uint32_t> robots_in_range(const RobotBodies& bodies, std::uint32_t i, Vec2 p, double range) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t j = 0; j < bodies.discs.size(); ++j) {
    if (j != i && bodies.in_world[j] && closest_point(bodies.discs[j], p).distance <= range) out.push_back(j);
  }
  return out;
}

TEST(RobotNeighbourList, SensesTheRobotsBruteForceFindsAsAllMoveLeaveJoinAndJump) {
  Scenario s;
  s.bounds = {{0.0, 0.0}, {80.0, 80.0}};
  s.robot.radius = 0.3;
  s.sensor.range = 5.0;
  const std::size_t n = 300;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> at(0.0, 80.0), step(-0.15, 0.15), chance(0.0, 1.0);
    RobotBodies bodies(n);
    std::vector<Vec2> pos(n);
    for (Vec2& q : pos) q = {at(rng), at(rng)};
    std::vector<RobotNeighbourList> lists(n, RobotNeighbourList(neighbour_skin(s)));
    std::uint64_t rebuilds = 0;
    for (int tick = 0; tick < 200; ++tick) {
      for (std::size_t j = 0; j < n; ++j) {
        pos[j] = pos[j] + Vec2{step(rng), step(rng)};
        if (chance(rng) < 0.001) pos[j] = {at(rng), at(rng)};  // a jump, as a late network sample makes
        if (chance(rng) < 0.002) bodies.in_world[j] = bodies.in_world[j] ? 0 : 1;  // leaves, or comes back
        bodies.discs[j] = Circle{pos[j], s.robot.radius};
      }
      bodies.rebuild(s);
      for (std::uint32_t i = 0; i < n; i += 7) {
        std::vector<std::uint32_t> sensed;
        for (const std::uint32_t j : lists[i].around(bodies, pos[i], s.sensor.range)) {
          if (j != i && bodies.in_world[j] && closest_point(bodies.discs[j], pos[i]).distance <= s.sensor.range) {
            sensed.push_back(j);
          }
        }
        ASSERT_EQ(sensed, robots_in_range(bodies, i, pos[i], s.sensor.range)) << "seed " << seed << " tick " << tick;
      }
    }
    for (std::uint32_t i = 0; i < n; i += 7) rebuilds += lists[i].rebuilds();
    EXPECT_LT(rebuilds, 43u * 200u) << "every list was taken again every tick";
  }
}

// Simulation keeps robots by slot, in the order of their starts along a Hilbert curve, not in
// robot order (RobotBodies::robots). What a robot senses, omni or by lidar, must not depend on
// that: the same robots, named by robot index, in the same order, as every tick of a random
// walk reuses or takes again each neighbour list.
TEST(RobotBodies, SlotsChangeNothingARobotSenses) {
  const World world = mixed_world(5, 150, 60.0);
  const std::array<Shape, 4> boundary = boundary_slabs(world.bounds());
  const std::size_t n = 200;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> at(0.0, 60.0), step(-0.2, 0.2), chance(0.0, 1.0);
  std::vector<Vec2> pos(n), vel(n);
  for (std::size_t j = 0; j < n; ++j) {
    // Half the robots in pairs at one point, so that the lidar meets ties between robots.
    pos[j] = j % 2 == 1 && j < n / 2 ? pos[j - 1] : Vec2{at(rng), at(rng)};
    vel[j] = {step(rng), step(rng)};
  }
  Scenario s;
  s.bounds = world.bounds();
  s.robot.radius = 0.3;
  s.sensor.range = 6.0;
  s.sensor.rays = 180;
  s.goal = Vec2{30.0, 30.0};
  for (std::size_t j = 0; j < n; ++j) s.robots.push_back({.name = "r" + std::to_string(j), .start = pos[j]});
  Scenario lidar = s;
  lidar.sensor.model = SensorModel::Lidar;
  RobotBodies by_robot(n), by_slot(n);
  by_slot.robots.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) by_slot.robots[k] = k;
  std::shuffle(by_slot.robots.begin(), by_slot.robots.end(), rng);
  std::vector<std::uint32_t> slot_of(n);
  for (std::uint32_t k = 0; k < n; ++k) slot_of[by_slot.robots[k]] = k;
  auto agents = [&](const Scenario& sc) {
    std::vector<RobotAgent> out;
    for (std::size_t j = 0; j < n; ++j) out.push_back(make_robot_agent(sc, j, false));
    return out;
  };
  std::vector<RobotAgent> a = agents(s), b = agents(s);
  std::vector<RobotAgent> la = agents(lidar), lb = agents(lidar);
  auto same = [](const std::vector<SensedObstacle>& u, const std::vector<SensedObstacle>& v) {
    if (u.size() != v.size()) return false;
    for (std::size_t k = 0; k < u.size(); ++k) {
      if (u[k].kind != v[k].kind || u[k].id != v[k].id || !(u[k].surface.point == v[k].surface.point) ||
          u[k].surface.distance != v[k].surface.distance || !(u[k].velocity == v[k].velocity)) {
        return false;
      }
    }
    return true;
  };
  std::size_t robots_sensed = 0;
  for (int tick = 0; tick < 60; ++tick) {
    for (std::uint32_t j = 0; j < n; ++j) {
      // Short steps and few robots leaving or joining, so that most lists are used again.
      if (tick > 0) pos[j] = pos[j] + Vec2{0.1 * step(rng), 0.1 * step(rng)};
      const std::uint8_t in = chance(rng) < 0.003 ? !by_robot.in_world[j] : by_robot.in_world[j];
      by_robot.discs[j] = by_slot.discs[slot_of[j]] = Circle{pos[j], s.robot.radius};
      by_robot.velocities[j] = by_slot.velocities[slot_of[j]] = vel[j];
      by_robot.in_world[j] = by_slot.in_world[slot_of[j]] = in;
    }
    by_robot.rebuild(s);
    by_slot.rebuild(s);
    for (std::uint32_t i = 0; i < n; i += 3) {
      std::vector<SensedObstacle> u, v;
      const std::uint32_t k = slot_of[i];
      sense(world, boundary, by_robot, i, pos[i], s.sensor.range, 0.0, a[i].neighbours, a[i].robot_neighbours, u);
      sense(world, boundary, by_slot, k, pos[i], s.sensor.range, 0.0, b[i].neighbours, b[i].robot_neighbours, v);
      ASSERT_TRUE(same(u, v)) << "omni, robot " << i << " tick " << tick;
      for (const SensedObstacle& o : u) robots_sensed += o.kind == SensedKind::Robot ? 1 : 0;
      la[i].state.pose = lb[i].state.pose = {pos[i], 0.1 * tick};
      scan(la[i], i, lidar, world, by_robot, 0.0, u);
      scan(lb[i], k, lidar, world, by_slot, 0.0, v);
      ASSERT_TRUE(same(u, v)) << "lidar, robot " << i << " tick " << tick;
    }
  }
  EXPECT_GT(robots_sensed, 1000u) << "too few robots sensed to tell";
  EXPECT_LT(b[0].robot_neighbours.rebuilds(), 30u) << "the lists were taken again every tick: their reuse is untested";
}

TEST(NeighbourList, IsTakenAgainWhenTheRangeChanges) {
  const World world = mixed_world(3, 200, 60.0);
  NeighbourList list(1.0);
  const Vec2 p{30.0, 30.0};
  const auto near = std::vector<std::uint32_t>(list.around(world, p, 2.0).begin(), list.around(world, p, 2.0).end());
  EXPECT_EQ(list.rebuilds(), 1u);
  const auto far = list.around(world, p, 10.0);
  EXPECT_EQ(list.rebuilds(), 2u);
  EXPECT_GT(far.size(), near.size());
}

TEST(NeighbourList, TheSkinFollowsTheSensorAndTheBody) {
  Scenario s;
  s.sensor.range = 15.0;
  s.robot.radius = 0.25;
  EXPECT_DOUBLE_EQ(neighbour_skin(s), 1.5);
  s.sensor.range = 1.0;
  EXPECT_DOUBLE_EQ(neighbour_skin(s), 0.5);
}

}  // namespace
}  // namespace forage
