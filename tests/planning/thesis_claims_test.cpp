// The thesis's claims, reproduced as rates over 20 seeds with stated thresholds (issue 3's
// acceptance): bfo reaches the goal past discs and is caught by two close discs and by L and U
// walls; swbfo always reaches the goal, without collision, leaving virtual obstacles where it
// was trapped; and sharing virtual obstacles pays on swarm-sharing. The claims about virtual
// obstacles are the thesis's method's (swbfo with memory 0); swbfo's default, with memory, must
// reach the goal as well, and sharing must pay for it too.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "forage/metrics/metrics.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

constexpr std::uint64_t kSeeds = 20;

struct Rates {
  int runs = 0;
  std::map<RobotStatus, int> outcomes;
  int min_virtual_obstacles = 1 << 30;
  double rate(RobotStatus s) const { return runs ? double(outcomes.count(s) ? outcomes.at(s) : 0) / runs : 0.0; }
};

/// swbfo as the thesis has it: no memory map.
Scenario thesis_method(Scenario s) {
  s.planner.params.emplace_back("memory", 0.0);
  return s;
}

/// The lidar of issue 13's claims: 270 degrees, 720 rays, 1 cm of range noise. Its runs cost
/// about ten times an omni run's, so they take fewer seeds.
SensorParams claims_lidar(const SensorParams& omni) {
  SensorParams s = omni;
  s.model = SensorModel::Lidar;
  s.fov = 4.71;
  s.rays = 720;
  s.noise = 0.01;
  return s;
}
constexpr std::uint64_t kLidarSeeds = 5;

Rates run_seeds(const std::string& scenario, const std::string& planner, bool memory = true, bool lidar = false) {
  Rates r;
  for (std::uint64_t seed = 1; seed <= (lidar ? kLidarSeeds : kSeeds); ++seed) {
    Scenario s = test::with_planner(test::thesis(scenario), planner, seed);
    if (!memory) s = thesis_method(s);
    if (lidar) s.sensor = claims_lidar(s.sensor);
    Simulation sim(s);
    const Trace& trace = sim.run();
    for (const Violation& v : check_physical_validity(s, sim.world(), trace)) {
      ADD_FAILURE() << scenario << " " << planner << " seed " << seed << " " << v.robot << " t=" << v.t << ": " << v.what;
    }
    for (const RobotTrace& rt : trace.robots) {
      ++r.runs;
      ++r.outcomes[rt.status];
      r.min_virtual_obstacles = std::min(r.min_virtual_obstacles, static_cast<int>(rt.virtual_obstacles));
    }
  }
  return r;
}

TEST(ThesisClaims, BfoPassesDiscs) {
  for (const char* s : {"s1-one-static", "s1-one-moving", "s1-three", "s1-on-line"}) {
    EXPECT_GE(run_seeds(s, "bfo").rate(RobotStatus::Reached), 0.95) << s;
  }
}

TEST(ThesisClaims, BfoIsCaughtByCloseDiscsAndWalls) {
  for (const char* s : {"s2-two-circles", "s2-l-shape", "s2-u-shape"}) {
    EXPECT_GE(run_seeds(s, "bfo").rate(RobotStatus::Stuck), 0.90) << s;
  }
}

TEST(ThesisClaims, SwbfoAlwaysReachesTheGoal) {
  for (const bool memory : {false, true}) {
    for (const auto& file : test::thesis_scenarios()) {
      const std::string s = file.stem().string();
      const Rates r = run_seeds(s, "swbfo", memory);
      EXPECT_EQ(r.rate(RobotStatus::Reached), 1.0) << s << " memory " << memory;
      EXPECT_EQ(r.rate(RobotStatus::Collided), 0.0) << s << " memory " << memory;
    }
  }
}

TEST(ThesisClaims, SwbfoLeavesVirtualObstaclesInLAndUTraps) {
  for (const char* s : {"s2-l-shape", "s2-u-shape"}) EXPECT_GE(run_seeds(s, "swbfo", false).min_virtual_obstacles, 1) << s;
}

// The same claims under the lidar. Departure: bfo's Gaussian costs are unchanged, one per
// scan point, so three discs in a row (s1-three) sum to a trap for it under the lidar: that claim
// holds on the single discs only.
TEST(ThesisClaimsLidar, BfoPassesADisc) {
  for (const char* s : {"s1-one-static", "s1-one-moving", "s1-on-line"}) {
    EXPECT_GE(run_seeds(s, "bfo", true, true).rate(RobotStatus::Reached), 0.8) << s;
  }
}

TEST(ThesisClaimsLidar, BfoIsCaughtByCloseDiscsAndWalls) {
  for (const char* s : {"s2-two-circles", "s2-l-shape", "s2-u-shape"}) {
    EXPECT_GE(run_seeds(s, "bfo", true, true).rate(RobotStatus::Stuck), 0.8) << s;
  }
}

TEST(ThesisClaimsLidar, SwbfoAlwaysReachesTheGoal) {
  for (const auto& file : test::thesis_scenarios()) {
    const std::string s = file.stem().string();
    const Rates r = run_seeds(s, "swbfo", true, true);
    EXPECT_EQ(r.rate(RobotStatus::Reached), 1.0) << s;
    EXPECT_EQ(r.rate(RobotStatus::Collided), 0.0) << s;
  }
}

/// Virtual obstacles placed by robots that were not the first into their trap (a trap is
/// identified by the true obstacle nearest to the virtual obstacle), and the mean time to goal.
struct SwarmTotals {
  int later_virtual_obstacles = 0;
  double time_sum = 0.0;
  int reached = 0;
};

SwarmTotals swarm_run(bool share, bool memory) {
  SwarmTotals t;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    Scenario s = test::with_planner(test::thesis("swarm-sharing"), "swbfo", seed);
    if (!memory) s = thesis_method(s);
    s.swarm.share = share;
    Simulation sim(s);
    const Trace& trace = sim.run();
    std::map<std::size_t, std::uint32_t> first_robot;  // trap (obstacle index) -> first robot
    for (const VirtualObstacle& v : trace.virtual_obstacles) {
      std::size_t trap = 0;
      for (std::size_t k = 1; k < s.obstacles.size(); ++k) {
        if (sim.world().signed_distance(static_cast<std::uint32_t>(k), v.center, v.t) <
            sim.world().signed_distance(static_cast<std::uint32_t>(trap), v.center, v.t)) {
          trap = k;
        }
      }
      const auto [it, first] = first_robot.emplace(trap, v.robot);
      if (!first && it->second != v.robot) ++t.later_virtual_obstacles;
    }
    for (const RobotTrace& r : trace.robots) {
      if (r.status == RobotStatus::Reached) {
        t.time_sum += r.end_time;
        ++t.reached;
      }
    }
  }
  return t;
}

TEST(ThesisClaims, SharingPaysOnSwarmSharing) {
  for (const bool memory : {false, true}) {
    const SwarmTotals on = swarm_run(true, memory);
    const SwarmTotals off = swarm_run(false, memory);
    ASSERT_GT(off.later_virtual_obstacles, 0) << "memory " << memory;
    // At least 30% fewer local minima (each ends in a virtual obstacle) for the robots that were
    // not first into a trap.
    EXPECT_LE(on.later_virtual_obstacles, 0.7 * off.later_virtual_obstacles)
        << "memory " << memory << ": on " << on.later_virtual_obstacles << " off " << off.later_virtual_obstacles;
    EXPECT_LT(on.time_sum / on.reached, off.time_sum / off.reached) << "memory " << memory;
    std::printf("memory %d: later virtual obstacles %d on, %d off; mean time to goal %.1f s on, %.1f s off\n", memory,
                on.later_virtual_obstacles, off.later_virtual_obstacles, on.time_sum / on.reached,
                off.time_sum / off.reached);
  }
}

}  // namespace
}  // namespace forage
