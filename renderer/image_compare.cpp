#include "renderer/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "engine/core/error.h"

namespace hallway {

namespace {
bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  return true;
}
}  // namespace

RenderAgreement CompareRenders(const RenderedImage& a, const RenderedImage& b) {
  HALLWAY_CHECK(a.labels.size() == b.labels.size() && a.rgb.size() == b.rgb.size() && a.depth.size() == b.depth.size()) << "render sizes differ";
  RenderAgreement s;
  s.pixels = static_cast<long>(a.labels.total());
  long agree = 0, exact = 0;
  double rgb_sum = 0.0;
  std::vector<int> hist(256, 0);
  for (int r = 0; r < a.labels.rows; ++r) {
    const auto* la = a.labels.ptr<std::uint16_t>(r);
    const auto* lb = b.labels.ptr<std::uint16_t>(r);
    const auto* da = a.depth.ptr<float>(r);
    const auto* db = b.depth.ptr<float>(r);
    const auto* ca = a.rgb.ptr<std::uint8_t>(r);
    const auto* cb = b.rgb.ptr<std::uint8_t>(r);
    for (int c = 0; c < a.labels.cols; ++c) {
      if (la[c] != lb[c]) continue;
      ++agree;
      if (la[c] != 0) s.max_depth_diff = std::max(s.max_depth_diff, static_cast<double>(std::abs(da[c] - db[c])));
      int m = 0;
      for (int k = 0; k < 3; ++k) {
        const int d = std::abs(static_cast<int>(ca[3 * c + k]) - static_cast<int>(cb[3 * c + k]));
        rgb_sum += d;
        m = std::max(m, d);
      }
      ++hist[m];
      if (m == 0) ++exact;
      s.max_rgb_diff = std::max(s.max_rgb_diff, m);
    }
  }
  s.label_agreement = s.pixels ? static_cast<double>(agree) / s.pixels : 1.0;
  s.mean_rgb_diff = agree ? rgb_sum / (3.0 * agree) : 0.0;
  s.rgb_exact = agree ? static_cast<double>(exact) / agree : 1.0;
  long seen = 0;
  for (int v = 0; v < 256; ++v) {
    seen += hist[v];
    if (seen >= 0.99 * agree) {
      s.rgb_diff_p99 = v;
      break;
    }
  }
  return s;
}

bool IdenticalRenders(const RenderedImage& a, const RenderedImage& b) {
  return SameBytes(a.rgb, b.rgb) && SameBytes(a.depth, b.depth) && SameBytes(a.labels, b.labels);
}

}  // namespace hallway
