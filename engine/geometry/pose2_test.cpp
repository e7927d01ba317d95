#include "engine/geometry/pose2.h"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/core/random.h"

namespace hallway {
namespace {

using std::numbers::pi;

TEST(GeometryPose2, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(WrapAngle(pi), pi);
  EXPECT_DOUBLE_EQ(WrapAngle(-pi), pi);
  EXPECT_NEAR(WrapAngle(3 * pi / 2), -pi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-7 * pi / 2), pi / 2, 1e-12);
}

TEST(GeometryPose2, ComposeAndInverse) {
  Rng rng(2, Stream::kTest);
  for (int i = 0; i < 100; ++i) {
    const Pose2 a{rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-pi, pi)};
    const Pose2 b{rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-pi, pi)};
    const Vec2 p(rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    EXPECT_LT(((a * b) * p - a * (b * p)).norm(), 1e-12);
    const Pose2 id = a * a.Inverse();
    EXPECT_NEAR(id.x, 0, 1e-12);
    EXPECT_NEAR(id.y, 0, 1e-12);
    EXPECT_NEAR(id.theta, 0, 1e-12);
  }
}

}  // namespace
}  // namespace hallway
