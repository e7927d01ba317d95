#pragma once
// Straight edges of an image: OpenCV's Line Segment Detector (LSD, von Gioi
// et al., cv::createLineSegmentDetector) or the Fast Line Detector of
// opencv_contrib's ximgproc (Lee et al.). docs/engine.md has the comparison
// that chose the default.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/geometry/pose2.h"

namespace hallway {

enum class LineDetector { kLsd, kFld };

struct LineOptions {
  LineDetector detector = LineDetector::kLsd;
  // Segments shorter than this (pixels at 965 wide) are dropped.
  double min_length_px = 14.0;
  bool IsValid(std::string* why) const;
};

struct ImageSegment {
  Vec2 a = Vec2::Zero();  // image coordinates (pixel centres at col + 0.5)
  Vec2 b = Vec2::Zero();
  double length() const { return (b - a).norm(); }
};

// The line segments of a CV_8UC1 image.
std::vector<ImageSegment> DetectLineSegments(const cv::Mat& gray, const LineOptions& options = {});

const char* ToString(LineDetector detector);

}  // namespace hallway
