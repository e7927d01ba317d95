#pragma once
// How differently the image looks on the two sides of a line segment.
//
// A ground-wall boundary separates two surfaces, the floor below it and the
// wall (or its baseboard) above, which differ in material and in how the
// light falls on them; a line drawn on one surface (floor-tile grout, a
// seam, the floor seen on across an opening) has the same surface on both
// sides. The contrast is the squared difference of the mean grey levels of
// two strips beside the segment, one on each side, over the sum of their
// variances (plus a floor for flat surfaces): a Fisher ratio, so a textured
// floor's tiles look alike whatever their texture, and noise lowers it.
// Measured on the engine's walls in frames 0, 3, 6 and 9 of the 49 streams
// at 482 (the labels only sorted them): lines with the floor on both sides
// have a median of 0.17 (9 in 10 under 0.55), floor-wall boundaries a
// median of 6.9 (9 in 10 over 2.1).

#include <optional>

#include <opencv2/core.hpp>

#include "engine/vision/line_segments.h"

namespace hallway {

struct SideStrips {
  // Each strip lies from near_px to far_px (pixels, at the image's own size)
  // off the segment, perpendicular to it.
  double near_px = 2.0;
  double far_px = 4.0;
  // Fewer samples than this inside the image on either side: no contrast.
  int min_samples = 8;
};

// The grey levels of one strip: their mean and variance.
struct StripLevels {
  double mean = 0.0;
  double variance = 0.0;
};

// The strips on the two sides of a segment: the upper one (towards the
// image's top) and the lower one.
struct SegmentSides {
  StripLevels upper;
  StripLevels lower;
};

// The strips beside `segment` in a CV_8UC1 image, or nothing when either
// has too few pixels inside the image.
std::optional<SegmentSides> MeasureSides(const cv::Mat& gray, const ImageSegment& segment, const SideStrips& strips = {});

// How differently two strips look: the squared difference of their means
// over the sum of their variances, plus a floor of 4 (a flat surface's
// levels still differ by rounding and shading by about 2).
double Contrast(const StripLevels& a, const StripLevels& b);

// The contrast across `segment` (its upper strip against its lower).
std::optional<double> SideContrast(const cv::Mat& gray, const ImageSegment& segment, const SideStrips& strips = {});

}  // namespace hallway
