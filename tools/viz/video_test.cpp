// Videos written through OpenCV's FFmpeg writer open with its reader, with
// the frames, size and rate written.
#include "tools/viz/video.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"

namespace hallway::viz {
namespace {

namespace fs = std::filesystem;

class Video : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hallway_video_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A moving bar, so that the frames differ.
  static cv::Mat Frame(int i) {
    cv::Mat m(120, 322, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::rectangle(m, {10 * i, 20, 20, 80}, cv::Scalar(200, 90, 20), cv::FILLED);
    return m;
  }
  fs::path dir_;
};

TEST_F(Video, Mp4OpensWithTheFramesSizeAndRateWritten) {
  int last_progress = 0;
  const VideoInfo written = WriteVideo(dir_ / "run.mp4", 17, 12.5, Frame, [&](int n) { last_progress = n; });
  EXPECT_EQ(last_progress, 17);
  EXPECT_TRUE(written.fourcc == "avc1" || written.fourcc == "mp4v") << written.fourcc;
  const std::optional<VideoInfo> read = ProbeVideo(dir_ / "run.mp4");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->frames, 17);
  EXPECT_EQ(read->size, cv::Size(322, 120));
  EXPECT_NEAR(read->fps, 12.5, 0.01);
}

TEST_F(Video, AviIsMotionJpeg) {
  WriteVideo(dir_ / "run.avi", 5, 10.0, Frame);
  const std::optional<VideoInfo> read = ProbeVideo(dir_ / "run.avi");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->frames, 5);
  EXPECT_EQ(read->fourcc, "MJPG");
}

TEST_F(Video, BadRequestsAreInputErrors) {
  EXPECT_THROW(WriteVideo(dir_ / "run.gif", 5, 10.0, Frame), InputError);
  EXPECT_THROW(WriteVideo(dir_ / "run.mp4", 0, 10.0, Frame), InputError);
  EXPECT_THROW(WriteVideo(dir_ / "run.mp4", 5, 0.0, Frame), InputError);
  EXPECT_FALSE(ProbeVideo(dir_ / "none.mp4").has_value());
}

}  // namespace
}  // namespace hallway::viz
