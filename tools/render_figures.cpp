#include "tools/render_figures.h"

#include <cmath>
#include <map>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "worlds/mesh.h"

namespace hallway::tools {

cv::Mat TumDepth16(const cv::Mat& depth_m) {
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* d = depth_m.ptr<float>(r);
    std::uint16_t* o = out.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double v = std::round(static_cast<double>(d[c]) * 5000.0);
      o[c] = (d[c] > 0.0f && v <= 65535.0) ? static_cast<std::uint16_t>(v) : 0;
    }
  }
  return out;
}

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
  return {{"schema", "hallway.camera/1"}, {"width", K.width},  {"height", K.height}, {"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy},
          {"mount", {{"height", mount.height}, {"tilt", mount.tilt}, {"forward", mount.forward}, {"left", mount.left}}},
          {"T_world_camera", T}};
}

namespace {
void Write(const std::filesystem::path& file, const cv::Mat& m) {
  bool ok = false;
  try {
    ok = cv::imwrite(file.string(), m);
  } catch (const cv::Exception& e) {
    ThrowInputError(file.string(), std::string("cannot write: ") + e.what());
  }
  if (!ok) ThrowInputError(file.string(), "cannot write the image");
}
}  // namespace

void WriteRenderedView(const std::filesystem::path& dir, const RenderedImage& image, const PinholeIntrinsics& K, const CameraMount& mount,
                       const Isometry3& T_world_camera) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) ThrowInputError(dir.string(), "cannot create the directory: " + ec.message());
  Write(dir / "rgb.png", image.rgb);
  Write(dir / "depth.png", TumDepth16(image.depth));
  Write(dir / "depth.tiff", image.depth);  // 32-bit float, lossless
  Write(dir / "labels.png", image.labels);
  Write(dir / "depth_vis.png", DepthFalseColour(image.depth));
  Write(dir / "labels_vis.png", LabelsFalseColour(image.labels));
  WriteJsonFile(dir / "camera.json", SingleViewCameraJson(K, mount, T_world_camera));
}

}  // namespace hallway::tools
