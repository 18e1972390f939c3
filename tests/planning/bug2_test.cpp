// Bug2's geometry on hand-computed cases.

#include "forage/planning/bug2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace forage {
namespace {

TEST(Bug2, MLineDistanceIsTheSegmentDistance) {
  EXPECT_DOUBLE_EQ(m_line_distance({1.0, 5.0}, {0.0, 0.0}, {0.0, 10.0}), 1.0);
  EXPECT_DOUBLE_EQ(m_line_distance({0.0, 13.0}, {0.0, 0.0}, {0.0, 10.0}), 3.0);  // past the goal
}

/// A scan of 8 rays from the origin, ray 0 along +x, with the given free lengths.
RangeScan scan_of(std::vector<double> rho, std::vector<int> hit) {
  return RangeScan{.origin = {0.0, 0.0}, .first_angle = 0.0, .range = 5.0, .inflation = 0.5, .rho = std::move(rho),
                   .hit = std::move(hit)};
}

TEST(Bug2, FollowsWithTheBoundaryOnTheRight) {
  // A wall below the robot (rays 5, 6 and 7, down-left to down-right, blocked at 0.3 m) and
  // heading +x: the first free ray counter-clockwise from the nearest blocked one is ray 0, along
  // the wall, which keeps it on the right.
  const RangeScan s = scan_of({5, 5, 5, 5, 5, 0.3, 0.3, 0.3}, {-1, -1, -1, -1, -1, 0, 0, 0});
  const FollowRay f = follow_ray(s, 0.0, 1.0);
  EXPECT_FALSE(f.lost);
  EXPECT_EQ(f.ray, 0);
}

TEST(Bug2, TurnsLeftAtAConcaveCornerAndRightRoundAConvexOne) {
  // A wall ahead too (ray 0 blocked, and ray 1 within a step): up along it, ray 2.
  const RangeScan corner = scan_of({0.4, 0.8, 5, 5, 5, 0.3, 0.3, 0.3}, {0, 0, -1, -1, -1, 0, 0, 0});
  EXPECT_EQ(follow_ray(corner, 0.0, 1.0).ray, 2);
  // Only the down-left ray still sees the post: round it to the right, ray 6 (down), the
  // first free one counter-clockwise from ray 5.
  const RangeScan post = scan_of({5, 5, 5, 5, 5, 0.3, 5, 5}, {-1, -1, -1, -1, -1, 0, -1, -1});
  EXPECT_EQ(follow_ray(post, 0.0, 1.0).ray, 6);
}

TEST(Bug2, LosesAnObstacleOnTheLeftAndIsWalledInWhenNothingIsFree) {
  const RangeScan left = scan_of({5, 5, 0.3, 5, 5, 5, 5, 5}, {-1, -1, 0, -1, -1, -1, -1, -1});
  EXPECT_TRUE(follow_ray(left, 0.0, 1.0).lost);  // ray 2 is 90 degrees to the left
  const RangeScan walled = scan_of(std::vector<double>(8, 0.2), std::vector<int>(8, 0));
  const FollowRay f = follow_ray(walled, 0.0, 1.0);
  EXPECT_FALSE(f.lost);
  EXPECT_EQ(f.ray, -1);
}

TEST(Bug2, DrivesTheMLineInFreeSpace) {
  Bug2Planner planner({}, {});
  Observation obs;
  obs.pose = {{0.0, 0.0}, 0.0};
  obs.goal = {0.0, 10.0};
  const PlanStep s = planner.step(obs);
  EXPECT_EQ(s.mode, "m-line");
  EXPECT_NEAR(s.target.x, 0.0, 1e-12);
  EXPECT_NEAR(s.target.y, 1.0, 1e-12);
}

}  // namespace
}  // namespace forage
