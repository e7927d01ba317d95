#include "sim/sequence_format.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/number_text.h"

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
  rig.intrinsics.width = r.At("width").Int32In(1, kMaxImageSide);
  rig.intrinsics.height = r.At("height").Int32In(1, kMaxImageSide);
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

// Calls row(numbers, "name:line") for each data line of `text`.
template <typename F>
void ForEachRow(std::string_view text, const std::string& name, std::size_t columns, F&& row) {
  int n = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++n;
    const std::string where = name + ":" + std::to_string(n);
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string_view::npos || line[b] == '#') continue;
    std::vector<double> v;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i == line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      const std::string_view tok = line.substr(i, j - i);
      const std::optional<double> x = ParseFiniteDouble(tok);
      if (!x) ThrowInputError(where, Quoted(tok) + " is not a finite number");
      if (v.size() == columns) ThrowInputError(where, "expected " + std::to_string(columns) + " numbers, got more");
      v.push_back(*x);
      i = j;
    }
    if (v.size() != columns) ThrowInputError(where, "expected " + std::to_string(columns) + " numbers, got " + std::to_string(v.size()));
    row(v, where);
  }
}

}  // namespace

std::vector<StampedCameraPose> ParseTumText(std::string_view text, const std::string& name) {
  std::vector<StampedCameraPose> out;
  ForEachRow(text, name, 8, [&](const std::vector<double>& v, const std::string& where) {
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) ThrowInputError(where, "quaternion is not unit length");
    StampedCameraPose p;
    p.t = v[0];
    p.T_world_camera.linear() = q.normalized().toRotationMatrix();
    p.T_world_camera.translation() = Vec3(v[1], v[2], v[3]);
    out.push_back(p);
  });
  return out;
}

std::vector<IndexedRobotPose> ParsePoseText(std::string_view text, const std::string& name) {
  std::vector<IndexedRobotPose> out;
  ForEachRow(text, name, 4, [&](const std::vector<double>& v, const std::string& where) {
    if (v[0] != std::floor(v[0]) || v[0] < 0 || v[0] > std::numeric_limits<int>::max())
      ThrowInputError(where, "frame id must be an integer in [0, " + std::to_string(std::numeric_limits<int>::max()) + "]");
    out.push_back({static_cast<int>(v[0]), {v[1], v[2], v[3]}});
  });
  return out;
}

std::vector<StampedCameraPose> ReadTumFile(const std::filesystem::path& file) { return ParseTumText(ReadTextFile(file), file.string()); }

std::vector<IndexedRobotPose> ReadPoseFile(const std::filesystem::path& file) { return ParsePoseText(ReadTextFile(file), file.string()); }

}  // namespace hallway
