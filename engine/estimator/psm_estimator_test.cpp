#include "engine/estimator/psm_estimator.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/estimator/estimate_json.h"

namespace hallway {
namespace {

EngineFrame Frame(int index, const cv::Mat& image) {
  EngineFrame f;
  f.index = index;
  f.t = index * 0.1;
  f.K = PinholeIntrinsics::FromHorizontalFov(image.cols, image.rows, 1.43);
  f.T_world_robot = {0.08 * index, 0.0, 0.0};
  f.T_world_camera = CameraPoseOnRobot(f.T_world_robot, CameraMount{});
  f.image = image;
  return f;
}

// A synthetic view: a grey ramp with a bright band across its lower half.
cv::Mat Synthetic(int width, int height, int shift) {
  cv::Mat m(height, width, CV_8UC3);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) m.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>((c * 7 + shift) % 256), static_cast<uchar>(r % 256), 90);
  cv::line(m, {0, height * 3 / 4}, {width, height * 3 / 4 + 5}, {255, 255, 255}, 2);
  return m;
}

TEST(EnginePsmEstimator, BadFramesGiveAStateNotAnException) {
  PsmEstimator estimator;
  EngineFrame empty = Frame(0, Synthetic(160, 66, 0));
  empty.image = cv::Mat();
  const Estimate e = estimator.Step(empty);
  EXPECT_EQ(e.state, EstimatorState::kBadFrame);
  EXPECT_NE(e.message.find("frame 0"), std::string::npos);
  EngineFrame wrong_size = Frame(1, Synthetic(160, 66, 0));
  wrong_size.K.width = 320;
  EXPECT_EQ(estimator.Step(wrong_size).state, EstimatorState::kBadFrame);
  // A good frame after the bad ones is used.
  EXPECT_NE(estimator.Step(Frame(2, Synthetic(160, 66, 0))).state, EstimatorState::kBadFrame);
}

TEST(EnginePsmEstimator, InvalidOptionsAreBadInput) {
  EngineOptions o;
  o.likelihood.sigma_px = -1;
  EXPECT_THROW(PsmEstimator{o}, InputError);
}

TEST(EnginePsmEstimator, SameFramesGiveTheSameEstimates) {
  PsmEstimator a, b;
  for (int i = 0; i < 6; ++i) {
    const EngineFrame f = Frame(i, Synthetic(241, 100, 3 * i));
    EXPECT_EQ(ToJson(a.Step(f)).dump(), ToJson(b.Step(f)).dump()) << "frame " << i;
  }
}

TEST(EnginePsmEstimator, WideFramesAreReducedWithTheirIntrinsics) {
  // A 964-wide frame is seen by every stage as the 482-wide frame reduced
  // by area averaging, with fx, fy, cx, cy halved, and which LSD does not
  // subsample again (as a 482-wide frame with lines.lsd_scale 1): the same
  // estimates.
  EngineOptions o;
  o.input.max_width = 482;
  EngineOptions given_reduced = o;
  given_reduced.lines.lsd_scale = 1.0;
  PsmEstimator wide(o), reduced(given_reduced);
  for (int i = 0; i < 5; ++i) {
    const EngineFrame f = Frame(i, Synthetic(964, 400, 3 * i));
    EngineFrame g = f;
    cv::Mat gray;
    cv::cvtColor(f.image, gray, cv::COLOR_BGR2GRAY);
    cv::resize(gray, g.image, cv::Size(482, 200), 0, 0, cv::INTER_AREA);
    g.K.width = 482, g.K.height = 200, g.K.fx /= 2, g.K.fy /= 2, g.K.cx /= 2, g.K.cy /= 2;
    const Estimate a = wide.Step(f), b = reduced.Step(g);
    EXPECT_EQ(ToJson(a).dump(), ToJson(b).dump()) << "frame " << i;
  }
  o.input.max_width = 8;
  EXPECT_THROW(PsmEstimator{o}, InputError);
}

TEST(EngineOptionsJson, RoundTripAndRefusals) {
  EngineOptions o;
  o.filter.wall_log_prior = 1.25;
  o.tracker.max_tracks = 123;
  o.lines.detector = LineDetector::kFld;
  o.input.max_width = 640;
  o.filter.min_evidence_frames = 2;
  o.likelihood.min_depression = 0.1;
  const Json j = ToJson(o);
  const EngineOptions back = EngineOptionsFromJson(JsonReader(j, ""));
  EXPECT_EQ(ToJson(back), j);
  EXPECT_THROW(EngineOptionsFromJson(JsonReader(Json::parse(R"({"filter": {"nope": 1}})"), "")), InputError);
  EXPECT_THROW(EngineOptionsFromJson(JsonReader(Json::parse(R"({"nope": {}})"), "")), InputError);
  EXPECT_THROW(EngineOptionsFromJson(JsonReader(Json::parse(R"({"likelihood": {"sigma_px": -2}})"), "")), InputError);
  EXPECT_THROW(EngineOptionsFromJson(JsonReader(Json::parse(R"({"filter": {"min_evidence_frames": 9}})"), "")), InputError);
  EXPECT_THROW(EngineOptionsFromJson(JsonReader(Json::parse(R"({"likelihood": {"min_depression": 2}})"), "")), InputError);
  // A subset keeps the other defaults.
  const EngineOptions partial = EngineOptionsFromJson(JsonReader(Json::parse(R"({"filter": {"foot_log_prior": 0.5}})"), ""));
  EXPECT_EQ(partial.filter.foot_log_prior, 0.5);
  EXPECT_EQ(partial.filter.wall_log_prior, EngineOptions{}.filter.wall_log_prior);
}

}  // namespace
}  // namespace hallway
