#include "sim/sequence_writer.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/core/file_write.h"
#include "engine/core/version.h"
#include "engine/model/model_json.h"
#include "sim/png_writer.h"
#include "sim/route.h"
#include "sim/sequence_format.h"
#include "sim/truth_check.h"
#include "sim/sequence_request_json.h"
#include "worlds/spec_json.h"

namespace hallway {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct FrameJob {
  int index = 0;
  RenderedImage image;
  std::string truth_json;
};

// One writer thread fed through a bounded queue; the first error is kept
// and rethrown on the producer's next Push or at Finish.
class FrameWriter {
 public:
  FrameWriter(std::filesystem::path dir, const SequenceRequest& request)
      : dir_(std::move(dir)), request_(request), thread_([this] { Run(); }) {}
  ~FrameWriter() {
    if (thread_.joinable()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
      }
      ready_.notify_all();
      thread_.join();
    }
  }
  // Blocks while the queue is full; returns the seconds spent waiting.
  double Push(FrameJob job) {
    const auto t0 = Clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < static_cast<std::size_t>(request_.queue_frames) || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(job));
    lock.unlock();
    ready_.notify_one();
    return Seconds(t0, Clock::now());
  }
  // The byte size of every file written, by manifest "files" key, per frame.
  const std::map<std::string, std::vector<std::uintmax_t>>& sizes() const { return sizes_; }
  // Waits for every frame to be written; returns the writer's busy seconds.
  double Finish() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    ready_.notify_all();
    thread_.join();
    if (error_) std::rethrow_exception(error_);
    return busy_;
  }

 private:
  void Run() {
    for (;;) {
      FrameJob job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      space_.notify_one();
      const auto t0 = Clock::now();
      try {
        Write(job);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
        queue_.clear();
        space_.notify_all();
        return;
      }
      busy_ += Seconds(t0, Clock::now());
    }
  }

  void Write(const FrameJob& job) {
    const std::string stem = FrameStem(job.index);
    // Measured (sequence_bench, 965 x 400): the Up filter everywhere, and
    // Huffman-only coding for rgb (noisy textures gain little from string
    // matching), take 12 ms a frame against 27 ms for cv::imwrite.
    const PngOptions rgb_png{request_.png_compression, PngFilter::kUp, /*huffman_only=*/true};
    const PngOptions png{request_.png_compression, PngFilter::kUp, false};
    const auto record = [&](const char* key, const std::filesystem::path& file) {
      std::vector<std::uintmax_t>& sizes = sizes_[key];
      HALLWAY_CHECK(static_cast<int>(sizes.size()) == job.index) << "frames out of order";
      sizes.push_back(std::filesystem::file_size(file));
    };
    const std::filesystem::path rgb = dir_ / "rgb" / (stem + ".png"), depth = dir_ / "depth" / (stem + ".png"),
                                tiff = dir_ / "depth" / (stem + ".tiff"), labels = dir_ / "labels" / (stem + ".png"),
                                truth = dir_ / "truth" / (stem + ".json");
    WritePng(rgb, job.image.rgb, rgb_png);
    record("rgb", rgb);
    WritePng(depth, DepthToTum16(job.image.depth), png);
    record("depth", depth);
    if (request_.write_float_depth) {
      WriteImage(tiff, job.image.depth);
      record("depth_float", tiff);
    }
    WritePng(labels, job.image.labels, png);
    record("labels", labels);
    WriteFileAtomically(truth, job.truth_json);
    record("truth", truth);
  }

  std::filesystem::path dir_;
  const SequenceRequest& request_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<FrameJob> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  double busy_ = 0.0;
  std::map<std::string, std::vector<std::uintmax_t>> sizes_;  // written by the writer thread only, read after Finish
  std::thread thread_;
};

// A text file built in memory and written whole at Close (WriteFileAtomically).
class TextFile {
 public:
  TextFile(const std::filesystem::path& file, const std::string& header) : file_(file), text_(header) {}
  void Line(const std::string& s) { text_ += s, text_ += '\n'; }
  // Writes the file; returns its size in bytes.
  std::uintmax_t Close() {
    WriteFileAtomically(file_, text_);
    return text_.size();
  }

 private:
  std::filesystem::path file_;
  std::string text_;
};

// What a sequence folder may hold (docs/sequence-format.md): what --force
// removes, and nothing else.
bool IsSequenceEntry(const std::filesystem::path& entry) {
  static const char* const kNames[] = {"rgb", "depth", "labels", "truth", "manifest.json", "camera.json", "world.json", "groundtruth.txt",
                                       "pose.txt", "odometry.txt", "rgb.txt", "depth.txt"};
  const std::string name = entry.filename().string();
  for (const char* n : kNames)
    if (name == n) return true;
  return entry.extension() == ".tmp";
}

// An empty (or new) out_dir, or, with `replace`, one whose sequence has
// been removed: the manifest first, so that an interrupted removal never
// leaves a folder that reads as a sequence.
void PrepareOutputFolder(const std::filesystem::path& out_dir, bool replace) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(out_dir, ec)) return;
  if (!fs::is_directory(out_dir, ec)) ThrowOutputError(out_dir, "cannot create the folder: a file of that name exists");
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) entries.push_back(e.path());
  if (ec) ThrowOutputError(out_dir, "cannot list the folder: " + ec.message());
  if (entries.empty()) return;
  std::sort(entries.begin(), entries.end());
  if (!replace)
    ThrowOutputError(out_dir, "the folder is not empty (it holds " + Quoted(entries.front().filename().string()) +
                                  "); --force replaces the sequence in it");
  for (const fs::path& e : entries)
    if (!IsSequenceEntry(e))
      ThrowOutputError(out_dir, "holds " + Quoted(e.filename().string()) + ", which is not part of a sequence: --force removes only a sequence");
  fs::remove(out_dir / "manifest.json", ec);
  if (ec) ThrowOutputError(out_dir / "manifest.json", "cannot remove: " + ec.message());
  for (const fs::path& e : entries) {
    fs::remove_all(e, ec);
    if (ec) ThrowOutputError(e, "cannot remove: " + ec.message());
  }
}

}  // namespace

std::string SequenceSummary::OneLine() const {
  std::map<OpportunityType, int> counts;
  for (const Opportunity& o : final_aos.opportunities) ++counts[o.type];
  std::string types;
  for (const auto& [type, n] : counts) types += (types.empty() ? "" : ", ") + std::to_string(n) + " " + ToString(type);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d frames (%g Hz, %.1f s of wall clock), route %s, %d/%d walls observed, final truth AOS: %zu opportunities (%s), %s",
                frames, fps, seconds_total, route.c_str(), observed_walls, truth_walls, final_aos.opportunities.size(), types.c_str(),
                final_aos.AtPlace() ? "at a place" : "on a path");
  return buf;
}

// The folder, its text files and the writer thread of one sequence.
class SequenceFolderSink::Impl {
 public:
  Impl(const World& world, const SequenceRequest& request, const FrameSource& source, const std::filesystem::path& out_dir)
      : world_(world),
        request_(request),
        source_(source),
        out_dir_(out_dir),
        groundtruth_(out_dir / "groundtruth.txt", "# ground truth trajectory: T_world_camera of each frame\n# timestamp tx ty tz qx qy qz qw\n"),
        poses_(out_dir / "pose.txt", "# robot pose on the map of each frame (T_world_robot)\n# id x y theta\n"),
        rgb_list_(out_dir / "rgb.txt", "# color images\n# timestamp filename\n"),
        depth_list_(out_dir / "depth.txt", "# depth maps (16-bit PNG, metres x 5000)\n# timestamp filename\n") {
    PrepareOutputFolder(out_dir, request.replace);
    for (const char* sub : {"rgb", "depth", "labels", "truth"}) CreateDirectories(out_dir / sub);
    WriteJson("camera.json", CameraJson(request.rig));
    WriteJson("world.json", ToJson(world.spec));
    if (request.noise.odometry_enabled())
      odometry_ = std::make_unique<TextFile>(out_dir / "odometry.txt", "# noisy odometry of the robot (see manifest.json noise)\n# id x y theta\n");
    writer_ = std::make_unique<FrameWriter>(out_dir, request_);
  }

  void Consume(const SimFrame& f) {
    HALLWAY_CHECK(f.index == frames_) << "frames out of order";
    ++frames_;
    FrameJob job;
    job.index = f.index;
    job.image = f.image;  // cv::Mat shares the pixels; the source never touches a frame it handed out
    job.truth_json = DumpJson(ToJson(f.truth));
    truth_digests_.push_back(ContentDigest(job.truth_json));  // binds the file to this sequence (SequenceReader::ReadTruth)
    final_aos_ = f.truth.aos;
    observed_walls_ = static_cast<int>(f.truth.psm.walls.size());
    const std::string stem = FrameStem(f.index);
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6f", f.t);
    groundtruth_.Line(TumLine(f.t, f.T_world_camera));
    poses_.Line(PoseLine(f.index, f.T_world_robot));
    rgb_list_.Line(std::string(stamp) + " rgb/" + stem + ".png");
    depth_list_.Line(std::string(stamp) + " depth/" + stem + ".png");
    if (odometry_) {
      HALLWAY_CHECK(f.odometry.has_value()) << "odometry enabled but the frame has none";
      odometry_->Line(PoseLine(f.index, *f.odometry));
    }
    seconds_wait_ += writer_->Push(std::move(job));
  }

  SequenceSummary Finish() {
    HALLWAY_CHECK(!finished_) << "SequenceFolderSink::Finish called twice";
    finished_ = true;
    SequenceSummary summary;
    summary.fps = request_.trajectory.fps;
    summary.route = source_.route().ToString();
    summary.truth_walls = static_cast<int>(world_.truth.walls.size());
    summary.final_aos = final_aos_;
    summary.observed_walls = observed_walls_;
    summary.seconds_wait = seconds_wait_;
    summary.seconds_encode = writer_->Finish();
    file_bytes_["groundtruth.txt"] = groundtruth_.Close();
    file_bytes_["pose.txt"] = poses_.Close();
    file_bytes_["rgb.txt"] = rgb_list_.Close();
    file_bytes_["depth.txt"] = depth_list_.Close();
    if (odometry_) file_bytes_["odometry.txt"] = odometry_->Close();
    const int n = frames_;
    const Trajectory& traj = source_.trajectory();
    summary.frames = n;
    summary.seconds_render = source_.seconds_render();
    summary.seconds_truth = source_.seconds_truth();
    summary.seconds_total = source_.seconds_since_start();

    Json manifest = {{"schema", kSequenceSchema},
                     {"hallway_version", kVersion},
                     {"frames", n},
                     {"fps", request_.trajectory.fps},
                     {"duration", n > 0 ? traj.frames()[static_cast<std::size_t>(n - 1)].t : 0.0},
                     {"renderer", source_.renderer_name()},
                     {"world", {{"layout", world_.spec.layout}, {"seed", world_.spec.seed}}},
                     {"parameters", ToJson(request_)},  // every option (sim/sequence_request_json.h)
                     {"route_nodes", source_.route().nodes},
                     {"files", {{"rgb", "rgb/NNNNNN.png"}, {"depth", "depth/NNNNNN.png"}, {"labels", "labels/NNNNNN.png"},
                                {"truth", "truth/NNNNNN.json"}, {"groundtruth", "groundtruth.txt"}, {"pose", "pose.txt"},
                                {"camera", "camera.json"}, {"world", "world.json"}}},
                     {"summary", summary.OneLine()}};
    if (request_.write_float_depth) manifest["files"]["depth_float"] = "depth/NNNNNN.tiff";
    if (odometry_) manifest["files"]["odometry"] = "odometry.txt";
    // The sizes of every file, so that a reader can tell a complete sequence
    // from an interrupted or altered one (SequenceReader checks them).
    manifest["file_bytes"] = file_bytes_;
    manifest["frame_bytes"] = writer_->sizes();
    for (const char* key : {"rgb", "depth", "labels", "truth"})
      if (!manifest["frame_bytes"].contains(key)) manifest["frame_bytes"][key] = Json::array();
    if (request_.write_float_depth && !manifest["frame_bytes"].contains("depth_float")) manifest["frame_bytes"]["depth_float"] = Json::array();
    manifest["frame_digests"] = {{"truth", truth_digests_}};
    // Last, whole, by rename: a folder without it is an unfinished sequence.
    WriteJsonFile(out_dir_ / "manifest.json", manifest);
    return summary;
  }

 private:
  void WriteJson(const char* name, const Json& doc) {
    const std::string text = DumpJson(doc);
    WriteFileAtomically(out_dir_ / name, text);
    file_bytes_[name] = text.size();
  }

  const World& world_;
  SequenceRequest request_;
  const FrameSource& source_;
  std::filesystem::path out_dir_;
  std::map<std::string, std::uintmax_t> file_bytes_;  // the files outside the frame folders
  std::vector<std::string> truth_digests_;             // ContentDigest of each truth file, by frame
  TextFile groundtruth_, poses_, rgb_list_, depth_list_;
  std::unique_ptr<TextFile> odometry_;
  std::unique_ptr<FrameWriter> writer_;  // last: its thread stops before the rest goes
  int frames_ = 0;
  int observed_walls_ = 0;
  Aos final_aos_;
  double seconds_wait_ = 0.0;
  bool finished_ = false;
};

SequenceFolderSink::SequenceFolderSink(const World& world, const SequenceRequest& request, const FrameSource& source,
                                       const std::filesystem::path& out_dir)
    : impl_(std::make_unique<Impl>(world, request, source, out_dir)) {}
SequenceFolderSink::~SequenceFolderSink() = default;
void SequenceFolderSink::Consume(const SimFrame& frame) { impl_->Consume(frame); }
SequenceSummary SequenceFolderSink::Finish() { return impl_->Finish(); }

SequenceSummary WriteSequence(const World& world, const SequenceRequest& request, const std::filesystem::path& out_dir) {
  std::string why;
  if (!request.IsValid(&why)) ThrowInputError("sequence", why);
  std::unique_ptr<Renderer> renderer = MakeRenderer(request.backend, world, request.render);
  return WriteSequence(world, request, *renderer, out_dir);
}

SequenceSummary WriteSequence(const World& world, const SequenceRequest& request, Renderer& renderer, const std::filesystem::path& out_dir) {
  FrameSource source(world, request, renderer);
  SequenceFolderSink folder(world, request, source, out_dir);
  DriveFrames(source, {&folder}, request.progress ? "sequence" : nullptr);
  return folder.Finish();
}

SequenceRequest ShortSequenceRequest() {
  SequenceRequest r;
  r.rig.intrinsics = PinholeIntrinsics::FromHorizontalFov(320, 133, 82.0 * 3.14159265358979323846 / 180.0);
  r.progress = false;
  return r;
}

std::string WriteShortSequence(const World& world, const std::filesystem::path& out_dir, int max_frames, SequenceRequest request) {
  request.trajectory.max_frames = max_frames;
  return WriteSequence(world, request, out_dir).OneLine();
}

}  // namespace hallway
