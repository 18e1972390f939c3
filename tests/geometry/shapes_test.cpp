// Hand-computed cases for every shape query. Values are exact in binary or the result of a
// few correctly rounded operations, so the tolerance is 1e-12 m unless stated otherwise.

#include "forage/geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace forage {
namespace {

constexpr double kTol = 1e-12;  // [m]

void expect_near(Vec2 actual, Vec2 expected, double tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
}

void expect_surface(const Shape& s, Vec2 p, Vec2 point, double dist) {
  const SurfacePoint sp = closest_point(s, p);
  expect_near(sp.point, point);
  EXPECT_NEAR(sp.distance, dist, kTol);
  EXPECT_EQ(signed_distance(s, p), sp.distance) << "signed_distance and closest_point disagree";
}

// An L: the unit-wide arms along +x and +y of a 4 x 4 square, concave at (1, 1).
const std::vector<Vec2> kL = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
// A U opening upwards: a 3 x 3 square with the slot [1, 2] x [1, 3] cut out.
const std::vector<Vec2> kU = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};

TEST(WrapAngle, IsTheRemainderFormulaToTheBitWithItsFastPath) {
  // wrap_angle returns angles already in (-pi, pi] untouched; that must be exactly what
  // remainder() gives them, at the edges too, and every other angle goes through remainder().
  constexpr double kPi = 3.14159265358979323846;
  auto reference = [&](double a) {
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
  };
  std::vector<double> angles = {0.0, -0.0, kPi, -kPi, std::nextafter(kPi, 0.0), std::nextafter(-kPi, 0.0),
                                std::nextafter(kPi, 4.0), std::nextafter(-kPi, -4.0), 2.0 * kPi, -2.0 * kPi,
                                3.0 * kPi, -3.0 * kPi, 1e6, -1e6, 1e-300};
  for (int k = -20000; k <= 20000; ++k) angles.push_back(k * 1e-3 * kPi + 1e-7 * k);
  for (const double a : angles) {
    const double got = wrap_angle(a), want = reference(a);
    EXPECT_EQ(std::signbit(got), std::signbit(want)) << a;
    EXPECT_EQ(got, want) << a;
    EXPECT_TRUE(got > -kPi && got <= kPi) << a;
  }
  EXPECT_TRUE(std::isnan(wrap_angle(std::nan(""))));
}

TEST(Segment, InteriorProjection) {
  expect_near(closest_point_on_segment({2, 3}, {0, 0}, {4, 0}), {2, 0});
  EXPECT_NEAR(segment_distance({2, 3}, {0, 0}, {4, 0}), 3.0, kTol);
  // Diagonal: (2, 0) projects to the midpoint of (0,0)-(2,2), sqrt(2) away.
  expect_near(closest_point_on_segment({2, 0}, {0, 0}, {2, 2}), {1, 1});
  EXPECT_NEAR(segment_distance({2, 0}, {0, 0}, {2, 2}), std::sqrt(2.0), kTol);
}

TEST(Segment, ClampsToEndpointsExactly) {
  // Beyond a: the 3-4-5 triangle. The ends come back bit-exact, not as a + 1.0 * (b - a).
  EXPECT_EQ(closest_point_on_segment({-3, 4}, {0, 0}, {4, 0}), (Vec2{0, 0}));
  EXPECT_NEAR(segment_distance({-3, 4}, {0, 0}, {4, 0}), 5.0, kTol);
  EXPECT_EQ(closest_point_on_segment({7, 4}, {0.1, 0.3}, {4, 0}), (Vec2{4, 0}));
  EXPECT_NEAR(segment_distance({7, 4}, {0, 0}, {4, 0}), 5.0, kTol);
}

TEST(Segment, PointOnSegment) {
  expect_near(closest_point_on_segment({1, 0}, {0, 0}, {4, 0}), {1, 0});
  EXPECT_EQ(segment_distance({1, 0}, {0, 0}, {4, 0}), 0.0);
  EXPECT_EQ(segment_distance({4, 0}, {0, 0}, {4, 0}), 0.0);
}

TEST(Segment, DegenerateIsAPoint) {
  EXPECT_EQ(closest_point_on_segment({4, 5}, {1, 1}, {1, 1}), (Vec2{1, 1}));
  EXPECT_NEAR(segment_distance({4, 5}, {1, 1}, {1, 1}), 5.0, kTol);
  EXPECT_EQ(segment_distance({1, 1}, {1, 1}, {1, 1}), 0.0);
}

TEST(InsidePolygon, ConvexBothWindings) {
  const std::vector<Vec2> ccw = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Vec2> cw = {{0, 0}, {0, 2}, {2, 2}, {2, 0}};
  for (const auto& sq : {ccw, cw}) {
    EXPECT_TRUE(inside_polygon(sq, {1, 1}));
    EXPECT_TRUE(inside_polygon(sq, {0.1, 1.9}));
    EXPECT_FALSE(inside_polygon(sq, {3, 1}));
    EXPECT_FALSE(inside_polygon(sq, {-1, 1}));
    EXPECT_FALSE(inside_polygon(sq, {1, 2.5}));
  }
}

TEST(InsidePolygon, Concave) {
  EXPECT_TRUE(inside_polygon(kL, {0.5, 0.5}));  // elbow
  EXPECT_TRUE(inside_polygon(kL, {3, 0.5}));    // +x arm
  EXPECT_TRUE(inside_polygon(kL, {0.5, 3}));    // +y arm
  EXPECT_FALSE(inside_polygon(kL, {3, 3}));     // the cut-away square
  EXPECT_FALSE(inside_polygon(kL, {5, 5}));
  EXPECT_TRUE(inside_polygon(kU, {0.5, 2}));
  EXPECT_TRUE(inside_polygon(kU, {2.5, 2.5}));
  EXPECT_TRUE(inside_polygon(kU, {1.5, 0.5}));  // the base, under the slot
  EXPECT_FALSE(inside_polygon(kU, {1.5, 2}));   // in the slot: the ray crosses two walls
  EXPECT_FALSE(inside_polygon(kU, {1.5, 3.5}));
}

TEST(InsidePolygon, RayThroughVertexCountsOnce) {
  // The +x ray from these points passes exactly through the vertices (1,0) and (-1,0).
  const std::vector<Vec2> diamond = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  EXPECT_TRUE(inside_polygon(diamond, {-0.5, 0}));
  EXPECT_FALSE(inside_polygon(diamond, {-2, 0}));
  EXPECT_FALSE(inside_polygon(diamond, {2, 0}));
}

TEST(Circle, Outside) {
  // d = (3, 4), |d| = 5: the surface point is c + 2 * (0.6, 0.8).
  expect_surface(Circle{{1, 2}, 2}, {4, 6}, {2.2, 3.6}, 3.0);
}

TEST(Circle, InsideOnSurfaceAndCentre) {
  const Shape c = Circle{{1, 2}, 2};
  expect_surface(c, {1, 3}, {1, 4}, -1.0);
  expect_surface(c, {3, 2}, {3, 2}, 0.0);
  expect_surface(c, {1, 2}, {3, 2}, -2.0);  // at the centre: the +x point
}

TEST(Wall, SideOfEachSegment) {
  // Centre line (0,0) -> (4,0) -> (4,4), thickness 1 (half 0.5).
  const Shape w = Wall{{{0, 0}, {4, 0}, {4, 4}}, 1.0};
  // Below the first segment.
  expect_surface(w, {2, -2}, {2, -0.5}, 1.5);
  // (2, 3) is 3 from the first segment but 2 from the second: (4, 3) - 0.5 * x.
  expect_surface(w, {2, 3}, {3.5, 3}, 1.5);
  // Inside the thickness.
  expect_surface(w, {2, 0.25}, {2, 0.5}, -0.25);
}

TEST(Wall, RoundCapsAndOuterCorner) {
  const Shape w = Wall{{{0, 0}, {4, 0}, {4, 4}}, 1.0};
  // Cap at (0,0): p - a = (-3, 4), 5 away, so 4.5 from the surface at a + 0.5 * (-0.6, 0.8).
  expect_surface(w, {-3, 4}, {-0.3, 0.4}, 4.5);
  // Cap at the far end (4,4): p - b = (3, 4).
  expect_surface(w, {7, 8}, {4.3, 4.4}, 4.5);
  // Outer corner (4,0) is round too: p - corner = (3, -4).
  expect_surface(w, {7, -4}, {4.3, -0.4}, 4.5);
}

TEST(Wall, OnCentreLineUsesLeftNormal) {
  const Shape w = Wall{{{0, 0}, {4, 0}, {4, 4}}, 1.0};
  // First segment runs +x: its left normal is +y.
  expect_surface(w, {2, 0}, {2, 0.5}, -0.5);
  // Second segment runs +y: its left normal is -x.
  expect_surface(w, {4, 2}, {3.5, 2}, -0.5);
  // The joint belongs to the first segment (first wins ties).
  expect_surface(w, {4, 0}, {4, 0.5}, -0.5);
}

TEST(Wall, ThicknessScalesTheOffset) {
  expect_surface(Wall{{{0, 0}, {4, 0}}, 3.0}, {2, 3}, {2, 1.5}, 1.5);
  expect_surface(Wall{{{0, 0}, {4, 0}}, 0.2}, {2, 3}, {2, 0.1}, 2.9);
  expect_surface(Wall{{{0, 0}, {4, 0}}, 6.0}, {2, 1}, {2, 3}, -2.0);
}

TEST(Polygon, ConvexSquare) {
  for (const auto& pts : {std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}},
                          std::vector<Vec2>{{0, 0}, {0, 2}, {2, 2}, {2, 0}}}) {
    const Shape sq = Polygon{pts};
    expect_surface(sq, {3, 1}, {2, 1}, 1.0);
    expect_surface(sq, {3, 3}, {2, 2}, std::sqrt(2.0));
    expect_surface(sq, {0.5, 1}, {0, 1}, -0.5);
    expect_surface(sq, {1, 1.75}, {1, 2}, -0.25);
  }
}

TEST(Polygon, OnEdgeAndVertexIsZero) {
  const Shape sq = Polygon{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  expect_surface(sq, {1, 0}, {1, 0}, 0.0);
  expect_surface(sq, {2, 2}, {2, 2}, 0.0);
  // Whatever the even-odd test says on the boundary, the distance is +0.
  EXPECT_FALSE(std::signbit(signed_distance(sq, {0, 1})));
}

TEST(Polygon, ConcaveL) {
  const Shape l = Polygon{kL};
  expect_surface(l, {2, 3}, {1, 3}, 1.0);        // in the notch, nearer the vertical arm
  expect_surface(l, {1.5, 2.5}, {1, 2.5}, 0.5);  // the notch again
  expect_surface(l, {3, 0.25}, {3, 0}, -0.25);   // inside the +x arm
  expect_surface(l, {0.25, 0.5}, {0, 0.5}, -0.25);
  expect_surface(l, {1, 1}, {1, 1}, 0.0);        // the reflex vertex
  expect_surface(l, {6, 4}, {4, 1}, std::sqrt(13.0));
}

TEST(Polygon, ConcaveU) {
  const Shape u = Polygon{kU};
  expect_surface(u, {1.25, 2}, {1, 2}, 0.25);     // in the slot
  expect_surface(u, {1.5, 1.25}, {1.5, 1}, 0.25);  // at the bottom of the slot
  expect_surface(u, {0.25, 2}, {0, 2}, -0.25);    // in the left prong
  expect_surface(u, {2.75, 2}, {3, 2}, -0.25);    // in the right prong
}

TEST(BoundingBox, EachShape) {
  const Aabb c = bounding_box(Circle{{1, 2}, 2});
  expect_near(c.min, {-1, 0});
  expect_near(c.max, {3, 4});
  // The wall box includes the half thickness on every side.
  const Aabb w = bounding_box(Wall{{{0, 0}, {4, 0}, {4, 4}}, 1.0});
  expect_near(w.min, {-0.5, -0.5});
  expect_near(w.max, {4.5, 4.5});
  const Aabb l = bounding_box(Polygon{kL});
  expect_near(l.min, {0, 0});
  expect_near(l.max, {4, 4});
  const Aabb tri = bounding_box(Polygon{{{-1, 3}, {2, -5}, {0.5, 7}}});
  expect_near(tri.min, {-1, -5});
  expect_near(tri.max, {2, 7});
}

TEST(AabbHelpers, OverlapsContainsInflated) {
  const Aabb a{{0, 0}, {1, 1}};
  EXPECT_TRUE(overlaps(a, {{1, 1}, {2, 2}}));  // touching corners count
  EXPECT_FALSE(overlaps(a, {{1.5, 0}, {2, 1}}));
  EXPECT_TRUE(contains(a, {1, 0.5}));
  EXPECT_FALSE(contains(a, {1.01, 0.5}));
  const Aabb b = inflated(a, 0.5);
  expect_near(b.min, {-0.5, -0.5});
  expect_near(b.max, {1.5, 1.5});
}

TEST(Translated, MovesEveryPoint) {
  const Vec2 o{3, -2};
  const Circle c = std::get<Circle>(translated(Circle{{1, 2}, 2}, o));
  EXPECT_EQ(c.center, (Vec2{4, 0}));
  EXPECT_EQ(c.radius, 2.0);
  const Wall w = std::get<Wall>(translated(Wall{{{0, 0}, {4, 0}}, 0.7}, o));
  ASSERT_EQ(w.points.size(), 2u);
  EXPECT_EQ(w.points[0], (Vec2{3, -2}));
  EXPECT_EQ(w.points[1], (Vec2{7, -2}));
  EXPECT_EQ(w.thickness, 0.7);
  const Polygon p = std::get<Polygon>(translated(Polygon{kL}, o));
  ASSERT_EQ(p.points.size(), kL.size());
  for (std::size_t i = 0; i < kL.size(); ++i) EXPECT_EQ(p.points[i], kL[i] + o);
}

TEST(Translated, QueriesMoveWithTheShape) {
  const Vec2 o{0.5, 10};
  const Vec2 p{2, 3};
  for (const Shape& s : {Shape{Circle{{1, 2}, 2}}, Shape{Wall{{{0, 0}, {4, 0}, {4, 4}}, 1.0}},
                         Shape{Polygon{kU}}}) {
    const SurfacePoint a = closest_point(s, p);
    const SurfacePoint b = closest_point(translated(s, o), p + o);
    expect_near(b.point, a.point + o);
    EXPECT_NEAR(b.distance, a.distance, kTol);
  }
}

}  // namespace
}  // namespace forage
