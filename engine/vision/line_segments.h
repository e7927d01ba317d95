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
  // LSD's Gaussian subsampling of the frame as the camera gave it (its
  // `scale`, in (0, 1]: LSD's remedy for aliasing and quantisation) and the
  // blur that goes with it (`sigma_scale`: sigma = sigma_scale / scale
  // pixels). A frame the input stage already reduced by area averaging by
  // a factor f is subsampled by LSD only by min(1, lsd_scale f) more: the
  // averaging has removed the aliasing, and LSD's blur on top of it loses
  // the faint far feet of walls (docs/engine.md, "LSD's subsampling").
  double lsd_scale = 0.8;
  double lsd_sigma_scale = 0.6;
  bool IsValid(std::string* why) const;
};

struct ImageSegment {
  Vec2 a = Vec2::Zero();  // image coordinates (pixel centres at col + 0.5)
  Vec2 b = Vec2::Zero();
  double length() const { return (b - a).norm(); }
};

// The line segments of a CV_8UC1 image, which is the camera's frame reduced
// by area averaging by `reduced_by` (>= 1; 1: the frame as it came).
std::vector<ImageSegment> DetectLineSegments(const cv::Mat& gray, const LineOptions& options = {}, double reduced_by = 1.0);

const char* ToString(LineDetector detector);

}  // namespace hallway
