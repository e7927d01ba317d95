#include "engine/vision/side_contrast.h"

#include <gtest/gtest.h>

#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hallway {
namespace {

// A 482 x 200 image: a floor of 20-pixel tiles (each its own shade about
// 120, with pixel noise) below row `foot`, and a wall (grey 180, with the
// same noise) above it; a 1-pixel grout line of grey 70 between the tiles.
cv::Mat Scene(int foot) {
  cv::Mat img(200, 482, CV_8UC1);
  cv::RNG rng(7);
  std::vector<double> shade(40 * 40);
  for (double& s : shade) s = rng.uniform(105.0, 135.0);
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const double base = r < foot ? 180.0 : ((r - foot) % 20 == 0 || c % 20 == 0) ? 70.0 : shade[((r - foot) / 20) * 40 + c / 20];
      img.at<unsigned char>(r, c) = cv::saturate_cast<unsigned char>(base + rng.gaussian(6.0));
    }
  return img;
}

// A grout line has tiles of the same floor on both sides; the foot of the
// wall has the floor on one side and the wall on the other.
TEST(EngineSideContrast, AFloorJointLooksAlikeOnBothSidesAWallsFootDoesNot) {
  const cv::Mat img = Scene(100);
  const std::optional<double> joint = SideContrast(img, {{50.5, 160.5}, {400.5, 160.5}});
  const std::optional<double> foot = SideContrast(img, {{50.5, 100.0}, {400.5, 100.0}});
  ASSERT_TRUE(joint && foot);
  EXPECT_LT(*joint, 0.3);
  EXPECT_GT(*foot, 10.0);
  // Across the grout line running down the image (column 240) too.
  const std::optional<double> down = SideContrast(img, {{240.5, 110.5}, {240.5, 190.5}});
  ASSERT_TRUE(down);
  EXPECT_LT(*down, 1.0) << "tiles of different shades either side";
}

TEST(EngineSideContrast, StripsOutsideTheImageGiveNoContrast) {
  const cv::Mat img = Scene(100);
  EXPECT_FALSE(SideContrast(img, {{50.5, 199.5}, {400.5, 199.5}}).has_value()) << "one strip lies below the lower edge";
  EXPECT_FALSE(SideContrast(cv::Mat(), {{50.5, 99.5}, {400.5, 99.5}}).has_value());
  EXPECT_FALSE(SideContrast(img, {{50.5, 99.5}, {50.5, 99.5}}).has_value()) << "a segment of no length";
  EXPECT_FALSE(SideContrast(img, {{50.5, 99.5}, {std::numeric_limits<double>::infinity(), 99.5}}).has_value());
}

}  // namespace
}  // namespace hallway
