#include "engine/geometry/convex.h"

#include <gtest/gtest.h>

namespace hallway {
namespace {

TEST(GeometryConvex, HullOfASquareWithInnerAndRepeatedPointsIsTheSquareCounterClockwise) {
  const std::vector<Vec2> hull = ConvexHull({{1, 1}, {0, 0}, {0.5, 0.5}, {1, 0}, {0, 1}, {0, 0}, {0.5, 0}});
  ASSERT_EQ(hull.size(), 4u);
  const std::vector<Vec2> want{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(hull[i], want[i]) << i;
}

TEST(GeometryConvex, HullOfFewerThanThreeDistinctPointsIsThosePoints) {
  EXPECT_EQ(ConvexHull({{2, 0}, {1, 0}, {2, 0}}).size(), 2u);
  EXPECT_TRUE(ConvexHull({}).empty());
}

TEST(GeometryConvex, InsideIncludesTheBoundary) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(InConvexPolygon({1, 1}, square));
  EXPECT_TRUE(InConvexPolygon({2, 1}, square));
  EXPECT_TRUE(InConvexPolygon({0, 0}, square));
  EXPECT_FALSE(InConvexPolygon({2.001, 1}, square));
  EXPECT_FALSE(InConvexPolygon({1, 1}, {{0, 0}, {2, 0}}));
}

TEST(GeometryConvex, ClipKeepsThePartInsideAndRejectsSegmentsOutside) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const auto through = ClipToConvex({-1, 1}, {3, 1}, square);
  ASSERT_TRUE(through.has_value());
  EXPECT_NEAR(through->first, 0.25, 1e-15);
  EXPECT_NEAR(through->second, 0.75, 1e-15);
  const auto inside = ClipToConvex({0.5, 0.5}, {1.5, 1.5}, square);
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(inside->first, 0.0);
  EXPECT_EQ(inside->second, 1.0);
  EXPECT_FALSE(ClipToConvex({3, 0}, {3, 2}, square).has_value());  // parallel to an edge, outside
  EXPECT_FALSE(ClipToConvex({-1, 3}, {3, 5}, square).has_value());
}

}  // namespace
}  // namespace hallway
