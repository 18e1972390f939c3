// Issue 11.2: a board query costs at most the board's cells whatever the range, and no range
// or position overflows a cell index.
#include <gtest/gtest.h>

#include <vector>

#include "forage/swarm/board.hpp"

namespace forage {
namespace {

TEST(BoardRange, HugeRangesFindEveryObstacleWithoutWalkingTheBox) {
  LocalBoard b({}, 2);
  const std::vector<VirtualObstacle> vos = {{.center = {-6e5, -6e5}, .radius = 1.0, .robot = 0, .t = 1.0},
                                            {.center = {6e5, 6e5}, .radius = 2.0, .robot = 1, .t = 1.0},
                                            {.center = {3.0, -4.0}, .radius = 1.0, .robot = 0, .t = 2.0}};
  b.publish(vos);
  std::vector<VirtualObstacle> out;
  // 1e6: (2e6 / 16 m)^2 cells in the box, which the query once walked every tick.
  for (double range : {1e6, 1e15, 1e300}) {
    b.query(0, {0.0, 0.0}, range, out);
    ASSERT_EQ(out.size(), 3u) << range;
    EXPECT_EQ(out[0].center.x, -6e5);  // publication order
    EXPECT_EQ(out[2].center.x, 3.0);
  }
  b.query(0, {1e300, -1e300}, 10.0, out);
  EXPECT_TRUE(out.empty());
  b.query(0, {0.0, 0.0}, 5.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].center.y, -4.0);
}

TEST(BoardRange, EmptyBoardAnswersNothing) {
  LocalBoard b({}, 1);
  std::vector<VirtualObstacle> out = {VirtualObstacle{}};
  b.query(0, {0.0, 0.0}, 1e6, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace forage
