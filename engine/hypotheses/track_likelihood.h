#pragma once
// How well a PSM explains the 2-D motion of tracked points (the test of the
// hypotheses in [22]): a track seen at an earlier frame k and now at frame t
// is back-projected from its pixel at k onto the surface that pixel sees
// under the PSM (the ground or a wall; engine/geometry/psm_ray_caster.h),
// moved with the known camera motion from k to t, and reprojected; the
// error to where the track is now is scored by a robust mixture
//     p(e) = w N(e; 0, sigma^2 I) + (1 - w) / (image area).
// A pixel that sees nothing the PSM models (above the horizon where no wall
// is, the ceiling, beyond the range) may see a surface beyond the range of
// the boundary evidence: it scores the inlier term marginalised over every
// depth from that range on (a uniform along the reprojected ray) plus the
// outlier term, so no hypothesis wins by explaining less, nor by putting a
// wall in front of what lies beyond where the motion cannot tell depths
// apart (near the focus of expansion).

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "engine/geometry/camera.h"
#include "engine/geometry/psm_ray_caster.h"
#include "engine/model/psm.h"
#include "engine/vision/point_tracker.h"

namespace hallway {

struct LikelihoodOptions {
  // Track noise (pixels at 965 wide).
  double sigma_px = 1.0;
  // Weight of the inlier term of the mixture.
  double inlier_weight = 0.6;
  // Frames between the two observations compared (the track's oldest
  // within this many frames is used; younger tracks wait).
  int frame_gap = 4;
  // Each frame's log-likelihood is multiplied by this (tracks overlap
  // from frame to frame, so their evidence is not independent).
  double tempering = 0.25;
  // The filter weighs only tracks whose ray at the earlier frame descends
  // below the horizon by at least this angle (rad). Above the horizon a point
  // may lie on the ceiling, which the PSM does not model: a wall put through
  // a ceiling point explains its motion exactly, so a floor-tile line at the
  // distance of a row of ceiling-tile corners would win as a wall. Below the
  // horizon every point is on the ground or on a wall. -pi/2 weighs all,
  // the default: weighing only points below the horizon (0) lost more
  // walls that only points above it support than it refuted floor lines
  // (all else as now but min_evidence_frames 4: defaults PSM 16.2% vs
  // 24.8%, AOS 51.9% vs 52.8%; development set PSM 4.8% vs 5.5%, AOS 42.6%
  // vs 49.6%).
  double min_depression = -1.5707963267948966;
  // A pixel that sees nothing the PSM models may see a surface beyond the
  // boundary evidence's range (a corridor's end wall past 10 m): when > 0,
  // such a pixel scores the mixture's inlier term marginalised over every
  // depth from this range (m, along the ray) to infinity, uniformly along
  // the reprojected ray, instead of the outlier term alone. A wall put in
  // front of what lies beyond then wins only where the tracks' motion tells
  // its depth from "farther than the range" (away from the focus of
  // expansion), not wherever its Gaussian beats the outlier term. 0: the
  // outlier term alone. 10 m, the boundary evidence's range
  // (boundary.max_range), where the map stops knowing what is there.
  // Measured, 0 / 6 / 10 / 15 m (the 9,141 frames at 482; 965 defaults; 14
  // sampled and 28 held-out worlds at 965; PSM / AOS): 25.0 / 76.0, 40.2 /
  // 87.3, 45.8 / 83.8, 33.6 / 78.9; 27.1 / 82.8, 37.0 / 85.8, 44.3 / 86.8,
  // 31.1 / 81.5; 29.0 / 80.8, 41.5 / 86.7, 47.7 / 86.6, 35.2 / 81.3; 28.5
  // / 80.1, 43.0 / 88.7, 47.4 / 86.1, 35.0 / 81.5 (docs/engine.md).
  double unmodeled_min_range = 10.0;
  bool IsValid(std::string* why) const;
};

// A track's two observations and the camera poses at both.
struct TrackPair {
  Vec2 uv_before = Vec2::Zero();
  Vec2 uv_now = Vec2::Zero();
  int track_id = 0;
};

// The pairs of this frame's tracks that are old enough, with the pose of
// their earlier frame: the earlier frame is the same for all (now - gap),
// so that every pair is scored under one motion.
struct TrackPairs {
  int frame_before = -1;
  Isometry3 T_world_before = Isometry3::Identity();
  Isometry3 T_world_now = Isometry3::Identity();
  std::vector<TrackPair> pairs;
};

// The pairs of frame `frame`: every track seen now and `gap` frames
// before, with the camera poses of both frames from `poses` (frame, pose;
// no pairs when the earlier pose is not there).
TrackPairs PairTracks(const std::vector<Track>& tracks, const std::deque<std::pair<int, Isometry3>>& poses, int frame, int gap);

// The mixture above for one frame's pairs: scores a pair under a PSM (its
// caster), so that a caller weighing many PSMs on overlapping subsets of the
// pairs can score each pair under each PSM once.
class TrackScorer {
 public:
  TrackScorer(const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& options);
  double LogLikelihood(const PsmRayCaster& caster, const TrackPair& pair) const;

 private:
  PinholeIntrinsics K_;
  Isometry3 T_world_before_;
  Isometry3 T_now_world_;
  double UnmodeledLogLikelihood(const TrackPair& pair) const;

  double sigma_ = 1.0;
  double unmodeled_min_range_ = 0.0;
  double inlier_weight_ = 0.6;
  double norm_ = 1.0;
  double outlier_ = 0.0;
  double log_outlier_ = 0.0;
};

// The summed log-likelihood of the pairs under `psm` (before tempering).
double TrackLogLikelihood(const Psm& psm, const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& options);

// Per-pair log-likelihoods (for tests and diagnostics).
std::vector<double> TrackLogLikelihoods(const Psm& psm, const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& options);

}  // namespace hallway
