// End to end: the default T world's sequence rendered at 482 x 200, the
// engine over it frame by frame (images and poses only), every estimate
// checked by the invariant checkers and scored against the truth. The
// PSM and AOS accuracy figures are printed; what is asserted is that every
// output is a valid PSM with a star that keeps the AOS invariants, and
// that the structure is right for a good part of the run (measured: PSM
// 53%, AOS 67% on this sequence, the main job's route; with the route of
// seed 3 instead, 0% and 39%: the structure is fragile; the targets
// are far above).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "engine/estimator/psm_estimator.h"
#include "sim/score.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "tests/testing/aos_checks.h"
#include "tests/testing/model_checks.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

TEST(EngineEndToEnd, DefaultTSequenceGivesValidModelsAndAStructureOftenRight) {
  WorldSpec spec;
  for (const WorldSpec& s : DefaultWorldSpecs())
    if (s.layout == "T") spec = s;
  const World world = GenerateWorld(spec);
  const auto dir = std::filesystem::temp_directory_path() / ("hallway_engine_e2e_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SequenceRequest request = ShortSequenceRequest();
  request.rig.intrinsics = PinholeIntrinsics::FromHorizontalFov(482, 200, 82.0 * 3.14159265358979323846 / 180.0);
  request.trajectory.max_frames = 300;
  WriteSequence(world, request, dir);
  const SequenceReader reader = SequenceReader::Open(dir);
  PsmEstimator estimator;
  int psm_ok = 0, aos_ok = 0;
  for (int i = 0; i < reader.size(); ++i) {
    EngineFrame f;
    f.index = i;
    f.t = reader.Time(i);
    f.K = reader.rig().intrinsics;
    f.T_world_camera = reader.CameraPose(i);
    f.T_world_robot = reader.RobotPose(i);
    f.image = reader.ReadRgb(i);
    const Estimate e = estimator.Step(f);
    ASSERT_NE(e.state, EstimatorState::kBadFrame) << e.message;
    ASSERT_TRUE(testing::ExpectValidPsm(e.psm)) << "frame " << i;
    ASSERT_TRUE(testing::ExpectAosInvariants(e.psm, f.T_world_robot, e.aos)) << "frame " << i;
    const FrameTruth truth = *reader.ReadTruth(i);
    psm_ok += ScorePsm(e.psm, truth.psm, truth.region).correct;
    aos_ok += ScoreAos(e.aos, truth.aos).correct;
  }
  std::filesystem::remove_all(dir);
  const double n = reader.size();
  std::printf("T-3 at 482 x 200: PSM correct %.1f%%, AOS correct %.1f%% of %d frames\n", 100 * psm_ok / n, 100 * aos_ok / n, reader.size());
  EXPECT_GT(psm_ok / n, 0.3);
  EXPECT_GT(aos_ok / n, 0.4);
}

}  // namespace
}  // namespace hallway
