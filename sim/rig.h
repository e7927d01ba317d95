#pragma once
// The camera rig: intrinsics and the camera's mounting on the robot, and
// the optional, seeded noise of a recording (all off by default):
//  - image noise: Gaussian per pixel and channel on rgb, a fresh generator
//    per frame (Rng(seed, kImageNoise).Fork(frame));
//  - motion blur: rgb averaged over `blur_samples` renders at sub-frame
//    poses spread over the shutter interval (depth and labels stay those of
//    the frame's exact pose);
//  - pose noise: a separate noisy-odometry stream (odometry.txt) that
//    integrates each frame-to-frame motion with Gaussian errors
//    (Rng(seed, kPoseNoise).Fork(frame)); the exact poses are untouched.

#include <string>

#include <opencv2/core.hpp>

#include "engine/core/random.h"
#include "engine/geometry/camera.h"

namespace hallway {

struct CameraRig {
  // The camera; the default is the seed dataset's 965 x 400, 82 degrees.
  PinholeIntrinsics intrinsics = PinholeIntrinsics::Default();
  // Height, tilt and offset on the robot.
  CameraMount mount;
  bool IsValid(std::string* why) const;
  bool operator==(const CameraRig&) const = default;
  Isometry3 CameraPose(const Pose2& T_world_robot) const { return CameraPoseOnRobot(T_world_robot, mount); }
};

struct NoiseOptions {
  // Standard deviation of per-pixel rgb noise, in 8-bit levels (0: off).
  double image_sigma = 0.0;
  // Renders averaged per frame for motion blur (1: off).
  int blur_samples = 1;
  // Exposure as a fraction of the frame interval, centred on the frame time.
  double shutter = 0.5;
  // Translation noise of odometry: standard deviation per metre moved (0: off).
  double odometry_sigma_xy = 0.0;
  // Heading noise of odometry: standard deviation per radian turned plus
  // per metre moved (0: off).
  double odometry_sigma_theta = 0.0;
  bool IsValid(std::string* why) const;
  bool operator==(const NoiseOptions&) const = default;
  bool odometry_enabled() const { return odometry_sigma_xy > 0 || odometry_sigma_theta > 0; }
};

// Adds N(0, sigma) to every channel of every pixel of a CV_8UC3 image (saturating).
void AddImageNoise(cv::Mat* rgb, double sigma, Rng rng);

// Integrates exact poses into a noisy odometry stream.
class NoisyOdometry {
 public:
  NoisyOdometry(const NoiseOptions& options, std::uint64_t seed) : options_(options), seed_(seed) {}
  // The odometry pose at frame `frame`, whose exact pose is `exact`
  // (frames in order; the first odometry pose is the exact first pose).
  Pose2 Next(int frame, const Pose2& exact);

 private:
  NoiseOptions options_;
  std::uint64_t seed_;
  bool started_ = false;
  Pose2 last_exact_;
  Pose2 odometry_;
};

}  // namespace hallway
