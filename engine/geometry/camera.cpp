#include "engine/geometry/camera.h"

#include <cmath>
#include <numbers>

namespace hallway {

PinholeIntrinsics PinholeIntrinsics::FromHorizontalFov(int width, int height, double hfov_rad) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

bool PinholeIntrinsics::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (width <= 0 || height <= 0) return fail("image size must be positive (got " + std::to_string(width) + " x " + std::to_string(height) + ")");
  if (width > 16384 || height > 16384) return fail("image size must be at most 16384 pixels a side");
  if (!(std::isfinite(fx) && std::isfinite(fy) && fx > 0 && fy > 0)) return fail("fx and fy must be finite and positive");
  if (!(std::isfinite(cx) && std::isfinite(cy))) return fail("cx and cy must be finite");
  return true;
}

bool CameraMount::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(height) && height > 0.0)) return fail("mount height must be finite and > 0");
  if (!(std::isfinite(tilt) && std::abs(tilt) < std::numbers::pi / 2)) return fail("mount tilt must be finite and within (-pi/2, pi/2)");
  if (!(std::isfinite(forward) && std::isfinite(left))) return fail("mount offset must be finite");
  return true;
}

Isometry3 CameraPoseOnRobot(const Pose2& T_world_robot, const CameraMount& mount) {
  // Camera axes in the robot frame (x forward, y left, z up), pitched down by tilt.
  const double ct = std::cos(mount.tilt), st = std::sin(mount.tilt);
  Eigen::Matrix3d R_robot_camera;
  R_robot_camera.col(0) = Vec3(0, -1, 0);
  R_robot_camera.col(1) = Vec3(-st, 0, -ct);
  R_robot_camera.col(2) = Vec3(ct, 0, -st);
  Isometry3 T_robot_camera = Isometry3::Identity();
  T_robot_camera.linear() = R_robot_camera;
  T_robot_camera.translation() = Vec3(mount.forward, mount.left, mount.height);

  Isometry3 T_world_robot3 = Isometry3::Identity();
  T_world_robot3.linear() = Eigen::AngleAxisd(T_world_robot.theta, Vec3::UnitZ()).toRotationMatrix();
  T_world_robot3.translation() = Vec3(T_world_robot.x, T_world_robot.y, 0.0);
  return T_world_robot3 * T_robot_camera;
}

Pose2 RobotPoseFromCamera(const Isometry3& T_world_camera, const CameraMount& mount) {
  // The optical axis projected on the ground gives the heading (tilt < pi/2).
  const Vec3 z_world = T_world_camera.linear().col(2);
  const double theta = std::atan2(z_world.y(), z_world.x());
  const Vec2 offset_world = UnitVector(theta) * mount.forward + Perp(UnitVector(theta)) * mount.left;
  const Vec3 t = T_world_camera.translation();
  return {t.x() - offset_world.x(), t.y() - offset_world.y(), theta};
}

}  // namespace hallway
