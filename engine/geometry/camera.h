#pragma once
// The pinhole camera and its mounting on the robot.
//
// Camera frame: OpenCV (x right, y down, z forward). Image coordinates put
// the centre of pixel (col, row) at (u, v) = (col + 0.5, row + 0.5), so the
// ray through that pixel is K^-1 (col + 0.5, row + 0.5, 1).
// T_world_camera maps camera coordinates to world coordinates (z up).

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "engine/geometry/pose2.h"

namespace hallway {

using Isometry3 = Eigen::Isometry3d;

// Valid by default: PinholeIntrinsics{} is the seed's dataset camera, equal
// to Default() field for field (fx = fy = 482.5 / tan(41 deg), exactly the
// double FromHorizontalFov computes; a test holds them equal).
struct PinholeIntrinsics {
  int width = 965;
  int height = 400;
  double fx = 0x1.1586c0b97702cp+9;  // 555.05275648413726
  double fy = 0x1.1586c0b97702cp+9;
  double cx = 482.5;
  double cy = 200.0;

  // Square pixels, principal point at the image centre.
  static PinholeIntrinsics FromHorizontalFov(int width, int height, double hfov_rad);
  // The seed's dataset camera: 965 x 400, 82 degrees horizontal.
  static PinholeIntrinsics Default() { return FromHorizontalFov(965, 400, 82.0 * 3.14159265358979323846 / 180.0); }

  bool IsValid(std::string* why) const;
  bool operator==(const PinholeIntrinsics&) const = default;

  // Points nearer the camera plane than this (metres of z) do not project.
  static constexpr double kMinDepth = 1e-9;
  // Image coordinates of a camera-frame point, or nullopt when the point is
  // not in front of the camera (z <= kMinDepth). The result may lie outside
  // the image.
  std::optional<Vec2> Project(const Vec3& p_camera) const {
    if (!(p_camera.z() > kMinDepth)) return std::nullopt;
    return Vec2(fx * p_camera.x() / p_camera.z() + cx, fy * p_camera.y() / p_camera.z() + cy);
  }
  // The camera-frame ray through image point (u, v), with z = 1.
  Vec3 Ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
};

// How the camera sits on the robot.
struct CameraMount {
  double height = 1.0;      // metres above the ground
  double tilt = 0.0;        // radians, positive pitches the optical axis down
  double forward = 0.0;     // metres ahead of the robot origin
  double left = 0.0;        // metres to the left of the robot origin
  bool IsValid(std::string* why) const;
  bool operator==(const CameraMount&) const = default;
};

// T_world_camera for a robot at T_world_robot (x, y, theta) carrying `mount`.
Isometry3 CameraPoseOnRobot(const Pose2& T_world_robot, const CameraMount& mount);

// The inverse of CameraPoseOnRobot's planar part: the robot pose whose
// camera (with this mount) is at T_world_camera.
Pose2 RobotPoseFromCamera(const Isometry3& T_world_camera, const CameraMount& mount);

}  // namespace hallway
