#pragma once
// How closely two renders of the same view agree: the parity measure of the
// two backends (tests, `hallway bench render`, docs/renderer.md).

#include "renderer/renderer.h"

namespace hallway {

struct RenderAgreement {
  long pixels = 0;
  double label_agreement = 0.0;   // fraction of pixels with equal labels
  double max_depth_diff = 0.0;    // metres, over pixels whose labels agree (and hit something)
  double mean_rgb_diff = 0.0;     // mean |a - b| over channels of label-agreeing pixels (8-bit levels)
  double rgb_diff_p99 = 0.0;      // 99th percentile of the per-pixel max channel difference
  int max_rgb_diff = 0;           // largest channel difference over label-agreeing pixels
  double rgb_exact = 0.0;         // fraction of label-agreeing pixels with identical rgb
};

// Both images must have the same size (HALLWAY_CHECK).
RenderAgreement CompareRenders(const RenderedImage& a, const RenderedImage& b);

// True when every byte of rgb, depth and labels is equal.
bool IdenticalRenders(const RenderedImage& a, const RenderedImage& b);

}  // namespace hallway
