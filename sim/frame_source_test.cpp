// The frame loop split from its consumers: the frames a FrameSource gives
// are the frames the sequence folder holds, the same on every drive, handed
// to every consumer in order; a bad request fails before any folder exists.
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "sim/frame_source.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"

namespace hallway {
namespace {

using simtest::PsmRenderer;
using simtest::SmallCamera;
using simtest::TWorld;

std::filesystem::path TempDir(const std::string& name) { return simtest::TempDir("hallway_frames", name); }
using simtest::SmallRequest;

// Keeps every frame it is given (deep copies of the images).
class Recorder final : public FrameConsumer {
 public:
  void Consume(const SimFrame& f) override {
    SimFrame copy = f;
    copy.image.rgb = f.image.rgb.clone();
    copy.image.depth = f.image.depth.clone();
    copy.image.labels = f.image.labels.clone();
    frames.push_back(std::move(copy));
  }
  std::vector<SimFrame> frames;
};

bool SameMat(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(FrameSource, TheFolderHoldsTheFramesTheOtherConsumerGot) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  const SequenceRequest req = SmallRequest("1,0,3", 20);
  const auto dir = TempDir("folder");
  FrameSource source(w, req, renderer);
  ASSERT_EQ(source.size(), 20);
  SequenceFolderSink folder(w, req, source, dir);
  Recorder memory;
  DriveFrames(source, {&folder, &memory});
  EXPECT_TRUE(source.done());
  const SequenceSummary summary = folder.Finish();
  EXPECT_EQ(summary.frames, 20);
  EXPECT_EQ(summary.route, "1,0,3");

  const SequenceReader reader = SequenceReader::Open(dir);
  ASSERT_EQ(reader.size(), 20);
  ASSERT_EQ(memory.frames.size(), 20u);
  for (int i = 0; i < reader.size(); ++i) {
    const SimFrame& f = memory.frames[static_cast<std::size_t>(i)];
    EXPECT_EQ(f.index, i);
    EXPECT_TRUE(SameMat(reader.ReadRgb(i), f.image.rgb)) << "frame " << i;
    const std::optional<FrameTruth> truth = reader.ReadTruth(i);
    ASSERT_TRUE(truth);
    EXPECT_EQ(DumpJson(ToJson(*truth)), DumpJson(ToJson(f.truth))) << "frame " << i;
    // The text pose files hold 9 decimals.
    EXPECT_NEAR(reader.RobotPose(i).x, f.T_world_robot.x, 1e-9);
    EXPECT_NEAR(reader.RobotPose(i).theta, f.T_world_robot.theta, 1e-9);
    EXPECT_LT((reader.CameraPose(i).translation() - f.T_world_camera.translation()).norm(), 1e-8);
    EXPECT_NEAR(reader.Time(i), f.t, 1e-6);
    EXPECT_FALSE(f.odometry) << "odometry is off by default";
  }
  EXPECT_EQ(summary.observed_walls, static_cast<int>(memory.frames.back().truth.psm.walls.size()));
  std::filesystem::remove_all(dir);
}

TEST(FrameSource, TheSameRequestGivesTheSameFramesWithNoiseOn) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  const SequenceRequest req = simtest::NoisyRequest("1,0,2", 10);
  Recorder a, b;
  FrameSource first(w, req, renderer), second(w, req, renderer);
  DriveFrames(first, {&a});
  DriveFrames(second, {&b});
  ASSERT_EQ(a.frames.size(), 10u);
  ASSERT_EQ(b.frames.size(), 10u);
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_TRUE(SameMat(a.frames[i].image.rgb, b.frames[i].image.rgb)) << i;
    EXPECT_TRUE(SameMat(a.frames[i].image.depth, b.frames[i].image.depth)) << i;
    EXPECT_EQ(DumpJson(ToJson(a.frames[i].truth)), DumpJson(ToJson(b.frames[i].truth))) << i;
    ASSERT_TRUE(a.frames[i].odometry && b.frames[i].odometry);
    EXPECT_EQ(a.frames[i].odometry->x, b.frames[i].odometry->x);
  }
  // The first odometry pose is the exact one; later ones drift.
  EXPECT_NEAR(a.frames.front().odometry->x, a.frames.front().T_world_robot.x, 1e-12);
  EXPECT_NE(a.frames.back().odometry->x, a.frames.back().T_world_robot.x);
}

TEST(FrameSource, EveryConsumerGetsEveryFrameInOrder) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  FrameSource source(w, SmallRequest("1,0,3", 7), renderer);
  struct Order final : FrameConsumer {
    std::vector<int>* log;
    int tag;
    void Consume(const SimFrame& f) override { log->push_back(tag * 100 + f.index); }
  };
  std::vector<int> log;
  Order x, y;
  x.log = y.log = &log;
  x.tag = 1, y.tag = 2;
  EXPECT_EQ(source.next_index(), 0);
  DriveFrames(source, {&x, &y});
  EXPECT_EQ(source.next_index(), 7);
  const std::vector<int> expected = {100, 200, 101, 201, 102, 202, 103, 203, 104, 204, 105, 205, 106, 206};
  EXPECT_EQ(log, expected);
  DriveFrames(source, {&x});  // a finished source gives nothing more
  EXPECT_EQ(log.size(), expected.size());
}

TEST(FrameSource, ABadRouteFailsBeforeAnyFolderIsMade) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  const auto dir = TempDir("bad");
  EXPECT_THROW(WriteSequence(w, SmallRequest("1,2", 5), renderer, dir), InputError);  // 1 and 2 are not adjacent
  EXPECT_FALSE(std::filesystem::exists(dir));
  SequenceRequest bad = SmallRequest("auto", 5);
  bad.png_compression = 12;
  EXPECT_THROW(FrameSource(w, bad, renderer), InputError);
}

}  // namespace
}  // namespace hallway
