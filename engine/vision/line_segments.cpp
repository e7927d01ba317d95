#include "engine/vision/line_segments.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/fast_line_detector.hpp>

namespace hallway {

bool LineOptions::IsValid(std::string* why) const {
  if (!(min_length_px >= 1 && std::isfinite(min_length_px))) {
    if (why) *why = "lines.min_length_px must be >= 1";
    return false;
  }
  if (!(lsd_scale > 0 && lsd_scale <= 1) || !(lsd_sigma_scale > 0 && lsd_sigma_scale <= 10)) {
    if (why) *why = "lines.lsd_scale must be in (0, 1] and lines.lsd_sigma_scale in (0, 10]";
    return false;
  }
  return true;
}

const char* ToString(LineDetector detector) { return detector == LineDetector::kLsd ? "lsd" : "fld"; }

std::vector<ImageSegment> DetectLineSegments(const cv::Mat& gray, const LineOptions& options, double reduced_by) {
  const double min_length = options.min_length_px * gray.cols / 965.0;
  std::vector<cv::Vec4f> raw;
  if (options.detector == LineDetector::kLsd) {
    cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD, std::min(1.0, options.lsd_scale * std::max(1.0, reduced_by)), options.lsd_sigma_scale);
    lsd->detect(gray, raw);
  } else {
    cv::Ptr<cv::ximgproc::FastLineDetector> fld =
        cv::ximgproc::createFastLineDetector(static_cast<int>(std::lround(min_length)), 1.41421356f, 50.0, 50.0, 3, true);
    fld->detect(gray, raw);
  }
  std::vector<ImageSegment> out;
  out.reserve(raw.size());
  for (const cv::Vec4f& l : raw) {
    // Both detectors put pixel centres at integer coordinates; ours at +0.5.
    ImageSegment s{Vec2(l[0] + 0.5, l[1] + 0.5), Vec2(l[2] + 0.5, l[3] + 0.5)};
    if (s.length() >= min_length) out.push_back(s);
  }
  return out;
}

}  // namespace hallway
