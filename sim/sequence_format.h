#pragma once
// The pieces of the sequence directory format (docs/sequence-format.md)
// shared by the writer and the reader: file names, the TUM 16-bit depth
// encoding, camera.json, and the text pose files (TUM groundtruth.txt and
// the seed dataset's pose.txt).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/core/json_reader.h"
#include "sim/rig.h"

namespace hallway {

inline constexpr std::string_view kSequenceSchema = "hallway.sequence/1";
inline constexpr std::string_view kCameraSchema = "hallway.camera/1";
// TUM depth PNGs: metres x 5000; 0 is invalid (no hit, or beyond 65535 / 5000 = 13.1 m).
inline constexpr double kTumDepthScale = 5000.0;

// The largest image side camera.json may give (pixels).
inline constexpr int kMaxImageSide = 100000;

// "000042" for frame 42.
std::string FrameStem(int frame);

// z-depth (CV_32FC1, metres, 0 = none) to TUM 16-bit (CV_16UC1), and back.
cv::Mat DepthToTum16(const cv::Mat& depth_m);
cv::Mat DepthFromTum16(const cv::Mat& depth16);

Json CameraJson(const CameraRig& rig);
// Reads camera.json; `mount` is optional (defaults) for foreign datasets.
CameraRig CameraRigFromJson(const JsonReader& reader);

struct StampedCameraPose {
  double t = 0.0;
  Isometry3 T_world_camera = Isometry3::Identity();
};
struct IndexedRobotPose {
  int id = 0;
  Pose2 T_world_robot;
};

// "t tx ty tz qx qy qz qw" of T_world_camera.
std::string TumLine(double t, const Isometry3& T_world_camera);
// "id x y theta".
std::string PoseLine(int id, const Pose2& T_world_robot);

// Parse the files; '#' comments and blank lines are skipped. Throw
// InputError naming the file and line for a malformed line (each number
// read strictly, ParseFiniteDouble).
std::vector<StampedCameraPose> ReadTumFile(const std::filesystem::path& file);
std::vector<IndexedRobotPose> ReadPoseFile(const std::filesystem::path& file);
// The same on the text of a file; `name` names it in messages.
std::vector<StampedCameraPose> ParseTumText(std::string_view text, const std::string& name);
std::vector<IndexedRobotPose> ParsePoseText(std::string_view text, const std::string& name);

}  // namespace hallway
