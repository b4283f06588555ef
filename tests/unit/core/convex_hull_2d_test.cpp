// The plane convex hull: a square's corners out of a grid of points, counter-clockwise, without
// the collinear points on its edges; degenerate sets; the inside test on, in and off the border.
#include <gtest/gtest.h>

#include "core/convex_hull_2d.h"

using pneuma::convex_hull_2d;
using pneuma::inside_convex_polygon;

TEST(ConvexHull2d, AGridsHullIsItsFourCornersCounterClockwise) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) pts.emplace_back(i, j);
  pts.emplace_back(2, 2);  // a duplicate
  const auto h = convex_hull_2d(pts);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(h[1], Eigen::Vector2d(4, 0));
  EXPECT_EQ(h[2], Eigen::Vector2d(4, 4));
  EXPECT_EQ(h[3], Eigen::Vector2d(0, 4));
  double area = 0;
  for (std::size_t i = 0; i < h.size(); ++i) area += h[i].x() * h[(i + 1) % h.size()].y() - h[(i + 1) % h.size()].x() * h[i].y();
  EXPECT_DOUBLE_EQ(area / 2, 16) << "counter-clockwise: a positive area";
}

TEST(ConvexHull2d, PointsOnALineOrTooFewHaveNoPolygon) {
  EXPECT_LT(convex_hull_2d({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).size(), 3u);
  EXPECT_LT(convex_hull_2d({{0, 0}, {1, 0}}).size(), 3u);
  EXPECT_FALSE(inside_convex_polygon(convex_hull_2d({{0, 0}, {1, 1}, {2, 2}}), {1, 1}));
}

TEST(ConvexHull2d, InsideHoldsWithinAndOnTheBorderOnly) {
  const auto h = convex_hull_2d({{0, 0}, {6, 0}, {3, 5}, {3, 1}});
  ASSERT_EQ(h.size(), 3u);
  EXPECT_TRUE(inside_convex_polygon(h, {3, 1}));
  EXPECT_TRUE(inside_convex_polygon(h, {3, 0})) << "on an edge";
  EXPECT_TRUE(inside_convex_polygon(h, {6, 0})) << "a corner";
  EXPECT_FALSE(inside_convex_polygon(h, {3, -0.01}));
  EXPECT_FALSE(inside_convex_polygon(h, {5, 3}));
  EXPECT_FALSE(inside_convex_polygon(h, {-1, 0}));
}
