// End to end at full size: 300 frames of the default T world at 965 x 400
// rendered by Embree and written to disk, read back through the reader, the
// poses checked against the label images, and the truth scored against
// itself (every frame correct: the scoring accepts the truth it is given).
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/score.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "sim/visibility.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

TEST(E2eSequence, DefaultTWorldAtFullSizeRoundTripsAndScoresItsOwnTruth) {
  WorldSpec spec;
  for (const WorldSpec& s : DefaultWorldSpecs())
    if (s.layout == "T") spec = s;
  const World world = GenerateWorld(spec);
  const auto dir = std::filesystem::temp_directory_path() / ("hallway_e2e_sequence_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SequenceRequest req;
  req.seed = spec.seed;
  req.trajectory.max_frames = 300;
  req.progress = false;
  const SequenceSummary summary = WriteSequence(world, req, dir);
  ASSERT_EQ(summary.frames, 300);

  const SequenceReader reader = SequenceReader::Open(dir);
  ASSERT_EQ(reader.size(), 300);
  const PinholeIntrinsics& K = reader.rig().intrinsics;
  const TruthSegments segs(world.truth);
  std::vector<FrameScore> scores;
  int checked = 0, agreed = 0;
  for (int i = 0; i < reader.size(); i += 10) {
    const SequenceFrame f = reader.ReadFrame(i);
    ASSERT_EQ(f.rgb.cols, 965);
    ASSERT_EQ(f.labels.rows, 400);
    // The middle of each truth segment, 1.2 m up, where the view is clear.
    const Isometry3 T_camera_world = f.T_world_camera.inverse();
    const Vec2 c(f.T_world_camera.translation().x(), f.T_world_camera.translation().y());
    for (const auto& it : segs.items) {
      const Vec2 p = it.seg.midpoint();
      const Vec2 d = (p - c).normalized();
      double nearest = 1e9;
      for (const auto& other : segs.items)
        if (auto t = RaySegmentHit(c, d, other.seg)) nearest = std::min(nearest, *t);
      if (nearest < (p - c).norm() - 0.05 || std::abs(Perp(it.seg.b - it.seg.a).normalized().dot(d)) < 0.2) continue;
      const Vec3 q = T_camera_world * Vec3(p.x(), p.y(), 1.2);
      if (q.z() < 0.2) continue;
      const Vec2 uv = *K.Project(q);
      if (uv.x() < 2 || uv.y() < 2 || uv.x() > K.width - 2 || uv.y() > K.height - 2) continue;
      ++checked;
      agreed += f.labels.at<std::uint16_t>(static_cast<int>(uv.y()), static_cast<int>(uv.x())) == WallLabel(world.truth.walls[it.wall].id);
    }
    const std::optional<FrameTruth> truth = reader.ReadTruth(i);
    ASSERT_TRUE(truth.has_value());
    FrameScore s;
    s.frame = i;
    s.psm = ScorePsm(truth->psm, truth->psm, truth->region);
    s.aos = ScoreAos(truth->aos, truth->aos);
    scores.push_back(s);
  }
  EXPECT_GT(checked, 20);
  EXPECT_EQ(agreed, checked);
  const SequenceScore total = Summarize(scores);
  EXPECT_DOUBLE_EQ(total.psm_correct_fraction, 1.0);
  EXPECT_DOUBLE_EQ(total.aos_correct_fraction, 1.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hallway
