#pragma once
// The files `hallway render` writes for one view: camera.json, and
// false-colour pictures of depth and labels for people (not for machines:
// use depth.tiff and labels.png). The TUM 16-bit depth encoding is the
// sequence format's (DepthToTum16, sim/sequence_format.h).

#include <filesystem>

#include <opencv2/core.hpp>

#include "engine/core/json_reader.h"
#include "engine/geometry/camera.h"
#include "renderer/renderer.h"

namespace hallway::tools {

// Depth as a colour ramp (near warm, far cool, 0 .. max_m), black where
// nothing was hit.
cv::Mat DepthFalseColour(const cv::Mat& depth_m, double max_m = 15.0);

// Labels as colours: ground dark grey-blue, ceiling light grey, each wall a
// distinct hue (golden-angle steps), nothing black; walls' boundaries
// outlined so that neighbouring walls are told apart.
cv::Mat LabelsFalseColour(const cv::Mat& labels);

// camera.json of one view: the sequence's camera.json (CameraJson,
// sim/sequence_format.h) and T_world_camera as 16 numbers, row-major.
Json SingleViewCameraJson(const PinholeIntrinsics& K, const CameraMount& mount, const Isometry3& T_world_camera);

// Writes rgb.png, depth.png, depth.tiff, labels.png, depth_vis.png,
// labels_vis.png and camera.json into dir (created). Throws OutputError when
// the folder or a file cannot be written.
void WriteRenderedView(const std::filesystem::path& dir, const RenderedImage& image, const PinholeIntrinsics& K, const CameraMount& mount,
                       const Isometry3& T_world_camera);

}  // namespace hallway::tools
