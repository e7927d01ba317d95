#include "engine/geometry/camera.h"

#include <gtest/gtest.h>

#include <numbers>

namespace hallway {
namespace {

using std::numbers::pi;

TEST(GeometryCamera, DefaultConstructedIntrinsicsAreTheValidDefaultCamera) {
  const PinholeIntrinsics k{};
  EXPECT_EQ(k, PinholeIntrinsics::Default());
  // Field for field, bit for bit: the in-class defaults are what
  // FromHorizontalFov computes, not an approximation of it.
  const PinholeIntrinsics fov = PinholeIntrinsics::FromHorizontalFov(965, 400, 82.0 * pi / 180.0);
  EXPECT_EQ(k.fx, fov.fx);
  EXPECT_EQ(k.fy, fov.fy);
  EXPECT_EQ(k.cx, fov.cx);
  EXPECT_EQ(k.cy, fov.cy);
  std::string why;
  EXPECT_TRUE(k.IsValid(&why)) << why;
  EXPECT_GT(k.fx, 0.0);
}

TEST(GeometryCamera, ProjectRefusesPointsNotInFrontOfTheCamera) {
  const PinholeIntrinsics k = PinholeIntrinsics::Default();
  EXPECT_FALSE(k.Project({1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(k.Project({1.0, 0.0, -2.0}).has_value());
  EXPECT_FALSE(k.Project({0.0, 0.0, PinholeIntrinsics::kMinDepth}).has_value());
  const std::optional<Vec2> centre = k.Project({0.0, 0.0, 2.0});
  ASSERT_TRUE(centre.has_value());
  EXPECT_EQ(*centre, Vec2(k.cx, k.cy));
  // Project and Ray are inverse: the ray through (u, v) projects to (u, v).
  const std::optional<Vec2> uv = k.Project(3.0 * k.Ray(10.5, 300.25));
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 10.5, 1e-9);
  EXPECT_NEAR(uv->y(), 300.25, 1e-9);
}

TEST(GeometryCamera, DefaultIntrinsicsMatchTheSeedDataset) {
  const PinholeIntrinsics k = PinholeIntrinsics::Default();
  EXPECT_EQ(k.width, 965);
  EXPECT_EQ(k.height, 400);
  EXPECT_NEAR(2 * std::atan(0.5 * k.width / k.fx), 82.0 * pi / 180.0, 1e-12);
  std::string why;
  EXPECT_TRUE(k.IsValid(&why)) << why;
  PinholeIntrinsics bad = k;
  bad.width = 0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("image size"), std::string::npos);
}

TEST(GeometryCamera, MountedCameraLooksAlongTheRobotHeading) {
  const Pose2 robot{1.0, 2.0, pi / 2};
  const Isometry3 T_world_camera = CameraPoseOnRobot(robot, CameraMount{});
  EXPECT_LT((T_world_camera.translation() - Vec3(1, 2, 1)).norm(), 1e-12);
  EXPECT_LT((T_world_camera.linear().col(2) - Vec3(0, 1, 0)).norm(), 1e-12);   // z forward = heading
  EXPECT_LT((T_world_camera.linear().col(1) - Vec3(0, 0, -1)).norm(), 1e-12);  // y down
  EXPECT_LT((T_world_camera.linear().col(0) - Vec3(1, 0, 0)).norm(), 1e-12);   // x right of heading
  // A point 3 m ahead on the ground projects below the principal point.
  const PinholeIntrinsics k = PinholeIntrinsics::Default();
  const Vec3 p_camera = T_world_camera.inverse() * Vec3(1, 5, 0);
  const std::optional<Vec2> uv = k.Project(p_camera);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), k.cx, 1e-9);
  EXPECT_NEAR(uv->y(), k.cy + k.fy / 3.0, 1e-9);
}

TEST(GeometryCamera, RobotPoseRoundTripsThroughTheMount) {
  CameraMount mount;
  mount.tilt = 0.2;
  mount.forward = 0.3;
  mount.left = -0.1;
  const Pose2 robot{-3.0, 4.0, 2.5};
  const Pose2 back = RobotPoseFromCamera(CameraPoseOnRobot(robot, mount), mount);
  EXPECT_NEAR(back.x, robot.x, 1e-12);
  EXPECT_NEAR(back.y, robot.y, 1e-12);
  EXPECT_NEAR(back.theta, robot.theta, 1e-12);
}

}  // namespace
}  // namespace hallway
