// Line2: (alpha, d) normalisation across the wrap at +-pi/2, total-least-
// squares fits, intersections and segment helpers, on analytic answers.
#include "engine/geometry/line2.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace hallway {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GeometryLine2, FromNormalFoldsIntoCanonicalRange) {
  // Normal pointing -x at offset 3 is the line x = -3: alpha 0, d -3.
  const Line2 a = Line2::FromNormal(kPi, 3.0);
  EXPECT_NEAR(a.alpha, 0.0, 1e-15);
  EXPECT_NEAR(a.d, -3.0, 1e-15);
  // Exactly -pi/2 is outside (-pi/2, pi/2]: folds to +pi/2 with d negated.
  const Line2 b = Line2::FromNormal(-kPi / 2, 2.0);
  EXPECT_NEAR(b.alpha, kPi / 2, 1e-15);
  EXPECT_NEAR(b.d, -2.0, 1e-15);
  // +pi/2 stays.
  const Line2 c = Line2::FromNormal(kPi / 2, 2.0);
  EXPECT_NEAR(c.alpha, kPi / 2, 1e-15);
  EXPECT_NEAR(c.d, 2.0, 1e-15);
  // Far outside: wraps by multiples of 2 pi first.
  const Line2 e = Line2::FromNormal(0.3 + 6 * kPi, 1.5);
  EXPECT_NEAR(e.alpha, 0.3, 1e-12);
  EXPECT_NEAR(e.d, 1.5, 1e-12);
}

TEST(GeometryLine2, WrapNearHalfPiKeepsTheSameLine) {
  // Two nearly horizontal lines either side of the wrap: normals at
  // pi/2 + 1e-9 and pi/2 - 1e-9 describe y ~ 1 with alphas of opposite sign.
  const Line2 above = Line2::FromNormal(kPi / 2 + 1e-9, 1.0);
  const Line2 below = Line2::FromNormal(kPi / 2 - 1e-9, 1.0);
  EXPECT_GT(above.alpha, -kPi / 2);
  EXPECT_LT(above.alpha, -kPi / 2 + 1e-8);
  EXPECT_NEAR(above.d, -1.0, 1e-12);
  EXPECT_NEAR(below.alpha, kPi / 2 - 1e-9, 1e-15);
  EXPECT_NEAR(below.d, 1.0, 1e-12);
  for (double x : {-5.0, 0.0, 5.0}) {
    EXPECT_NEAR(above.SignedDistance({x, 1.0}), 0.0, 1e-8);
    EXPECT_NEAR(below.SignedDistance({x, 1.0}), 0.0, 1e-8);
  }
}

TEST(GeometryLine2, ThroughTwoPoints) {
  const Line2 l = Line2::Through({0, 2}, {4, 2});  // y = 2
  EXPECT_NEAR(l.alpha, kPi / 2, 1e-15);
  EXPECT_NEAR(l.d, 2.0, 1e-15);
  const Line2 v = Line2::Through({-1, 5}, {-1, -5});  // x = -1
  EXPECT_NEAR(v.alpha, 0.0, 1e-15);
  EXPECT_NEAR(v.d, -1.0, 1e-15);
  const Line2 diag = Line2::Through({1, 0}, {0, 1});  // x + y = 1
  EXPECT_NEAR(diag.alpha, kPi / 4, 1e-15);
  EXPECT_NEAR(diag.d, std::sqrt(0.5), 1e-15);
}

TEST(GeometryLine2, FitRecoversALineFromSymmetricNoise) {
  // Points on x cos(a) + y sin(a) = d, pushed +-0.01 off the line in
  // symmetric pairs: the TLS fit is exact.
  const double alpha = -1.2, d = 3.5;
  const Line2 truth{alpha, d};
  std::vector<Vec2> pts;
  for (int i = -5; i <= 5; ++i) {
    const Vec2 p = truth.PointAt(i * 0.7);
    pts.push_back(p + 0.01 * truth.normal());
    pts.push_back(p - 0.01 * truth.normal());
  }
  const auto fit = Line2::Fit(pts);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->alpha, alpha, 1e-12);
  EXPECT_NEAR(fit->d, d, 1e-12);
}

TEST(GeometryLine2, FitAcrossTheWrapGivesTheCanonicalAlpha) {
  // A horizontal line y = -2: alpha pi/2 with d = -2, never -pi/2.
  const auto fit = Line2::Fit({{-3, -2}, {0, -2}, {4, -2}});
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->alpha, kPi / 2, 1e-12);
  EXPECT_NEAR(fit->d, -2.0, 1e-12);
}

TEST(GeometryLine2, FitRejectsDegenerateInput) {
  EXPECT_FALSE(Line2::Fit({}).has_value());
  EXPECT_FALSE(Line2::Fit({{1, 1}}).has_value());
  EXPECT_FALSE(Line2::Fit({{1, 1}, {1, 1}, {1, 1}}).has_value());
}

TEST(GeometryLine2, IntersectAndParallel) {
  const auto p = Intersect(Line2::Through({0, 0}, {1, 1}), Line2::Through({0, 2}, {2, 0}));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 1.0, 1e-12);
  EXPECT_NEAR(p->y(), 1.0, 1e-12);
  EXPECT_FALSE(Intersect(Line2{0.3, 1}, Line2{0.3, 2}).has_value());
}

TEST(GeometryLine2, SegmentDistanceAndRayHit) {
  const Segment2 s{{0, 0}, {4, 0}};
  EXPECT_DOUBLE_EQ(DistanceToSegment({2, 3}, s), 3.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({7, 4}, s), 5.0);
  const auto t = RaySegmentHit({2, 5}, {0, -2}, s);
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(*t, 2.5);
  EXPECT_FALSE(RaySegmentHit({2, 5}, {0, 1}, s).has_value());
  EXPECT_FALSE(RaySegmentHit({5, 5}, {0, -1}, s).has_value());
  // Parallel relative to the lengths: a ray along a 20 m wall's line, off by
  // rounding, never meets it at a point chosen by that rounding.
  const Segment2 wall{{0, 1}, {20, 1 + 1e-14}};
  EXPECT_FALSE(RaySegmentHit({-1, 1}, {1, 0}, wall).has_value());
  EXPECT_NEAR(RaySegmentHit({-1, 0.99}, {1, 1e-3}, wall).value_or(0), 10.0, 1e-9);  // a slanted ray meets it
}

TEST(GeometryLine2, SegmentToSegmentDistance) {
  const Segment2 s{{0, 0}, {4, 0}};
  EXPECT_DOUBLE_EQ(SegmentDistance(s, {{2, -1}, {2, 1}}), 0.0);  // crossing
  EXPECT_DOUBLE_EQ(SegmentDistance(s, {{5, 0}, {5, 3}}), 1.0);   // beyond the end
  EXPECT_DOUBLE_EQ(SegmentDistance(s, {{1, 2}, {3, 2}}), 2.0);   // parallel
  EXPECT_DOUBLE_EQ(SegmentDistance({{1, 2}, {3, 2}}, s), 2.0);   // symmetric
}

TEST(GeometryLine2, CrossProperlyOnlyForInteriorCrossings) {
  const Segment2 h{{-1, 0}, {1, 0}};
  EXPECT_TRUE(CrossProperly(h, {{0, -1}, {0, 1}}, 1e-4));
  EXPECT_TRUE(CrossProperly({{0, -1}, {0, 1}}, h, 1e-4));       // symmetric
  EXPECT_FALSE(CrossProperly(h, {{0, 0}, {0, 1}}, 1e-4));        // ends on h
  EXPECT_FALSE(CrossProperly(h, {{1, -1}, {1, 1}}, 1e-4));       // through h's end
  EXPECT_FALSE(CrossProperly(h, {{0, 0.5}, {0, 1}}, 1e-4));      // apart
  EXPECT_FALSE(CrossProperly(h, {{-2, 0}, {2, 0}}, 1e-4));       // collinear
  EXPECT_FALSE(CrossProperly(h, {{0, -5e-5}, {0, 1}}, 1e-4));    // within tol of an end
  EXPECT_TRUE(CrossProperly(h, {{0, -2e-4}, {0, 1}}, 1e-4));
}

}  // namespace
}  // namespace hallway
