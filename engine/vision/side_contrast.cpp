#include "engine/vision/side_contrast.h"

#include <algorithm>
#include <cmath>

namespace hallway {
namespace {

// Running mean and variance of grey levels.
struct Moments {
  int n = 0;
  double sum = 0.0, sum2 = 0.0;
  void Add(double v) {
    ++n;
    sum += v;
    sum2 += v * v;
  }
  double mean() const { return sum / n; }
  double variance() const { return std::max(0.0, sum2 / n - mean() * mean()); }
};

}  // namespace

std::optional<SegmentSides> MeasureSides(const cv::Mat& gray, const ImageSegment& segment, const SideStrips& strips) {
  if (gray.empty() || gray.type() != CV_8UC1) return std::nullopt;
  const double length = segment.length();
  if (!(length > 0 && std::isfinite(length))) return std::nullopt;
  const Vec2 dir = (segment.b - segment.a) / length;
  // The normal towards the image's top (smaller rows).
  Vec2 up(-dir.y(), dir.x());
  if (up.y() > 0) up = -up;
  // A sample every pixel along the segment (at most 64), and every pixel
  // across each strip.
  const int along = std::clamp(static_cast<int>(length), 2, 64);
  const int across = std::max(1, static_cast<int>(std::lround(strips.far_px - strips.near_px)) + 1);
  Moments side[2];  // upper, lower
  for (int i = 0; i < along; ++i) {
    const Vec2 p = segment.a + (length * (i + 0.5) / along) * dir;
    for (int k = 0; k < across; ++k) {
      const double off = across == 1 ? strips.near_px : strips.near_px + (strips.far_px - strips.near_px) * k / (across - 1);
      for (int s = 0; s < 2; ++s) {
        const Vec2 q = p + (s == 0 ? off : -off) * up;
        const int col = static_cast<int>(std::floor(q.x())), row = static_cast<int>(std::floor(q.y()));
        if (col < 0 || row < 0 || col >= gray.cols || row >= gray.rows) continue;
        side[s].Add(gray.at<unsigned char>(row, col));
      }
    }
  }
  if (side[0].n < strips.min_samples || side[1].n < strips.min_samples) return std::nullopt;
  return SegmentSides{{side[0].mean(), side[0].variance()}, {side[1].mean(), side[1].variance()}};
}

double Contrast(const StripLevels& a, const StripLevels& b) {
  constexpr double kFlatVariance = 4.0;
  const double d = a.mean - b.mean;
  return d * d / (a.variance + b.variance + kFlatVariance);
}

std::optional<double> SideContrast(const cv::Mat& gray, const ImageSegment& segment, const SideStrips& strips) {
  const std::optional<SegmentSides> sides = MeasureSides(gray, segment, strips);
  if (!sides) return std::nullopt;
  return Contrast(sides->upper, sides->lower);
}

}  // namespace hallway
