// The board's communication model, for virtual obstacles and map cells alike: sharing,
// latency and range.

#include "forage/swarm/board.hpp"

#include <gtest/gtest.h>

namespace forage {
namespace {

VirtualObstacle vo(std::uint32_t robot, double t, double x = 0.0) {
  return {.center = {x, 0.0}, .radius = 1.0, .robot = robot, .t = t};
}

const std::vector<Vec2> kNear = {{0.0, 0.0}, {5.0, 0.0}, {50.0, 0.0}};
const std::vector<std::uint8_t> kAllIn = {1, 1, 1};

TEST(Board, SharedWithEveryoneAtOnceByDefault) {
  LocalBoard b({}, 3);
  const VirtualObstacle v = vo(0, 1.0);
  b.publish({&v, 1});
  EXPECT_EQ(b.known_by(0).size(), 1u);  // its creator knows it at once
  b.exchange(1.0, kNear, kAllIn);       // the others by the end of the tick
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(b.known_by(i).size(), 1u) << i;
  EXPECT_EQ(b.all().size(), 1u);
}

TEST(Board, ShareOffKeepsEachRobotsOwn) {
  LocalBoard b({.share = false}, 3);
  const VirtualObstacle v[] = {vo(0, 1.0), vo(2, 1.0, 3.0)};
  b.publish(v);
  b.exchange(1.0, kNear, kAllIn);
  EXPECT_EQ(b.known_by(0).size(), 1u);
  EXPECT_EQ(b.known_by(1).size(), 0u);
  ASSERT_EQ(b.known_by(2).size(), 1u);
  EXPECT_EQ(b.known_by(2)[0].center.x, 3.0);
}

TEST(Board, LatencyDelaysDelivery) {
  LocalBoard b({.latency = 2.0}, 3);
  const VirtualObstacle v = vo(0, 1.0);
  b.publish({&v, 1});
  EXPECT_EQ(b.known_by(0).size(), 1u);  // its creator knows it at once
  b.exchange(1.0, kNear, kAllIn);
  EXPECT_EQ(b.known_by(1).size(), 0u);
  b.exchange(2.95, kNear, kAllIn);
  EXPECT_EQ(b.known_by(1).size(), 0u);
  b.exchange(3.0, kNear, kAllIn);
  EXPECT_EQ(b.known_by(1).size(), 1u);
}

TEST(Board, CommRangeDeliversOnlyWithinRange) {
  LocalBoard b({.comm_range = 10.0}, 3);
  const VirtualObstacle v = vo(0, 1.0);
  b.publish({&v, 1});
  b.exchange(1.0, kNear, kAllIn);
  EXPECT_EQ(b.known_by(1).size(), 1u);  // 5 m away
  EXPECT_EQ(b.known_by(2).size(), 0u);  // 50 m away
  // Robot 2 comes within range later and receives it then.
  const std::vector<Vec2> later = {{0.0, 0.0}, {5.0, 0.0}, {8.0, 0.0}};
  b.exchange(2.0, later, kAllIn);
  EXPECT_EQ(b.known_by(2).size(), 1u);
}

TEST(Board, NoDeliveryFromACreatorThatLeftWithinRangeMode) {
  LocalBoard b({.comm_range = 100.0}, 3);
  const VirtualObstacle v = vo(0, 1.0);
  b.publish({&v, 1});
  const std::vector<std::uint8_t> creator_gone = {0, 1, 1};
  b.exchange(1.0, kNear, creator_gone);
  EXPECT_EQ(b.known_by(1).size(), 0u);
}

MapCell cell(std::uint32_t robot, double t, std::int32_t ix = 0) {
  return {.ix = ix, .iy = 0, .flags = 1, .robot = robot, .t = t};
}

TEST(Board, MapCellsAreSharedLikeVirtualObstacles) {
  LocalBoard all({}, 3);
  const MapCell c = cell(1, 1.0);
  all.publish_map({&c, 1});
  all.exchange(1.0, kNear, kAllIn);
  // Everyone knows everything: one layer for all, no list per robot.
  ASSERT_NE(all.map_layer(), nullptr);
  EXPECT_EQ(all.map_layer()->flags(0, 0), 1);
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_TRUE(all.map_known_by(i).empty()) << i;
  EXPECT_TRUE(all.known_by(0).empty());  // a map cell is not a virtual obstacle

  LocalBoard off({.share = false}, 3);
  off.publish_map({&c, 1});
  off.exchange(1.0, kNear, kAllIn);
  EXPECT_EQ(off.map_known_by(1).size(), 1u);
  EXPECT_TRUE(off.map_known_by(0).empty());
  EXPECT_TRUE(off.map_known_by(2).empty());

  LocalBoard late({.latency = 2.0}, 3);
  late.publish_map({&c, 1});
  late.exchange(2.0, kNear, kAllIn);
  EXPECT_TRUE(late.map_known_by(0).empty());
  late.exchange(3.0, kNear, kAllIn);
  EXPECT_EQ(late.map_known_by(0).size(), 1u);

  LocalBoard near({.comm_range = 10.0}, 3);  // robot 1 at x = 5: robot 0 in range, robot 2 not
  near.publish_map({&c, 1});
  near.exchange(1.0, kNear, kAllIn);
  EXPECT_EQ(near.map_known_by(0).size(), 1u);
  EXPECT_TRUE(near.map_known_by(2).empty());
}

TEST(Board, TheDefaultBoardSharesNoMap) {
  // A board that implements only virtual obstacles (a network bus, say) still works: no map.
  struct VosOnly final : VirtualObstacleBoard {
    std::vector<VirtualObstacle> v;
    void publish(std::span<const VirtualObstacle> items) override { v.insert(v.end(), items.begin(), items.end()); }
    void exchange(double, std::span<const Vec2>, std::span<const std::uint8_t>) override {}
    std::span<const VirtualObstacle> known_by(std::uint32_t) const override { return v; }
    std::span<const VirtualObstacle> all() const override { return v; }
  } b;
  const MapCell c = cell(0, 1.0);
  b.publish_map({&c, 1});
  EXPECT_TRUE(b.map_known_by(0).empty());
}

}  // namespace
}  // namespace forage
