#include "engine/geometry/vision_cone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hallway {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GeometryVisionCone, ColumnDirectionsSpanTheHorizontalFieldOfView) {
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(200, 100, kPi / 2);  // 90 degrees
  const Isometry3 T_world_camera = CameraPoseOnRobot({1.0, 2.0, kPi / 2}, CameraMount{});
  const Vec2 centre = ColumnDirection(K, T_world_camera, K.cx);
  EXPECT_NEAR(centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(centre.y(), 1.0, 1e-12);
  // The left border (u = 0) is 45 degrees counter-clockwise of the heading.
  const Vec2 left = ColumnDirection(K, T_world_camera, 0.0);
  EXPECT_NEAR(std::atan2(left.y(), left.x()), 3 * kPi / 4, 1e-12);
  const Vec2 right = ColumnDirection(K, T_world_camera, K.width);
  EXPECT_NEAR(std::atan2(right.y(), right.x()), kPi / 4, 1e-12);
}

TEST(GeometryVisionCone, TiltDoesNotChangeTheColumnDirectionOfTheCentre) {
  CameraMount mount;
  mount.tilt = 0.3;
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  const Vec2 d = ColumnDirection(K, CameraPoseOnRobot({0, 0, 0.4}, mount), K.cx);
  EXPECT_NEAR(std::atan2(d.y(), d.x()), 0.4, 1e-12);
}

TEST(GeometryVisionCone, ConeStartsAtTheCameraAndEndsOnTheArc) {
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(200, 100, kPi / 2);
  const Isometry3 T_world_camera = CameraPoseOnRobot({1.0, 2.0, 0.0}, CameraMount{});
  const std::vector<Vec2> cone = VisionCone(K, T_world_camera, 5.0, 3);
  ASSERT_EQ(cone.size(), 4u);
  EXPECT_LT((cone[0] - Vec2(1, 2)).norm(), 1e-12);
  for (std::size_t i = 1; i < cone.size(); ++i) EXPECT_NEAR((cone[i] - cone[0]).norm(), 5.0, 1e-12) << i;
  EXPECT_LT((cone[2] - Vec2(6, 2)).norm(), 1e-12);  // the middle of the arc: straight ahead
}

}  // namespace
}  // namespace hallway
