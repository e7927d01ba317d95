#include "sim/rig.h"

#include <algorithm>
#include <cmath>

namespace hallway {

bool CameraRig::IsValid(std::string* why) const {
  std::string w;
  if (!intrinsics.IsValid(&w)) {
    if (why) *why = "camera: " + w;
    return false;
  }
  if (!mount.IsValid(&w)) {
    if (why) *why = "mount: " + w;
    return false;
  }
  return true;
}

bool NoiseOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(image_sigma) && image_sigma >= 0 && image_sigma <= 128)) return fail("image_sigma must be in [0, 128]");
  if (blur_samples < 1 || blur_samples > 64) return fail("blur_samples must be in [1, 64]");
  if (!(std::isfinite(shutter) && shutter >= 0 && shutter <= 1)) return fail("shutter must be in [0, 1]");
  if (!(std::isfinite(odometry_sigma_xy) && odometry_sigma_xy >= 0)) return fail("odometry_sigma_xy must be finite and >= 0");
  if (!(std::isfinite(odometry_sigma_theta) && odometry_sigma_theta >= 0)) return fail("odometry_sigma_theta must be finite and >= 0");
  return true;
}

void AddImageNoise(cv::Mat* rgb, double sigma, Rng rng) {
  if (sigma <= 0) return;
  CV_Assert(rgb->type() == CV_8UC3);
  for (int r = 0; r < rgb->rows; ++r) {
    std::uint8_t* row = rgb->ptr<std::uint8_t>(r);
    for (int c = 0; c < rgb->cols * 3; ++c) {
      const double v = row[c] + rng.Normal(0.0, sigma);
      row[c] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
}

Pose2 NoisyOdometry::Next(int frame, const Pose2& exact) {
  if (!started_) {
    started_ = true;
    last_exact_ = exact;
    odometry_ = exact;
    return odometry_;
  }
  const Pose2 delta = last_exact_.Inverse() * exact;
  last_exact_ = exact;
  Rng rng = Rng(seed_, Stream::kPoseNoise).Fork(static_cast<std::uint64_t>(frame));
  const double dist = std::hypot(delta.x, delta.y);
  Pose2 noisy = delta;
  noisy.x += rng.Normal(0.0, options_.odometry_sigma_xy * dist + 1e-300);
  noisy.y += rng.Normal(0.0, options_.odometry_sigma_xy * dist + 1e-300);
  noisy.theta = WrapAngle(noisy.theta + rng.Normal(0.0, options_.odometry_sigma_theta * (std::abs(delta.theta) + dist) + 1e-300));
  odometry_ = odometry_ * noisy;
  return odometry_;
}

}  // namespace hallway
