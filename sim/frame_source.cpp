#include "sim/frame_source.h"

#include <cstdio>

#include "engine/core/error.h"

namespace hallway {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// Averages sub-frame renders into the centre frame's rgb.
void ApplyMotionBlur(Renderer& renderer, const SequenceRequest& r, const Trajectory& traj, double t, RenderedImage* image) {
  const int n = r.noise.blur_samples;
  if (n <= 1) return;
  cv::Mat sum;
  image->rgb.convertTo(sum, CV_32FC3);
  const double exposure = r.noise.shutter / traj.fps();
  for (int k = 0; k < n - 1; ++k) {
    // Sub-frame times spread evenly over the exposure, skipping the centre.
    const double dt = exposure * ((k + 0.5) / (n - 1) - 0.5);
    const RenderedImage sub = renderer.Render(r.rig.intrinsics, r.rig.CameraPose(traj.PoseAt(t + dt)));
    cv::Mat f;
    sub.rgb.convertTo(f, CV_32FC3);
    sum += f;
  }
  sum.convertTo(image->rgb, CV_8UC3, 1.0 / n);
}

const SequenceRequest& Checked(const SequenceRequest& request) {
  std::string why;
  if (!request.IsValid(&why)) ThrowInputError("sequence", why);
  return request;
}

}  // namespace

FrameSource::FrameSource(const World& world, const SequenceRequest& request, Renderer& renderer)
    : request_(Checked(request)),
      renderer_(renderer),
      start_(Clock::now()),
      route_(RouteFromText(request.route, world.spec.graph, request.seed, "route")),
      trajectory_(PlanTrajectory(world.spec.graph, route_, request.trajectory)),
      tracker_(world.truth, request.rig.intrinsics, request.truth),
      odometry_(request.noise, request.seed) {
  CheckInFreeSpace(trajectory_, world.free_space, route_, request.trajectory.margin);
}

double FrameSource::seconds_since_start() const { return Seconds(start_, Clock::now()); }

SimFrame FrameSource::Next() {
  HALLWAY_CHECK(!done()) << "FrameSource::Next after the last frame";
  const int i = next_++;
  const TimedPose& f = trajectory_.frames()[static_cast<std::size_t>(i)];
  SimFrame frame;
  frame.index = i;
  frame.t = f.t;
  frame.T_world_robot = f.pose;
  frame.T_world_camera = request_.rig.CameraPose(f.pose);
  const auto t0 = Clock::now();
  frame.image = renderer_.Render(request_.rig.intrinsics, frame.T_world_camera);
  ApplyMotionBlur(renderer_, request_, trajectory_, f.t, &frame.image);
  AddImageNoise(&frame.image.rgb, request_.noise.image_sigma, Rng(request_.seed, Stream::kImageNoise).Fork(static_cast<std::uint64_t>(i)));
  const auto t1 = Clock::now();
  seconds_render_ += Seconds(t0, t1);
  frame.truth = tracker_.Step(i, f.pose, frame.T_world_camera);
  seconds_truth_ += Seconds(t1, Clock::now());
  if (request_.noise.odometry_enabled()) frame.odometry = odometry_.Next(i, f.pose);
  return frame;
}

std::vector<double> DriveFrames(FrameSource& source, const std::vector<FrameConsumer*>& consumers, const char* progress) {
  const auto t_start = Clock::now();
  const int n = source.size();
  std::vector<double> seconds(consumers.size(), 0.0);
  int next_report = 1;
  while (!source.done()) {
    const SimFrame frame = source.Next();
    for (std::size_t k = 0; k < consumers.size(); ++k) {
      const auto t0 = Clock::now();
      consumers[k]->Consume(frame);
      seconds[k] += Seconds(t0, Clock::now());
    }
    const int done = frame.index + 1;
    if (progress && done * 10 >= next_report * n) {
      std::fprintf(stderr, "%s: %d/%d frames (%d%%), %.1f frames/s\n", progress, done, n, done * 100 / n, done / Seconds(t_start, Clock::now()));
      while (done * 10 >= next_report * n) ++next_report;
    }
  }
  return seconds;
}

}  // namespace hallway
