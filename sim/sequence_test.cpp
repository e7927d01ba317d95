// Writing a sequence and reading it back; the poses on disk agree with the
// images; the truth Aos at the start and inside a fully seen junction.
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "sim/frame_truth.h"
#include "sim/score.h"
#include "sim/sequence_format.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"
#include "tests/testing/model_checks.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway {
namespace {

using simtest::PsmRenderer;
using simtest::SmallCamera;
using simtest::TWorld;

std::filesystem::path TempDir(const std::string& name) { return simtest::TempDir("hallway_sim", name); }
using simtest::SmallRequest;

double MaxAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e30;
  return cv::norm(a, b, cv::NORM_INF);
}

TEST(SimSequence, WriteThenReadGivesTheSameData) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  const auto dir = TempDir("roundtrip");
  const SequenceRequest req = SmallRequest("1,0,3", 25);
  const SequenceSummary sum = WriteSequence(w, req, renderer, dir);
  EXPECT_EQ(sum.frames, 25);
  EXPECT_EQ(sum.route, "1,0,3");

  const SequenceReader reader = SequenceReader::Open(dir);
  ASSERT_TRUE(reader.is_hallway_format());
  ASSERT_EQ(reader.size(), 25);
  EXPECT_EQ(reader.rig().intrinsics.width, 160);
  EXPECT_DOUBLE_EQ(reader.rig().intrinsics.fx, req.rig.intrinsics.fx);
  EXPECT_DOUBLE_EQ(reader.fps(), 10.0);

  const Trajectory traj = PlanTrajectory(w.spec.graph, ParseRoute("1,0,3", w.spec.graph), req.trajectory);
  TruthTracker tracker(w.truth, req.rig.intrinsics, req.truth);
  for (int i = 0; i < reader.size(); ++i) {
    const SequenceFrame f = reader.ReadFrame(i);
    const TimedPose& p = traj.frames()[static_cast<std::size_t>(i)];
    EXPECT_NEAR(f.t, p.t, 1e-6);
    EXPECT_NEAR((f.T_world_robot.position() - p.pose.position()).norm(), 0.0, 1e-8);
    EXPECT_NEAR(WrapAngle(f.T_world_robot.theta - p.pose.theta), 0.0, 1e-8);
    const Isometry3 T = req.rig.CameraPose(p.pose);
    EXPECT_LT((f.T_world_camera.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-8);
    const RenderedImage img = renderer.Render(req.rig.intrinsics, T);
    EXPECT_EQ(MaxAbsDiff(f.rgb, img.rgb), 0.0) << "frame " << i;
    EXPECT_EQ(MaxAbsDiff(f.depth, img.depth), 0.0) << "float depth is exact";
    EXPECT_EQ(MaxAbsDiff(f.labels, img.labels), 0.0);
    const cv::Mat d16 = cv::imread((dir / "depth" / (FrameStem(i) + ".png")).string(), cv::IMREAD_UNCHANGED);
    // TUM depth: within its quantum up to 13.1 m, 0 (invalid) beyond.
    cv::Mat expected16 = img.depth.clone();
    expected16.setTo(0.0f, img.depth > 65535.0 / kTumDepthScale);
    EXPECT_LE(MaxAbsDiff(DepthFromTum16(d16), expected16), 0.5 / kTumDepthScale + 1e-6) << "frame " << i;
    EXPECT_GT(cv::countNonZero(img.depth > 13.2), 0) << "the corridor runs beyond the PNG's range";
    const std::optional<FrameTruth> truth = reader.ReadTruth(i);
    ASSERT_TRUE(truth.has_value());
    const FrameTruth expected = tracker.Step(i, p.pose, T);
    EXPECT_EQ(truth->frame, i);
    testing::ExpectPsmNear(truth->psm, expected.psm, 1e-9);
    EXPECT_TRUE(ScoreAos(truth->aos, expected.aos).correct);
    EXPECT_EQ(truth->aos.opportunities.size(), expected.aos.opportunities.size());
    EXPECT_EQ(truth->region.size(), expected.region.size());
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "world.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "odometry.txt")) << "pose noise is off by default";
  std::filesystem::remove_all(dir);
}

// Projects points on the truth walls (1.3 m up) with the poses and
// intrinsics read from the files and checks the label image there; returns
// how many points were checked. Points are used only where the view is
// clear: the map rays through them and two pixels either side hit that
// wall first, not grazing, not within 0.25 m of a corner.
int CheckWallPointsProjectOntoTheirLabels(const std::filesystem::path& dir, const Psm& truth, int frame_step) {
  const std::vector<StampedCameraPose> gt = ReadTumFile(dir / "groundtruth.txt");
  const Json cam = ReadJsonFile(dir / "camera.json");
  const CameraRig rig = CameraRigFromJson(JsonReader(cam, ""));
  const TruthSegments segs(truth);
  int checked = 0;
  for (std::size_t i = 0; i < gt.size(); i += static_cast<std::size_t>(frame_step)) {
    const cv::Mat labels = cv::imread((dir / "labels" / (FrameStem(static_cast<int>(i)) + ".png")).string(), cv::IMREAD_UNCHANGED);
    const Isometry3 T_camera_world = gt[i].T_world_camera.inverse();
    const Vec3 c = gt[i].T_world_camera.translation();
    const Vec2 c2(c.x(), c.y());
    auto first_hit = [&](const Vec2& d) {
      double best = 1e9;
      const void* hit = nullptr;
      for (const auto& other : segs.items)
        if (auto t = RaySegmentHit(c2, d, other.seg); t && *t < best) best = *t, hit = &other;
      return hit;
    };
    for (const auto& it : segs.items) {
      for (double u = 0.01; u < 1.0; u += 0.02) {
        if (std::min(u, 1 - u) * it.length < 0.25) continue;
        const Vec2 p = it.seg.a + u * (it.seg.b - it.seg.a);
        const Vec2 dir2 = (p - c2).normalized();
        const double delta = 2.0 / rig.intrinsics.fx;
        const double angle = std::atan2(dir2.y(), dir2.x());
        if (first_hit(dir2) != &it || first_hit(UnitVector(angle + delta)) != &it || first_hit(UnitVector(angle - delta)) != &it) continue;
        const Vec2 normal = -Perp((it.seg.b - it.seg.a).normalized());
        if (std::abs(normal.dot(dir2)) < 0.2 || (p - c2).norm() > 12.0) continue;
        const Vec3 q = T_camera_world * Vec3(p.x(), p.y(), 1.3);
        if (q.z() < 0.1) continue;
        const Vec2 uv = *rig.intrinsics.Project(q);
        const int col = static_cast<int>(std::floor(uv.x())), row = static_cast<int>(std::floor(uv.y()));
        if (col < 1 || row < 1 || col >= rig.intrinsics.width - 1 || row >= rig.intrinsics.height - 1) continue;
        EXPECT_EQ(labels.at<std::uint16_t>(row, col), WallLabel(truth.walls[it.wall].id)) << "frame " << i << " pixel " << col << "," << row;
        ++checked;
      }
    }
  }
  return checked;
}

TEST(SimSequence, GroundtruthProjectsWallPointsOntoTheirLabels) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  const auto dir = TempDir("projection");
  WriteSequence(w, SmallRequest("1,0,3", 300), renderer, dir);
  EXPECT_GT(CheckWallPointsProjectOntoTheirLabels(dir, w.truth, 3), 200);
  std::filesystem::remove_all(dir);
}

TEST(SimSequence, GeneratedWorldRenderedWithEmbreeAgreesWithItsGroundtruth) {
  const World w = GenerateWorld(SampleSpec("T", 3));
  const auto dir = TempDir("embree");
  SequenceRequest req = SmallRequest("auto", 200);
  req.render.threads = 1;
  const SequenceSummary s = WriteSequence(w, req, dir);
  EXPECT_EQ(s.frames, 200);
  EXPECT_GT(CheckWallPointsProjectOntoTheirLabels(dir, w.truth, 4), 200);
  // The world written beside the images regenerates the same truth.
  const World again = GenerateLayout(ReadWorldSpecFile(dir / "world.json"));
  testing::ExpectPsmNear(again.truth, w.truth, 0.0);
  std::filesystem::remove_all(dir);
}

TEST(SimSequence, NoiseStreamsAreSeededAndOffByDefault) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  const SequenceRequest req = simtest::NoisyRequest("1,0,2", 12);
  const auto a = TempDir("noise_a"), b = TempDir("noise_b"), clean = TempDir("noise_clean");
  WriteSequence(w, req, renderer, a);
  WriteSequence(w, req, renderer, b);
  WriteSequence(w, SmallRequest("1,0,2", 12), renderer, clean);
  const cv::Mat ra = cv::imread((a / "rgb" / "000011.png").string()), rb = cv::imread((b / "rgb" / "000011.png").string());
  const cv::Mat rc = cv::imread((clean / "rgb" / "000011.png").string());
  EXPECT_EQ(MaxAbsDiff(ra, rb), 0.0) << "same seed, same bytes";
  EXPECT_GT(MaxAbsDiff(ra, rc), 0.0) << "noise changes the image";
  const std::vector<IndexedRobotPose> odo = ReadPoseFile(a / "odometry.txt");
  const std::vector<IndexedRobotPose> exact = ReadPoseFile(a / "pose.txt");
  ASSERT_EQ(odo.size(), exact.size());
  EXPECT_NEAR((odo[0].T_world_robot.position() - exact[0].T_world_robot.position()).norm(), 0.0, 1e-9);
  EXPECT_GT((odo.back().T_world_robot.position() - exact.back().T_world_robot.position()).norm(), 0.0);
  EXPECT_EQ(ReadPoseFile(b / "odometry.txt").back().T_world_robot.x, odo.back().T_world_robot.x);
  // The exact poses do not move with the noise.
  EXPECT_EQ(ReadPoseFile(clean / "pose.txt").back().T_world_robot.x, exact.back().T_world_robot.x);
  for (const auto& d : {a, b, clean}) std::filesystem::remove_all(d);
}

TEST(SimSequence, DatasetFolderWithPoseTxtIsRead) {
  const auto dir = TempDir("dataset");
  std::filesystem::create_directories(dir);
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  for (int i : {3, 4, 5}) cv::imwrite((dir / ("frame" + std::to_string(i) + ".png")).string(), cv::Mat(K.height, K.width, CV_8UC3, cv::Scalar(i, 0, 0)));
  {
    std::ofstream pose(dir / "pose.txt");
    pose << "# id x y theta\n3 0 0 0\n4 0.1 0 0\n5 0.2 0 0.05\n";
  }
  const SequenceReader r = SequenceReader::Open(dir);
  EXPECT_FALSE(r.is_hallway_format());
  ASSERT_EQ(r.size(), 3);
  const SequenceFrame f = r.ReadFrame(2);
  EXPECT_EQ(f.rgb.at<cv::Vec3b>(0, 0)[0], 5) << "matched by the number in the file name";
  EXPECT_NEAR(f.T_world_robot.theta, 0.05, 1e-12);
  EXPECT_NEAR(f.T_world_camera.translation().z(), 1.0, 1e-12) << "default mount";
  {
    std::ofstream pose(dir / "pose.txt");
    pose << "3 0 0\n";
  }
  try {
    SequenceReader::Open(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pose.txt:1: expected 4 numbers, got 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SequenceReader::Open(dir / "nope"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SimTruth, FirstFrameOfAnEpisodeHasABeginningOpportunity) {
  const World w = TWorld();
  const PinholeIntrinsics K = SmallCamera();
  TruthTracker tracker(w.truth, K);
  const Pose2 start{-9, 0, 0};  // 1 m from the dead end, looking down the corridor
  const FrameTruth t = tracker.Step(0, start, CameraPoseOnRobot(start, {}));
  ASSERT_FALSE(t.psm.walls.empty());
  bool beginning = false;
  for (const Opportunity& o : t.aos.opportunities) beginning = beginning || o.type == OpportunityType::kBeginning;
  EXPECT_TRUE(beginning) << DumpJson(ToJson(t));
}

TEST(SimTruth, InsideAFullySeenJunctionTheAosIsTheCompleteKnowledgeSignature) {
  const World w = TWorld();
  const PinholeIntrinsics K = SmallCamera();
  FrameTruthOptions o;
  o.visibility.max_range = 25.0;
  TruthTracker tracker(w.truth, K, o);
  const Trajectory traj = PlanTrajectory(w.spec.graph, ParseRoute("1,0,2,0,3,0", w.spec.graph), {});
  FrameTruth last;
  for (std::size_t i = 0; i < traj.frames().size(); ++i) {
    const Pose2& p = traj.frames()[i].pose;
    last = tracker.Step(static_cast<int>(i), p, CameraPoseOnRobot(p, {}));
  }
  const Pose2 at = traj.frames().back().pose;
  EXPECT_LT(at.position().norm(), 0.05) << "the route ends in the junction";
  const Aos complete = ExtractAos(w.truth, at, o.aos);
  ASSERT_EQ(complete.opportunities.size(), 4u) << "a T: three ways and the blocked fourth";
  const AosScore s = ScoreAos(last.aos, complete, ScoreOptions{});
  EXPECT_TRUE(s.correct) << (s.reasons.empty() ? "" : s.reasons[0]) << "\n" << DumpJson(ToJson(last));
  for (double e : s.psi_errors) EXPECT_LT(e, 1e-9);
}

TEST(SimSequence, BadRequestsAreInputErrors) {
  const World w = TWorld();
  PsmRenderer renderer(w.truth, 2.5);
  EXPECT_THROW(WriteSequence(w, SmallRequest("1,2", 5), renderer, TempDir("bad")), InputError);
  SequenceRequest r = SmallRequest("auto", 5);
  r.png_compression = 12;
  EXPECT_THROW(WriteSequence(w, r, renderer, TempDir("bad")), InputError);
}

}  // namespace
}  // namespace hallway
