#pragma once
// What the engine reads of one frame: the image, the camera's intrinsics
// and its known pose, and the robot's pose on the map (where the AOS is
// extracted). Nothing else: never depth, labels or truth.

#include <opencv2/core.hpp>

#include "engine/geometry/camera.h"
#include "engine/geometry/pose2.h"

namespace hallway {

struct EngineFrame {
  int index = 0;
  double t = 0.0;                                    // seconds
  cv::Mat image;                                     // CV_8UC3 (BGR) or CV_8UC1
  PinholeIntrinsics K = PinholeIntrinsics::Default();
  Isometry3 T_world_camera = Isometry3::Identity();  // known pose
  Pose2 T_world_robot;                               // where the star is extracted
};

}  // namespace hallway
