#include "sim/sequence_format.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace hallway {

std::string FrameStem(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d", frame);
  return buf;
}

cv::Mat DepthToTum16(const cv::Mat& depth_m) {
  CV_Assert(depth_m.type() == CV_32FC1);
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    std::uint16_t* o = out.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double v = std::round(static_cast<double>(in[c]) * kTumDepthScale);
      o[c] = (in[c] > 0.0f && v <= 65535.0) ? static_cast<std::uint16_t>(v) : 0;
    }
  }
  return out;
}

cv::Mat DepthFromTum16(const cv::Mat& depth16) {
  CV_Assert(depth16.type() == CV_16UC1);
  cv::Mat out;
  depth16.convertTo(out, CV_32FC1, 1.0 / kTumDepthScale);
  return out;
}

Json CameraJson(const CameraRig& rig) {
  const PinholeIntrinsics& K = rig.intrinsics;
  return {{"schema", kCameraSchema}, {"width", K.width}, {"height", K.height}, {"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy},
          {"mount", {{"height", rig.mount.height}, {"tilt", rig.mount.tilt}, {"forward", rig.mount.forward}, {"left", rig.mount.left}}}};
}

CameraRig CameraRigFromJson(const JsonReader& r) {
  r.AllowOnly({"schema", "width", "height", "fx", "fy", "cx", "cy", "mount", "T_world_camera"});
  if (r.Find("schema")) r.ExpectSchema(kCameraSchema);
  CameraRig rig;
  rig.intrinsics.width = static_cast<int>(r.At("width").Int());
  rig.intrinsics.height = static_cast<int>(r.At("height").Int());
  rig.intrinsics.fx = r.At("fx").NumberAbove(0);
  rig.intrinsics.fy = r.At("fy").NumberAbove(0);
  rig.intrinsics.cx = r.At("cx").Number();
  rig.intrinsics.cy = r.At("cy").Number();
  if (const auto m = r.Find("mount")) {
    m->AllowOnly({"height", "tilt", "forward", "left"});
    if (auto v = m->Find("height")) rig.mount.height = v->NumberAbove(0);
    if (auto v = m->Find("tilt")) rig.mount.tilt = v->NumberIn(-1.5, 1.5);
    if (auto v = m->Find("forward")) rig.mount.forward = v->Number();
    if (auto v = m->Find("left")) rig.mount.left = v->Number();
  }
  std::string why;
  if (!rig.IsValid(&why)) r.Fail(why);
  return rig;
}

std::string TumLine(double t, const Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  const Vec3 p = T.translation();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f", t, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  return buf;
}

std::string PoseLine(int id, const Pose2& pose) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d %.9f %.9f %.9f", id, pose.x, pose.y, pose.theta);
  return buf;
}

namespace {

// Calls row(numbers, line number) for each data line.
template <typename F>
void ForEachRow(const std::filesystem::path& file, std::size_t columns, F&& row) {
  std::ifstream in(file);
  if (!in) ThrowInputError(file.string(), "cannot open");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v;
    std::string tok;
    while (s >> tok) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size() || !std::isfinite(x))
        ThrowInputError(file.string() + ":" + std::to_string(n), "\"" + tok + "\" is not a finite number");
      v.push_back(x);
    }
    if (v.size() != columns)
      ThrowInputError(file.string() + ":" + std::to_string(n),
                      "expected " + std::to_string(columns) + " numbers, got " + std::to_string(v.size()));
    row(v, n);
  }
}

}  // namespace

std::vector<StampedCameraPose> ReadTumFile(const std::filesystem::path& file) {
  std::vector<StampedCameraPose> out;
  ForEachRow(file, 8, [&](const std::vector<double>& v, int n) {
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) ThrowInputError(file.string() + ":" + std::to_string(n), "quaternion is not unit length");
    StampedCameraPose p;
    p.t = v[0];
    p.T_world_camera.linear() = q.normalized().toRotationMatrix();
    p.T_world_camera.translation() = Vec3(v[1], v[2], v[3]);
    out.push_back(p);
  });
  return out;
}

std::vector<IndexedRobotPose> ReadPoseFile(const std::filesystem::path& file) {
  std::vector<IndexedRobotPose> out;
  ForEachRow(file, 4, [&](const std::vector<double>& v, int n) {
    if (v[0] != std::floor(v[0]) || v[0] < 0) ThrowInputError(file.string() + ":" + std::to_string(n), "frame id must be a non-negative integer");
    out.push_back({static_cast<int>(v[0]), {v[1], v[2], v[3]}});
  });
  return out;
}

}  // namespace hallway
