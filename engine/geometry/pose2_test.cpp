#include "engine/geometry/pose2.h"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/core/random.h"
#include "engine/geometry/camera.h"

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
  const Vec2 uv = k.Project(p_camera);
  EXPECT_NEAR(uv.x(), k.cx, 1e-9);
  EXPECT_NEAR(uv.y(), k.cy + k.fy / 3.0, 1e-9);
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
