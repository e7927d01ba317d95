#pragma once
// The files `hallway render` writes for one view: the TUM 16-bit depth
// encoding, camera.json, and false-colour pictures of depth and labels for
// people (not for machines: use depth.tiff and labels.png).

#include <filesystem>

#include <opencv2/core.hpp>

#include "engine/core/json_reader.h"
#include "engine/geometry/camera.h"
#include "renderer/renderer.h"

namespace hallway::tools {

// z-depth in metres (CV_32FC1, 0 = nothing) to TUM's CV_16UC1: metres x
// 5000 rounded, 0 where nothing was hit or beyond 65535 / 5000 = 13.107 m.
cv::Mat TumDepth16(const cv::Mat& depth_m);

// Depth as a colour ramp (near warm, far cool, 0 .. max_m), black where
// nothing was hit.
cv::Mat DepthFalseColour(const cv::Mat& depth_m, double max_m = 15.0);

// Labels as colours: ground dark grey-blue, ceiling light grey, each wall a
// distinct hue (golden-angle steps), nothing black; walls' boundaries
// outlined so that neighbouring walls are told apart.
cv::Mat LabelsFalseColour(const cv::Mat& labels);

// camera.json of one view: schema "hallway.camera/1", width, height, fx,
// fy, cx, cy, mount, and T_world_camera as 16 numbers, row-major.
Json SingleViewCameraJson(const PinholeIntrinsics& K, const CameraMount& mount, const Isometry3& T_world_camera);

// Writes rgb.png, depth.png, depth.tiff, labels.png, depth_vis.png,
// labels_vis.png and camera.json into dir (created). Throws InputError when
// a file cannot be written.
void WriteRenderedView(const std::filesystem::path& dir, const RenderedImage& image, const PinholeIntrinsics& K, const CameraMount& mount,
                       const Isometry3& T_world_camera);

}  // namespace hallway::tools
