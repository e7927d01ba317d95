#pragma once
// The engine's facade: PsmEstimator::Step(frame) runs the method of [22]
// as the seed's section 3 uses it, one frame at a time, and returns the
// frame's estimate. Step never throws for bad data: a frame it cannot use
// (an empty image, a size that disagrees with the intrinsics) gives an
// estimate whose state says so, and the model carries over.
//
// Per frame, in order (docs/engine.md maps each to its file):
//  1. features: point tracks (KLT) and line segments (LSD);
//  2. boundary evidence: candidates back-projected to the map, merged into
//     the boundary map;
//  3.-5. hypotheses decided on new clusters, weighed by the track
//     likelihood, merged and pruned (the filter);
//  6. the MAP PSM, and the AOS at the robot's pose (ExtractAos).

#include <chrono>
#include <deque>
#include <string>
#include <vector>

#include "engine/estimator/engine_options.h"
#include "engine/model/aos.h"
#include "engine/vision/frame.h"

namespace hallway {

enum class EstimatorState { kOk, kNoModelYet, kBadFrame };
const char* ToString(EstimatorState state);

struct StageTimes {
  double tracking_ms = 0, lines_ms = 0, boundaries_ms = 0, filter_ms = 0, aos_ms = 0;
  double total_ms() const { return tracking_ms + lines_ms + boundaries_ms + filter_ms + aos_ms; }
};

struct HypothesisSummary {
  int flipped_cluster = -1;  // -1: the MAP; else the rival that changes this cluster's slot
  double log_posterior = 0.0;
  double probability = 0.0;
  std::vector<int> walls;
};

struct Estimate {
  int frame = 0;
  double t = 0.0;
  EstimatorState state = EstimatorState::kNoModelYet;
  std::string message;
  Psm psm;  // the MAP PSM
  Aos aos;  // at the robot's pose
  int slots = 0;         // qualitative choices held
  int alternatives = 0;  // their alternatives in all
  int hypotheses = 0;    // joint hypotheses reported
  double map_probability = 1.0;
  std::vector<HypothesisSummary> top;  // best first
  Psm hypothesis_set;  // every wall some hypothesis near the camera may pick (HypothesisFilter::HypothesisSet)
  int tracks = 0;
  int segments = 0;
  int boundary_candidates = 0;
  int clusters = 0;
  StageTimes times;
};

class PsmEstimator {
 public:
  // Throws InputError for invalid options.
  explicit PsmEstimator(const EngineOptions& options = {});
  Estimate Step(const EngineFrame& frame);

  // The accumulated evidence and the filter, for diagnostics and tests.
  const BoundaryMap& map() const { return map_; }
  const HypothesisFilter& filter() const { return filter_; }

 private:
  EngineOptions options_;
  PointTracker tracker_;
  BoundaryMap map_;
  HypothesisFilter filter_;
  std::deque<std::pair<int, Isometry3>> poses_;  // recent camera poses by frame
};

}  // namespace hallway
