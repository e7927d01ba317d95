#include "engine/viz/label_placer.h"

#include <gtest/gtest.h>

namespace hallway {
namespace {

TEST(LabelPlacer, LabelsAtOneAnchorNeverOverlapAndStayInside) {
  LabelPlacer placer({200, 120});
  const cv::Rect robot(95, 55, 10, 10);
  placer.Block(robot);
  int placed = 0;
  for (int i = 0; i < 40; ++i) placed += placer.Place({24, 12}, {100, 60}).has_value();
  EXPECT_GT(placed, 10);
  const auto& r = placer.placed();
  EXPECT_EQ(static_cast<int>(r.size()), placed);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ((r[i] & robot).area(), 0);
    EXPECT_GE(r[i].x, 0);
    EXPECT_GE(r[i].y, 0);
    EXPECT_LE(r[i].x + r[i].width, 200);
    EXPECT_LE(r[i].y + r[i].height, 120);
    for (std::size_t j = i + 1; j < r.size(); ++j) EXPECT_EQ((r[i] & r[j]).area(), 0) << i << " " << j;
  }
}

TEST(LabelPlacer, FreeAnchorIsTakenAsIsAndAFullCanvasRefuses) {
  LabelPlacer placer({40, 20});
  const auto first = placer.Place({20, 10}, {20, 10});
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(*first, cv::Rect(10, 5, 20, 10));
  placer.Block({0, 0, 40, 20});
  EXPECT_FALSE(placer.Place({20, 10}, {20, 10}).has_value());
}

TEST(LabelPlacer, PutLabelDrawsOnlyWhenPlaced) {
  cv::Mat img(30, 60, CV_8UC3, cv::Scalar(0, 0, 0));
  LabelPlacer placer(img.size());
  EXPECT_TRUE(PutLabel(img, placer, "12+", {30, 15}, 0.4, cv::Scalar(0, 0, 255)));
  EXPECT_GT(cv::countNonZero(img.reshape(1)), 0);
  placer.Block({0, 0, 60, 30});
  const cv::Mat before = img.clone();
  EXPECT_FALSE(PutLabel(img, placer, "7-", {30, 15}, 0.4, cv::Scalar(0, 0, 255)));
  EXPECT_EQ(cv::norm(img, before, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace hallway
