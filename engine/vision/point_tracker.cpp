#include "engine/vision/point_tracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace hallway {

bool TrackerOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_tracks < 1 || max_tracks > 100000) return fail("tracker.max_tracks must be in [1, 100000]");
  if (!(refill_fraction > 0 && refill_fraction <= 1)) return fail("tracker.refill_fraction must be in (0, 1]");
  if (!(quality_level > 0 && quality_level < 1)) return fail("tracker.quality_level must be in (0, 1)");
  if (!(min_distance_px >= 0 && std::isfinite(min_distance_px))) return fail("tracker.min_distance_px must be >= 0");
  if (!(window_px >= 3 && window_px <= 101)) return fail("tracker.window_px must be in [3, 101]");
  if (pyramid_levels < 0 || pyramid_levels > 8) return fail("tracker.pyramid_levels must be in [0, 8]");
  if (!(max_forward_backward_px > 0 && std::isfinite(max_forward_backward_px))) return fail("tracker.max_forward_backward_px must be > 0");
  if (history < 2 || history > 1000) return fail("tracker.history must be in [2, 1000]");
  return true;
}

PointTracker::PointTracker(const TrackerOptions& options) : options_(options) {}

namespace {
int OddWindow(double px) {
  const int w = std::max(5, static_cast<int>(std::lround(px)));
  return w | 1;
}
}  // namespace

const std::vector<Track>& PointTracker::Update(int frame, const cv::Mat& gray) {
  scale_ = gray.cols / 965.0;
  const int window = OddWindow(options_.window_px * scale_);
  std::vector<cv::Mat> pyramid;
  cv::buildOpticalFlowPyramid(gray, pyramid, cv::Size(window, window), options_.pyramid_levels);

  if (!tracks_.empty() && !previous_pyramid_.empty()) {
    std::vector<cv::Point2f> before, after, back;
    before.reserve(tracks_.size());
    // OpenCV's pixel centres are at integer coordinates; ours at +0.5.
    for (const Track& t : tracks_) before.emplace_back(static_cast<float>(t.newest().uv.x() - 0.5), static_cast<float>(t.newest().uv.y() - 0.5));
    std::vector<unsigned char> ok_forward, ok_backward;
    std::vector<float> err;
    const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.03);
    cv::calcOpticalFlowPyrLK(previous_pyramid_, pyramid, before, after, ok_forward, err, cv::Size(window, window),
                             options_.pyramid_levels, criteria, 0, options_.min_eigenvalue);
    back = before;
    cv::calcOpticalFlowPyrLK(pyramid, previous_pyramid_, after, back, ok_backward, err, cv::Size(window, window),
                             options_.pyramid_levels, criteria, cv::OPTFLOW_USE_INITIAL_FLOW, options_.min_eigenvalue);
    const double max_fb = options_.max_forward_backward_px * scale_;
    std::vector<Track> kept;
    kept.reserve(tracks_.size());
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (!ok_forward[i] || !ok_backward[i]) continue;
      const double fb = std::hypot(back[i].x - before[i].x, back[i].y - before[i].y);
      const cv::Point2f& p = after[i];
      if (fb > max_fb || p.x < 0 || p.y < 0 || p.x > gray.cols - 1 || p.y > gray.rows - 1) continue;
      Track t = std::move(tracks_[i]);
      t.history.push_back({frame, Vec2(p.x + 0.5, p.y + 0.5)});
      while (static_cast<int>(t.history.size()) > options_.history) t.history.pop_front();
      kept.push_back(std::move(t));
    }
    tracks_ = std::move(kept);
  } else {
    tracks_.clear();
  }
  if (static_cast<double>(tracks_.size()) < options_.refill_fraction * options_.max_tracks) TopUp(frame, gray);
  previous_pyramid_ = std::move(pyramid);
  return tracks_;
}

void PointTracker::TopUp(int frame, const cv::Mat& gray) {
  const int wanted = options_.max_tracks - static_cast<int>(tracks_.size());
  if (wanted <= 0) return;
  const double min_distance = std::max(1.0, options_.min_distance_px * scale_);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(255));
  for (const Track& t : tracks_)
    cv::circle(mask, cv::Point(static_cast<int>(t.newest().uv.x()), static_cast<int>(t.newest().uv.y())), static_cast<int>(std::ceil(min_distance)),
               cv::Scalar(0), -1);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(gray, corners, wanted, options_.quality_level, min_distance, mask, 3);
  for (const cv::Point2f& c : corners) {
    Track t;
    t.id = next_id_++;
    t.history.push_back({frame, Vec2(c.x + 0.5, c.y + 0.5)});
    tracks_.push_back(std::move(t));
  }
}

}  // namespace hallway
