#include "sim/sequence_reader.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "engine/aos/aos_options_json.h"
#include "engine/core/error.h"
#include "sim/png_reader.h"
#include "sim/sequence_format.h"
#include "sim/truth_check.h"

namespace hallway {
namespace {

// ".png" for "A.PNG".
std::string LowerExtension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool IsImage(const std::filesystem::path& p) {
  const std::string ext = LowerExtension(p);
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".ppm" || ext == ".pgm";
}

// The last run of digits in a file name, or -1.
long long NumberIn(const std::string& stem) {
  long long value = -1;
  for (std::size_t i = 0; i < stem.size();) {
    if (std::isdigit(static_cast<unsigned char>(stem[i]))) {
      std::size_t j = i;
      while (j < stem.size() && std::isdigit(static_cast<unsigned char>(stem[j]))) ++j;
      value = std::stoll(stem.substr(i, std::min<std::size_t>(j - i, 18)));
      i = j;
    } else {
      ++i;
    }
  }
  return value;
}

// Frame `frame`'s image: PNGs through our decoder (a damaged one is one
// line saying why, never libpng's own lines on stderr), other formats
// (a dataset's JPEGs) through OpenCV.
cv::Mat ReadImage(const std::filesystem::path& file, int frame, bool color) {
  const std::string what = "frame " + std::to_string(frame) + ": ";
  if (LowerExtension(file) == ".png") {
    try {
      return ReadPngFile(file, color ? PngMode::kColor : PngMode::kUnchanged);
    } catch (const InputError& e) {
      ThrowInputError(file.string(), what + e.why());
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) ThrowInputError(file.string(), what + "the image is missing");
  cv::Mat m = cv::imread(file.string(), color ? cv::IMREAD_COLOR : cv::IMREAD_UNCHANGED);
  if (m.empty()) ThrowInputError(file.string(), what + "cannot read the image (damaged, or not a format OpenCV reads)");
  return m;
}

// "rgb/NNNNNN.png" with the frame's stem.
std::string FrameFileName(const std::string& pattern, int frame) {
  std::string name = pattern;
  const auto at = name.find("NNNNNN");
  if (at != std::string::npos) name.replace(at, 6, FrameStem(frame));
  return name;
}

// Reads the file lists of manifest.json and checks that the folder holds
// exactly them, each of the recorded size: a sequence whose render was
// killed, ran out of disk or was mixed with another reads as incomplete.
// A copy stripped for the engine (depth/, labels/, truth/, world.json or
// the TUM lists removed whole) is read without them; rgb/ and the pose and
// camera files are always required, and a folder that is there must be
// complete. (The manifest is written last, so a render never leaves a
// folder missing with the manifest present.)
void CheckSequenceFiles(const std::filesystem::path& dir, const JsonReader& m, int frames) {
  namespace fs = std::filesystem;
  const std::string where = dir.string();
  const auto incomplete = [&](const std::string& why) { ThrowInputError(where, "incomplete sequence: " + why); };
  const auto check_size = [&](const std::string& name, std::uintmax_t expected) {
    std::error_code ec;
    const fs::path file = dir / name;
    if (!fs::is_regular_file(file, ec)) incomplete(name + " is missing (manifest.json lists it)");
    const std::uintmax_t got = fs::file_size(file, ec);
    if (ec || got != expected)
      incomplete(name + " has " + std::to_string(got) + " bytes, manifest.json says " + std::to_string(expected) + " (cut short or replaced)");
  };
  const JsonReader files = m.At("files");
  // Sequences of hallway before the sizes were recorded cannot be checked:
  // say so, rather than that a field is missing.
  if (!m.Find("file_bytes") || !m.Find("frame_bytes"))
    ThrowInputError(where, "manifest.json records no file sizes (written by an older hallway): render the sequence again");
  const JsonReader file_bytes = m.At("file_bytes");
  for (const auto& item : file_bytes.value().items()) {
    const std::string name = item.key();
    if (name.empty() || name.find('/') != std::string::npos || name == "manifest.json") file_bytes.At(name).Fail("must name a file of the folder");
    const std::uintmax_t size = file_bytes.At(name).UInt();
    std::error_code ec;
    if (!fs::exists(dir / name, ec) && name != "camera.json" && name != "pose.txt" && name != "groundtruth.txt") continue;  // stripped
    check_size(name, size);
  }
  // Every file of the frame folders, expected by name.
  std::map<std::string, std::set<std::string>> expected;  // folder -> names
  for (const char* sub : {"rgb", "depth", "labels", "truth"}) expected[sub];
  const JsonReader frame_bytes = m.At("frame_bytes");
  for (const auto& item : frame_bytes.value().items()) {
    const std::string key = item.key();
    const std::string pattern = files.At(key).String();
    const auto slash = pattern.find('/');
    if (slash == std::string::npos || !expected.count(pattern.substr(0, slash)) || pattern.find("NNNNNN") == std::string::npos)
      files.At(key).Fail("must be a frame file pattern such as \"rgb/NNNNNN.png\" (got " + Quoted(pattern) + ")");
    const JsonReader sizes = frame_bytes.At(key);
    std::error_code ec;
    if (pattern.substr(0, slash) != "rgb" && !fs::exists(dir / pattern.substr(0, slash), ec)) continue;  // stripped
    if (sizes.ArraySize() != static_cast<std::size_t>(frames))
      incomplete("manifest.json lists " + std::to_string(sizes.ArraySize()) + " " + key + " files for " + std::to_string(frames) + " frames");
    for (int i = 0; i < frames; ++i) {
      const std::string name = FrameFileName(pattern, i);
      check_size(name, sizes.At(static_cast<std::size_t>(i)).UInt());
      expected[pattern.substr(0, slash)].insert(name.substr(slash + 1));
    }
  }
  for (const auto& [sub, names] : expected) {
    std::error_code ec;
    if (sub != "rgb" && !fs::exists(dir / sub, ec)) continue;  // stripped
    if (!fs::is_directory(dir / sub, ec)) incomplete(sub + "/ is missing");
    std::set<std::string> present;  // sorted, so that the message names the first stray file
    for (const auto& entry : fs::directory_iterator(dir / sub, ec)) present.insert(entry.path().filename().string());
    if (ec) ThrowInputError((dir / sub).string(), "cannot list the folder: " + ec.message());
    for (const std::string& name : present) {
      if (names.count(name)) continue;
      if (fs::path(name).extension() == ".tmp") incomplete(Quoted(sub + "/" + name) + " is an unfinished write");
      ThrowInputError(where, "inconsistent sequence: " + Quoted(sub + "/" + name) + " is not in manifest.json (left from another sequence?)");
    }
  }
}

// A folder holding the pieces a render writes before its manifest.
bool LooksLikeUnfinishedSequence(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* piece : {"world.json", "truth", "groundtruth.txt", "manifest.json.tmp"})
    if (fs::exists(dir / piece, ec)) return true;
  return false;
}

}  // namespace

SequenceReader SequenceReader::Open(const std::filesystem::path& dir, const std::optional<CameraRig>& camera_override) {
  namespace fs = std::filesystem;
  SequenceReader r;
  r.dir_ = dir;
  std::error_code ec;
  if (!fs::exists(dir, ec)) ThrowInputError(dir.string(), "no such folder");
  if (!fs::is_directory(dir, ec)) ThrowInputError(dir.string(), "not a folder");
  const fs::path camera = dir / "camera.json";
  if (fs::exists(camera)) {
    const Json doc = ReadJsonFile(camera);
    r.rig_ = WithFileContext(camera, [&] { return CameraRigFromJson(JsonReader(doc, "")); });
  }
  if (camera_override) r.rig_ = *camera_override;
  if (fs::exists(dir / "manifest.json")) {
    // Our own format.
    r.hallway_ = true;
    const fs::path mf = dir / "manifest.json";
    r.manifest_ = ReadJsonFile(mf);
    const int n = WithFileContext(mf, [&] {
      const JsonReader m(*r.manifest_, "");
      m.AllowOnly({"schema", "hallway_version", "frames", "fps", "duration", "renderer", "world", "parameters", "files", "summary",
                   "file_bytes", "frame_bytes", "frame_digests", "route_nodes"});
      m.ExpectSchema(kSequenceSchema);
      r.fps_ = m.At("fps").NumberAbove(0);
      const int frames = m.At("frames").Int32In(0, kMaxSequenceFrames);
      // What ReadTruth checks each truth file against: the star's options,
      // and the digest of each file when the writer recorded them.
      r.truth_aos_ = AosOptionsFromJson(m.At("parameters").At("truth").At("aos"));
      if (const auto digests = m.Find("frame_digests")) {
        digests->AllowOnly({"truth"});
        const JsonReader truth = digests->At("truth");
        if (truth.ArraySize() != static_cast<std::size_t>(frames))
          truth.Fail("lists " + std::to_string(truth.ArraySize()) + " digests for " + std::to_string(frames) + " frames");
        for (std::size_t i = 0; i < truth.ArraySize(); ++i) {
          std::string d = truth.At(i).String();
          if (d.size() != 16 || d.find_first_not_of("0123456789abcdef") != std::string::npos)
            truth.At(i).Fail("must be 16 lower-case hex digits (got " + Quoted(d) + ")");
          r.truth_digests_.push_back(std::move(d));
        }
      }
      return frames;
    });
    CheckSequenceFiles(dir, JsonReader(*r.manifest_, mf.string()), n);
    if (!fs::exists(camera) && !camera_override) ThrowInputError(camera.string(), "missing (every sequence has one)");
    const std::vector<StampedCameraPose> gt = ReadTumFile(dir / "groundtruth.txt");
    const std::vector<IndexedRobotPose> poses = ReadPoseFile(dir / "pose.txt");
    if (static_cast<int>(gt.size()) != n)
      ThrowInputError((dir / "groundtruth.txt").string(), std::to_string(gt.size()) + " poses, manifest.json says " + std::to_string(n) + " frames");
    if (static_cast<int>(poses.size()) != n)
      ThrowInputError((dir / "pose.txt").string(), std::to_string(poses.size()) + " poses, manifest.json says " + std::to_string(n) + " frames");
    for (int i = 0; i < n; ++i) {
      if (poses[static_cast<std::size_t>(i)].id != i) ThrowInputError((dir / "pose.txt").string(), "frame ids must run 0, 1, 2, ... (line for frame " + std::to_string(i) + ")");
      Entry e;
      e.t = gt[static_cast<std::size_t>(i)].t;
      e.camera = gt[static_cast<std::size_t>(i)].T_world_camera;
      e.robot = poses[static_cast<std::size_t>(i)].T_world_robot;
      const std::string stem = FrameStem(i);
      e.rgb = dir / "rgb" / (stem + ".png");
      e.depth_png = dir / "depth" / (stem + ".png");
      e.depth_float = dir / "depth" / (stem + ".tiff");
      e.labels = dir / "labels" / (stem + ".png");
      e.truth = dir / "truth" / (stem + ".json");
      r.frames_.push_back(e);
    }
    return r;
  }
  if (LooksLikeUnfinishedSequence(dir))
    ThrowInputError(dir.string(), "incomplete sequence: no manifest.json (the render was interrupted, failed or is still running)");
  // The seed dataset's style: images and pose.txt.
  const fs::path pose_file = dir / "pose.txt";
  if (!fs::exists(pose_file)) ThrowInputError(dir.string(), "neither a hallway sequence (no manifest.json) nor a dataset folder (no pose.txt)");
  fs::path image_dir = dir;
  for (const char* sub : {"rgb", "images", "image"})
    if (fs::is_directory(dir / sub)) image_dir = dir / sub;
  std::vector<fs::path> images;
  for (const auto& entry : fs::directory_iterator(image_dir))
    if (entry.is_regular_file() && IsImage(entry.path())) images.push_back(entry.path());
  std::sort(images.begin(), images.end());
  if (images.empty()) ThrowInputError(image_dir.string(), "no images (.png, .jpg, ...) found");
  // Match poses to images by the number in the file name when every name
  // has a distinct one, else by sorted order.
  std::map<long long, fs::path> by_number;
  for (const fs::path& p : images) by_number[NumberIn(p.stem().string())] = p;
  const bool numbered = by_number.size() == images.size() && !by_number.count(-1);
  const std::vector<IndexedRobotPose> poses = ReadPoseFile(pose_file);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Entry e;
    e.robot = poses[i].T_world_robot;
    e.camera = r.rig_.CameraPose(e.robot);
    e.t = static_cast<double>(i);
    if (numbered) {
      const auto it = by_number.find(poses[i].id);
      if (it == by_number.end()) ThrowInputError(pose_file.string(), "frame id " + std::to_string(poses[i].id) + " has no image with that number in " + image_dir.string());
      e.rgb = it->second;
    } else {
      if (i >= images.size()) ThrowInputError(pose_file.string(), std::to_string(poses.size()) + " poses but only " + std::to_string(images.size()) + " images");
      e.rgb = images[i];
    }
    r.frames_.push_back(e);
  }
  if (r.frames_.empty()) ThrowInputError(pose_file.string(), "no poses");
  return r;
}

void SequenceReader::CheckIndex(int i) const {
  if (i < 0 || i >= size())
    ThrowInputError(dir_.string(), "frame " + std::to_string(i) + " out of range (the sequence has " + std::to_string(size()) + " frames)");
}

Pose2 SequenceReader::RobotPose(int i) const {
  CheckIndex(i);
  return frames_[static_cast<std::size_t>(i)].robot;
}
Isometry3 SequenceReader::CameraPose(int i) const {
  CheckIndex(i);
  return frames_[static_cast<std::size_t>(i)].camera;
}
double SequenceReader::Time(int i) const {
  CheckIndex(i);
  return frames_[static_cast<std::size_t>(i)].t;
}

cv::Mat SequenceReader::ReadRgb(int i) const {
  CheckIndex(i);
  const Entry& e = frames_[static_cast<std::size_t>(i)];
  cv::Mat rgb = ReadImage(e.rgb, i, /*color=*/true);
  if (rgb.cols != rig_.intrinsics.width || rgb.rows != rig_.intrinsics.height)
    ThrowInputError(e.rgb.string(), std::to_string(rgb.cols) + " x " + std::to_string(rgb.rows) + " pixels, camera.json says " +
                                        std::to_string(rig_.intrinsics.width) + " x " + std::to_string(rig_.intrinsics.height));
  return rgb;
}

SequenceFrame SequenceReader::ReadFrame(int i, bool images) const {
  CheckIndex(i);
  const Entry& e = frames_[static_cast<std::size_t>(i)];
  SequenceFrame f;
  f.index = i;
  f.t = e.t;
  f.T_world_robot = e.robot;
  f.T_world_camera = e.camera;
  if (!images) return f;
  f.rgb = ReadImage(e.rgb, i, /*color=*/true);
  if (f.rgb.cols != rig_.intrinsics.width || f.rgb.rows != rig_.intrinsics.height)
    ThrowInputError(e.rgb.string(), std::to_string(f.rgb.cols) + " x " + std::to_string(f.rgb.rows) + " pixels, camera.json says " +
                                        std::to_string(rig_.intrinsics.width) + " x " + std::to_string(rig_.intrinsics.height));
  if (!hallway_) return f;
  if (std::filesystem::exists(e.depth_float)) {
    f.depth = ReadImage(e.depth_float, i, /*color=*/false);
    if (f.depth.type() != CV_32FC1) ThrowInputError(e.depth_float.string(), "expected a 32-bit float single-channel image");
  } else if (std::filesystem::exists(e.depth_png)) {
    const cv::Mat d16 = ReadImage(e.depth_png, i, /*color=*/false);
    if (d16.type() != CV_16UC1) ThrowInputError(e.depth_png.string(), "expected a 16-bit single-channel PNG");
    f.depth = DepthFromTum16(d16);
  }
  if (std::filesystem::exists(e.labels)) {
    f.labels = ReadImage(e.labels, i, /*color=*/false);
    if (f.labels.type() != CV_16UC1) ThrowInputError(e.labels.string(), "expected a 16-bit single-channel PNG");
  }
  return f;
}

std::optional<FrameTruth> SequenceReader::ReadTruth(int i) const {
  CheckIndex(i);
  const Entry& e = frames_[static_cast<std::size_t>(i)];
  if (!hallway_ || !std::filesystem::exists(e.truth)) return std::nullopt;
  const std::string where = e.truth.string();
  const std::string text = ReadTextFile(e.truth);
  const Json doc = ParseJson(text, where);
  FrameTruth truth = WithFileContext(e.truth, [&] { return FrameTruthFromJson(JsonReader(doc, "")); });
  if (truth.frame != i)
    ThrowInputError(where, "holds the truth of frame " + std::to_string(truth.frame) + ", not of frame " + std::to_string(i) + " (a file of another frame)");
  if (!truth_digests_.empty() && ContentDigest(text) != truth_digests_[static_cast<std::size_t>(i)])
    ThrowInputError(where, "is not the file manifest.json recorded for frame " + std::to_string(i) + " (its digest differs: a truth file of another sequence?)");
  if (const auto why = AosContradiction(truth, e.robot, truth_aos_))
    ThrowInputError(where, "its aos contradicts its psm: at the frame's pose (pose.txt), " + *why);
  return truth;
}

std::filesystem::path SequenceReader::TruthFile(int i) const {
  CheckIndex(i);
  return dir_ / "truth" / (FrameStem(i) + ".json");
}

std::optional<std::filesystem::path> SequenceReader::WorldFile() const {
  if (!hallway_ || !std::filesystem::exists(dir_ / "world.json")) return std::nullopt;
  return dir_ / "world.json";
}

}  // namespace hallway
