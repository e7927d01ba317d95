#include "engine/vision/line_segments.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace hallway {
namespace {

// A frame with edges of several contrasts and slopes on a gentle gradient.
cv::Mat Scene() {
  cv::Mat g(200, 482, CV_8UC1);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) g.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(90 + c / 12 + r / 10);
  cv::rectangle(g, {60, 40}, {200, 150}, cv::Scalar(150), cv::FILLED);
  cv::line(g, {10, 170}, {470, 120}, cv::Scalar(110), 2);
  cv::line(g, {260, 20}, {300, 190}, cv::Scalar(60), 3);
  cv::line(g, {320, 60}, {460, 70}, cv::Scalar(104), 1);  // faint
  return g;
}

std::vector<ImageSegment> Lsd(const cv::Mat& g, double scale) {
  std::vector<cv::Vec4f> raw;
  cv::createLineSegmentDetector(cv::LSD_REFINE_STD, scale, 0.6)->detect(g, raw);
  std::vector<ImageSegment> out;
  const double min_length = LineOptions{}.min_length_px * g.cols / 965.0;
  for (const cv::Vec4f& l : raw) {
    ImageSegment s{Vec2(l[0] + 0.5, l[1] + 0.5), Vec2(l[2] + 0.5, l[3] + 0.5)};
    if (s.length() >= min_length) out.push_back(s);
  }
  return out;
}

bool Same(const std::vector<ImageSegment>& a, const std::vector<ImageSegment>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].a != b[i].a || a[i].b != b[i].b) return false;
  return true;
}

// LSD subsamples the frame as the camera gave it to lsd_scale (0.8) against
// aliasing; a frame the input stage reduced by area averaging by f is
// subsampled only by what is left, min(1, 0.8 f): not at all from f = 1.25.
TEST(EngineLineSegments, AReducedFrameIsSubsampledByLsdOnlyForWhatTheReductionLeft) {
  const cv::Mat g = Scene();
  const std::vector<ImageSegment> as_given = DetectLineSegments(g, {}, 1.0);
  ASSERT_GE(as_given.size(), 4u);
  EXPECT_TRUE(Same(as_given, Lsd(g, 0.8)));
  EXPECT_TRUE(Same(DetectLineSegments(g), as_given));  // the default: the frame as it came
  EXPECT_TRUE(Same(DetectLineSegments(g, {}, 1.1), Lsd(g, 0.88)));
  EXPECT_TRUE(Same(DetectLineSegments(g, {}, 2.0), Lsd(g, 1.0)));
  EXPECT_TRUE(Same(DetectLineSegments(g, {}, 1.25), Lsd(g, 1.0)));
  EXPECT_FALSE(Same(DetectLineSegments(g, {}, 2.0), as_given));
}

TEST(EngineLineSegments, OptionsOutsideTheirRangesAreRefusedWithTheirNames) {
  std::string why;
  LineOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.lsd_scale = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("lines.lsd_scale"), std::string::npos);
  o.lsd_scale = 1.2;
  EXPECT_FALSE(o.IsValid(&why));
  o = {};
  o.lsd_sigma_scale = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("lsd_sigma_scale"), std::string::npos);
}

}  // namespace
}  // namespace hallway
