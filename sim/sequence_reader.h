#pragma once
// Reading image sequences: our own format (docs/sequence-format.md) and,
// so that the engine can run on real recordings, a folder of images plus a
// `pose.txt` (`id x y theta` of the robot per frame) in the seed dataset's
// style, with an optional camera.json (else the dataset's default camera,
// 965 x 400, 82 degrees, 1 m high, no tilt).
//
// Frames are read one at a time (bounded memory). Open() throws InputError
// naming the file and the reason for a directory that is neither format,
// a missing file, or poses that do not match the images. A hallway sequence
// must be complete: the folder holds exactly the files manifest.json lists,
// each of its recorded size, else "SEQ: incomplete sequence: <why>" (a
// killed or failed render, a full disk) or "inconsistent sequence" (files
// left from another). ReadTruth() checks that the file is the frame's: its
// frame index, its digest when the manifest records one (frame_digests),
// and that its AOS is the star of its own PSM at the frame's pose
// (sim/truth_check.h); each failure is one InputError naming the file.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/aos/extract_aos.h"
#include "sim/frame_truth.h"
#include "sim/rig.h"

namespace hallway {

struct SequenceFrame {
  int index = 0;                 // 0 .. size()-1
  double t = 0.0;                // seconds
  Pose2 T_world_robot;           // exact pose (pose.txt)
  Isometry3 T_world_camera = Isometry3::Identity();
  cv::Mat rgb;                   // CV_8UC3 (BGR)
  cv::Mat depth;                 // CV_32FC1 z-depth in metres, 0 = none (empty if absent)
  cv::Mat labels;                // CV_16UC1 (empty if absent)
};

class SequenceReader {
 public:
  // Either format; which one is told by is_hallway_format().
  // `camera`, when given, replaces the folder's camera.json (a dataset
  // folder's intrinsics and mount from elsewhere).
  static SequenceReader Open(const std::filesystem::path& dir, const std::optional<CameraRig>& camera = std::nullopt);

  int size() const { return static_cast<int>(frames_.size()); }
  bool is_hallway_format() const { return hallway_; }
  const CameraRig& rig() const { return rig_; }
  const std::filesystem::path& dir() const { return dir_; }
  // manifest.json (hallway format only).
  const std::optional<Json>& manifest() const { return manifest_; }
  double fps() const { return fps_; }

  // Pose and time of frame i without reading images.
  Pose2 RobotPose(int i) const;
  Isometry3 CameraPose(int i) const;
  double Time(int i) const;
  // Reads the frame's images; `images` false reads poses only.
  SequenceFrame ReadFrame(int i, bool images = true) const;
  // Reads only the frame's colour image (CV_8UC3), what the engine may see.
  cv::Mat ReadRgb(int i) const;
  // truth/NNNNNN.json (hallway format only; nullopt when absent).
  std::optional<FrameTruth> ReadTruth(int i) const;
  // The path of frame i's truth file, dir()/truth/NNNNNN.json (it may not exist).
  std::filesystem::path TruthFile(int i) const;
  // world.json's path (hallway format), or nullopt.
  std::optional<std::filesystem::path> WorldFile() const;

 private:
  struct Entry {
    double t = 0.0;
    Pose2 robot;
    Isometry3 camera = Isometry3::Identity();
    std::filesystem::path rgb, depth_png, depth_float, labels, truth;
  };
  void CheckIndex(int i) const;

  std::filesystem::path dir_;
  bool hallway_ = false;
  CameraRig rig_;
  double fps_ = 0.0;
  std::optional<Json> manifest_;
  AosOptions truth_aos_;                   // the manifest's parameters.truth.aos
  std::vector<std::string> truth_digests_;  // frame_digests.truth (empty when not recorded)
  std::vector<Entry> frames_;
};

}  // namespace hallway
