#pragma once
// The frame loop of a simulated sequence, split from what consumes it.
//
// FrameSource produces the frames of one drive: it plans the route and
// trajectory over the world's layout graph and, frame by frame, renders
// the view (motion blur and image noise applied), integrates the noisy
// odometry and computes the frame's truth. A FrameConsumer takes each
// frame in order: the sequence folder on disk (SequenceFolderSink,
// sim/sequence_writer.h) is one, the engine scored in memory
// (tools/run/engine_feed.h) another. DriveFrames runs the loop.
//
//   FrameSource source(world, request, renderer);
//   SequenceFolderSink disk(world, request, source, out_dir);
//   EngineScorer engine(...);
//   DriveFrames(source, {&disk, &engine});
//
// The source holds no frame after handing it out (memory stays bounded),
// and the same world and request give the same frames on every run.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "renderer/renderer.h"
#include "sim/frame_truth.h"
#include "sim/route.h"
#include "sim/sequence_request.h"
#include "sim/trajectory.h"
#include "worlds/world.h"

namespace hallway {

// One frame of the loop: everything the simulator knows of it.
struct SimFrame {
  int index = 0;
  double t = 0.0;  // seconds since the first frame
  Pose2 T_world_robot;
  Isometry3 T_world_camera = Isometry3::Identity();
  std::optional<Pose2> odometry;  // the noisy odometry pose, when NoiseOptions enable it
  RenderedImage image;            // rgb (blurred, noisy as requested), exact depth and labels
  FrameTruth truth;               // what has been observed up to this frame
};

class FrameSource {
 public:
  // Plans the route and trajectory and checks them against the free space.
  // Throws InputError for invalid options or a bad route (NoRouteError when
  // the graph has none). `world` and `renderer` must outlive the source
  // (the request is copied).
  FrameSource(const World& world, const SequenceRequest& request, Renderer& renderer);

  int size() const { return static_cast<int>(trajectory_.frames().size()); }
  // The index of the frame Next() gives (size() when the drive is over).
  int next_index() const { return next_; }
  bool done() const { return next_ >= size(); }
  // The next frame; a precondition is !done().
  SimFrame Next();

  const SequenceRequest& request() const { return request_; }
  const Route& route() const { return route_; }
  const Trajectory& trajectory() const { return trajectory_; }
  std::string renderer_name() const { return std::string(renderer_.name()); }
  // Seconds spent in the renderer and in the truth so far, and since construction.
  double seconds_render() const { return seconds_render_; }
  double seconds_truth() const { return seconds_truth_; }
  double seconds_since_start() const;

 private:
  SequenceRequest request_;
  Renderer& renderer_;
  std::chrono::steady_clock::time_point start_;
  Route route_;
  Trajectory trajectory_;
  TruthTracker tracker_;
  NoisyOdometry odometry_;
  int next_ = 0;
  double seconds_render_ = 0.0, seconds_truth_ = 0.0;
};

// What takes the frames of a drive, in order.
class FrameConsumer {
 public:
  virtual ~FrameConsumer() = default;
  virtual void Consume(const SimFrame& frame) = 0;
};

// Hands every remaining frame of `source` to each consumer, in the order
// given; returns the seconds each consumer spent in Consume. With a
// `progress` label, a line on stderr every 10% of the frames
// ("LABEL: 12/120 frames (10%), 30.2 frames/s").
std::vector<double> DriveFrames(FrameSource& source, const std::vector<FrameConsumer*>& consumers, const char* progress = nullptr);

}  // namespace hallway
