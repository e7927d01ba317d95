#include "engine/estimator/psm_estimator.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"

namespace hallway {

const char* ToString(EstimatorState state) {
  switch (state) {
    case EstimatorState::kOk: return "ok";
    case EstimatorState::kNoModelYet: return "no_model_yet";
    case EstimatorState::kBadFrame: return "bad_frame";
  }
  return "?";
}

namespace {

const EngineOptions& Checked(const EngineOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("engine options", why);
  return o;
}

// The image reduced to `width` by area averaging, and the intrinsics of the
// reduced image (continuous pixel coordinates: the top-left corner is 0, 0).
std::pair<cv::Mat, PinholeIntrinsics> Reduce(const cv::Mat& gray, const PinholeIntrinsics& K, int width) {
  PinholeIntrinsics r = K;
  r.width = width;
  r.height = std::max(1, static_cast<int>(std::lround(static_cast<double>(K.height) * width / K.width)));
  const double sx = static_cast<double>(r.width) / K.width, sy = static_cast<double>(r.height) / K.height;
  r.fx *= sx;
  r.cx *= sx;
  r.fy *= sy;
  r.cy *= sy;
  cv::Mat out;
  cv::resize(gray, out, cv::Size(r.width, r.height), 0, 0, cv::INTER_AREA);
  return {out, r};
}

class Stopwatch {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// The builder's options, with the range walls are seen within (its "what
// lies behind" test) taken from the boundary stage.
PsmBuilderOptions BuilderOptions(const EngineOptions& options) {
  PsmBuilderOptions builder = options.builder;
  builder.range = options.boundary.max_range;
  return builder;
}

}  // namespace

PsmEstimator::PsmEstimator(const EngineOptions& options)
    : options_(Checked(options)),
      tracker_(options.tracker),
      map_(options.boundary_map),
      filter_(options.filter, BuilderOptions(options), options.likelihood) {}

Estimate PsmEstimator::Step(const EngineFrame& frame) {
  Estimate e;
  e.frame = frame.index;
  e.t = frame.t;
  PinholeIntrinsics K = frame.K;
  if (frame.image.empty() || frame.image.cols != K.width || frame.image.rows != K.height ||
      (frame.image.type() != CV_8UC3 && frame.image.type() != CV_8UC1)) {
    e.state = EstimatorState::kBadFrame;
    e.message = "frame " + std::to_string(frame.index) + ": image missing or not " + std::to_string(K.width) + " x " +
                std::to_string(K.height) + " 8-bit";
    e.psm = filter_.BestPsm();
    e.aos = ExtractAos(e.psm, frame.T_world_robot, options_.aos);
    return e;
  }
  Stopwatch clock;
  cv::Mat gray;
  if (frame.image.type() == CV_8UC3)
    cv::cvtColor(frame.image, gray, cv::COLOR_BGR2GRAY);
  else
    gray = frame.image;
  if (gray.cols > options_.input.max_width) {
    const auto [reduced, K_reduced] = Reduce(gray, frame.K, options_.input.max_width);
    gray = reduced;
    K = K_reduced;
  }
  poses_.emplace_back(frame.index, frame.T_world_camera);
  while (static_cast<int>(poses_.size()) > options_.tracker.history + 1) poses_.pop_front();

  // 1. Features.
  e.tracks = static_cast<int>(tracker_.Update(frame.index, gray).size());
  e.times.tracking_ms = clock.Lap();
  const std::vector<ImageSegment> segments = DetectLineSegments(gray, options_.lines, static_cast<double>(frame.K.width) / K.width);
  e.segments = static_cast<int>(segments.size());
  e.times.lines_ms = clock.Lap();
  // 2. Boundary evidence, merged into the map.
  FrameBoundaries boundaries = ExtractBoundaries(segments, K, frame.T_world_camera, options_.boundary);
  MarkSurfaces(gray, K, options_.boundary, boundaries);
  const auto merges = map_.Add(frame.index, boundaries, K.width / 965.0);
  e.boundary_candidates = static_cast<int>(boundaries.candidates.size());
  e.clusters = static_cast<int>(map_.clusters().size());
  e.times.boundaries_ms = clock.Lap();
  // 3.-5. Hypotheses, likelihood, filter.
  filter_.Step(map_, merges, K, PairTracks(tracker_.tracks(), poses_, frame.index, options_.likelihood.frame_gap), boundaries.camera);
  e.times.filter_ms = clock.Lap();
  // 6. The MAP PSM and the star.
  e.psm = filter_.BestPsm();
  e.aos = ExtractAos(e.psm, frame.T_world_robot, options_.aos);
  e.times.aos_ms = clock.Lap();

  const std::vector<double> p = filter_.Probabilities();
  e.slots = filter_.slots();
  e.alternatives = filter_.alternatives();
  e.hypotheses = static_cast<int>(filter_.hypotheses().size());
  e.map_probability = p.front();
  for (std::size_t i = 0; i < filter_.hypotheses().size(); ++i) {
    const Hypothesis& h = filter_.hypotheses()[i];
    e.top.push_back({h.flipped_cluster, h.log_posterior, p[i], h.walls});
  }
  e.hypothesis_set = filter_.HypothesisSet(map_);
  e.state = e.psm.walls.empty() ? EstimatorState::kNoModelYet : EstimatorState::kOk;
  return e;
}

}  // namespace hallway
