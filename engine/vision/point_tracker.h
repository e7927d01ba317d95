#pragma once
// Point tracks across frames: corners (Shi-Tomasi, cv::goodFeaturesToTrack)
// followed by pyramidal Lucas-Kanade (cv::calcOpticalFlowPyrLK). A track
// survives a frame only when tracking it back lands within
// max_forward_backward_px of where it started (the forward-backward check);
// new corners top the set up, away from living tracks, when it runs low.
//
// Sizes in pixels are given for the 965-pixel-wide default image and scale
// with the image width, so one set of options serves every image size.

#include <deque>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/geometry/pose2.h"

namespace hallway {

struct TrackerOptions {
  // Corners kept alive at most; topped up when fewer than `refill_fraction` of it live.
  int max_tracks = 400;
  double refill_fraction = 0.8;
  // Shi-Tomasi quality relative to the frame's best corner.
  double quality_level = 0.005;
  // Least distance between corners (pixels at 965 wide).
  double min_distance_px = 12.0;
  // Lucas-Kanade window side (pixels at 965 wide, made odd) and pyramid levels above the image.
  double window_px = 21.0;
  int pyramid_levels = 3;
  // Lucas-Kanade drops a point whose window's gradient matrix has a smaller
  // least eigenvalue (per pixel, normalised as OpenCV does): flat or
  // edge-only windows slide.
  double min_eigenvalue = 1e-3;
  // Largest forward-backward error (pixels at 965 wide).
  double max_forward_backward_px = 0.7;
  // Observations kept per track (the likelihood looks this far back).
  int history = 8;
  bool IsValid(std::string* why) const;
};

struct TrackObservation {
  int frame = 0;
  Vec2 uv = Vec2::Zero();  // image coordinates (pixel centres at col + 0.5)
};

struct Track {
  int id = 0;
  std::deque<TrackObservation> history;  // oldest first, the newest at the current frame
  const TrackObservation& newest() const { return history.back(); }
};

class PointTracker {
 public:
  explicit PointTracker(const TrackerOptions& options = {});

  // Tracks the living points into `gray` (CV_8UC1) of frame `frame`, drops
  // the lost ones and tops the set up. Returns the tracks seen in this frame.
  const std::vector<Track>& Update(int frame, const cv::Mat& gray);
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  void TopUp(int frame, const cv::Mat& gray);

  TrackerOptions options_;
  double scale_ = 1.0;  // image width / 965
  std::vector<cv::Mat> previous_pyramid_;
  std::vector<Track> tracks_;
  int next_id_ = 0;
};

}  // namespace hallway
