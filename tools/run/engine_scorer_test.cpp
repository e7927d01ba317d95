// The engine fed in memory (EngineScorer) against the engine over the same
// frames on disk (RunEngine + EvaluateRun): the same estimates' scores; and
// RobotView hands the engine the image, intrinsics and poses only.
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"
#include "tools/run/engine_run.h"
#include "tools/run/engine_scorer.h"

namespace hallway::tools {
namespace {

TEST(RobotView, CarriesTheImageTheIntrinsicsAndThePosesOfTheFrame) {
  SimFrame f;
  f.index = 7;
  f.t = 0.7;
  f.T_world_robot = {1.0, 2.0, 0.5};
  f.T_world_camera.translation() = Vec3(1.0, 2.0, 1.2);
  f.image.rgb = cv::Mat(4, 6, CV_8UC3, cv::Scalar(1, 2, 3));
  f.image.depth = cv::Mat(4, 6, CV_32FC1, cv::Scalar(2.0));
  const PinholeIntrinsics K = simtest::SmallCamera();
  const EngineFrame e = RobotView(f, K);
  EXPECT_EQ(e.index, 7);
  EXPECT_EQ(e.t, 0.7);
  EXPECT_EQ(e.image.data, f.image.rgb.data) << "the rgb pixels, shared, not the depth";
  EXPECT_EQ(e.K.fx, K.fx);
  EXPECT_EQ(e.K.width, K.width);
  EXPECT_EQ(e.T_world_camera.translation(), f.T_world_camera.translation());
  EXPECT_EQ(e.T_world_robot.x, 1.0);
  EXPECT_EQ(e.T_world_robot.theta, 0.5);
}

TEST(EngineScorer, ScoresAsTheRunOnDiskDoes) {
  const World w = simtest::TWorld();
  simtest::PsmRenderer renderer(w.truth, 2.5);
  const SequenceRequest req = simtest::SmallRequest("1,0,3", 30);
  const auto dir = simtest::TempDir("hallway_engine_scorer", "disk");
  // One drive: the folder and the engine in memory take the same frames.
  FrameSource source(w, req, renderer);
  SequenceFolderSink folder(w, req, source, dir / "sequence");
  int hooked = 0, with_walls = 0;
  EngineScorer memory({}, req.rig.intrinsics, {}, [&](const SimFrame& f, const Estimate& e, const FrameScore& s) {
    EXPECT_EQ(e.frame, f.index);
    EXPECT_EQ(s.frame, f.index);
    ++hooked;
    with_walls += !e.psm.walls.empty();
  });
  DriveFrames(source, {&folder, &memory});
  folder.Finish();
  EXPECT_EQ(hooked, 30);
  EXPECT_GT(with_walls, 10) << "the engine builds a model here, so the comparison below compares walls";

  RunRequest run;
  run.progress = false;
  const RunSummary on_disk = RunEngine(dir / "sequence", dir / "run", run);
  const EvalSummary disk_eval = EvaluateRun(dir / "sequence", dir / "run");
  const RunSummary in_memory = memory.run();
  const EvalSummary mem_eval = memory.eval();
  EXPECT_EQ(in_memory.frames, on_disk.frames);
  EXPECT_EQ(in_memory.max_hypotheses, on_disk.max_hypotheses);
  EXPECT_EQ(mem_eval.frames, 30);
  EXPECT_EQ(mem_eval.frames, disk_eval.frames);
  EXPECT_EQ(mem_eval.psm_correct, disk_eval.psm_correct);
  EXPECT_EQ(mem_eval.aos_correct, disk_eval.aos_correct);
  EXPECT_EQ(mem_eval.psm_wrong_frames, disk_eval.psm_wrong_frames);
  // The poses on disk hold 9 decimals: the walls' errors agree to far below a millimetre.
  EXPECT_NEAR(mem_eval.median_offset_error, disk_eval.median_offset_error, 1e-6);
  EXPECT_NEAR(mem_eval.median_angle_error, disk_eval.median_angle_error, 1e-6);
  // Per frame, the same verdicts with the same reasons.
  const Json disk_frames = ReadJsonFile(dir / "run" / "score.json").at("frames");
  const Json mem_frames = memory.scores().ScoreJson().at("frames");
  ASSERT_EQ(mem_frames.size(), disk_frames.size());
  for (std::size_t i = 0; i < mem_frames.size(); ++i) {
    for (const char* model : {"psm", "aos"}) {
      EXPECT_EQ(mem_frames[i][model]["correct"], disk_frames[i][model]["correct"]) << i << " " << model;
      EXPECT_EQ(mem_frames[i][model]["reasons"], disk_frames[i][model]["reasons"]) << i << " " << model;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hallway::tools
