#include "tools/render_figures.h"

#include <cmath>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "sim/png_writer.h"
#include "sim/sequence_format.h"
#include "worlds/mesh.h"

namespace hallway::tools {

cv::Mat DepthFalseColour(const cv::Mat& depth_m, double max_m) {
  cv::Mat grey(depth_m.size(), CV_8UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* d = depth_m.ptr<float>(r);
    auto* g = grey.ptr<std::uint8_t>(r);
    // A square-root ramp gives near range more of the colours.
    for (int c = 0; c < depth_m.cols; ++c) g[c] = static_cast<std::uint8_t>(255 - std::lround(255.0 * std::sqrt(std::min(1.0, d[c] / max_m))));
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), depth_m <= 0.0f);
  return colour;
}

namespace {
cv::Vec3b LabelColour(std::uint16_t label) {
  if (label == kLabelNothing) return {0, 0, 0};
  if (label == kLabelGround) return {110, 80, 60};
  if (label == kLabelCeiling) return {200, 200, 200};
  // HSV with the hue stepped by the golden angle per wall id.
  const double hue = std::fmod(WallIdOfLabel(label) * 137.50776, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2.0, 200, 230)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}
}  // namespace

cv::Mat LabelsFalseColour(const cv::Mat& labels) {
  std::map<std::uint16_t, cv::Vec3b> colours;
  cv::Mat out(labels.size(), CV_8UC3);
  for (int r = 0; r < labels.rows; ++r) {
    const auto* l = labels.ptr<std::uint16_t>(r);
    const auto* below = r + 1 < labels.rows ? labels.ptr<std::uint16_t>(r + 1) : l;
    auto* o = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < labels.cols; ++c) {
      auto it = colours.find(l[c]);
      if (it == colours.end()) it = colours.emplace(l[c], LabelColour(l[c])).first;
      o[c] = it->second;
      if ((c + 1 < labels.cols && l[c + 1] != l[c]) || below[c] != l[c]) o[c] = {20, 20, 20};
    }
  }
  return out;
}

Json SingleViewCameraJson(const PinholeIntrinsics& K, const CameraMount& mount, const Isometry3& T_world_camera) {
  Json T = Json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) T.push_back(T_world_camera.matrix()(i, j));
  Json camera = CameraJson(CameraRig{K, mount});
  camera["T_world_camera"] = T;
  return camera;
}

void WriteRenderedView(const std::filesystem::path& dir, const RenderedImage& image, const PinholeIntrinsics& K, const CameraMount& mount,
                       const Isometry3& T_world_camera) {
  CreateDirectories(dir);
  WriteImage(dir / "rgb.png", image.rgb);
  WriteImage(dir / "depth.png", DepthToTum16(image.depth));
  WriteImage(dir / "depth.tiff", image.depth);  // 32-bit float, lossless
  WriteImage(dir / "labels.png", image.labels);
  WriteImage(dir / "depth_vis.png", DepthFalseColour(image.depth));
  WriteImage(dir / "labels_vis.png", LabelsFalseColour(image.labels));
  WriteJsonFile(dir / "camera.json", SingleViewCameraJson(K, mount, T_world_camera));
}

}  // namespace hallway::tools
