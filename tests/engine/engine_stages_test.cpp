// The engine's stages on rendered frames, checked against what the renderer
// knows (depth, labels, the complete truth). The engine itself reads only
// the images, the intrinsics and the poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include <opencv2/imgproc.hpp>

#include "engine/geometry/back_projection.h"
#include "engine/hypotheses/hypothesis_filter.h"
#include "engine/hypotheses/track_likelihood.h"
#include "engine/hypotheses/wall_refiner.h"
#include "engine/geometry/psm_ray_caster.h"
#include "engine/vision/boundary_evidence.h"
#include "engine/vision/line_segments.h"
#include "engine/vision/point_tracker.h"
#include "tests/engine/rendered_frames.h"

namespace hallway {
namespace {

cv::Mat Gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 1e9 : v[v.size() / 2];
}

// Where the pixel uv of `from` moves in `to`, by the rendered depth.
// Only points nearer than max_depth: the renderer has no mip levels, so far
// floor texture aliases and its corners shimmer (docs/renderer.md).
std::optional<Vec2> MoveByDepth(const testing::RenderedFrame& from, const testing::RenderedFrame& to, const PinholeIntrinsics& K, const Vec2& uv,
                                double max_depth = 1e9) {
  const int col = static_cast<int>(uv.x()), row = static_cast<int>(uv.y());
  if (col < 0 || row < 0 || col >= K.width || row >= K.height) return std::nullopt;
  const float z = from.images.depth.at<float>(row, col);
  if (!(z > 0) || z > max_depth) return std::nullopt;
  const Vec3 p_world = from.frame.T_world_camera * (K.Ray(uv.x(), uv.y()) * z);
  return ProjectWorld(K, to.frame.T_world_camera.inverse(), p_world);
}

TEST(EngineStages, TrackedPointsMoveAsDepthAndPoseSay) {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 30, 3, 1, 965);
  PointTracker tracker;
  for (const auto& f : run.frames) tracker.Update(f.frame.index, Gray(f.frame.image));
  std::vector<double> errors;
  for (const Track& t : tracker.tracks()) {
    if (t.history.size() < run.frames.size()) continue;
    const auto moved = MoveByDepth(run.frames.front(), run.frames.back(), run.K, t.history.front().uv, 5.0);
    if (moved) errors.push_back((*moved - t.newest().uv).norm());
  }
  ASSERT_GT(errors.size(), 50u);
  const double within = static_cast<double>(std::count_if(errors.begin(), errors.end(), [](double e) { return e < 1.0; })) / errors.size();
  // Measured: median 0.63 px, 61% within 1 px (LK on bilinearly sampled texture).
  EXPECT_LT(Median(errors), 1.0);
  EXPECT_GT(within, 0.55) << errors.size() << " tracks nearer than 5 m over 2 frames";
}

TEST(EngineStages, BoundaryCandidatesAtGroundWallEdgesLieOnTruthWalls) {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 40, 1);
  const auto& f = run.frames.front();
  const FrameBoundaries b = ExtractBoundaries(DetectLineSegments(Gray(f.frame.image)), run.K, f.frame.T_world_camera);
  int on_edge = 0, on_wall = 0;
  for (const BoundaryCandidate& c : b.candidates) {
    // A ground-wall edge by the labels: wall above the middle, ground below.
    const Vec2 m = 0.5 * (c.image.a + c.image.b);
    const int col = static_cast<int>(m.x()), row = static_cast<int>(m.y());
    if (row < 3 || row + 3 >= run.K.height) continue;
    const int above = f.images.labels.at<std::uint16_t>(row - 3, col), below = f.images.labels.at<std::uint16_t>(row + 3, col);
    if (above < 100 || below != 1) continue;
    ++on_edge;
    double best = 1e9;
    for (const Wall& w : run.truth.walls)
      for (const WallSegment& s : w.segments) best = std::min(best, std::max(DistanceToSegment(c.map.a, s.segment()), DistanceToSegment(c.map.b, s.segment())));
    on_wall += best < 0.05;
  }
  ASSERT_GT(on_edge, 2);
  EXPECT_GE(on_wall, on_edge - 1) << on_wall << " of " << on_edge << " ground-wall candidates within 5 cm of a truth wall";
}

// LSD stops a line that leaves the image short of the border (2 to 54 px
// at 482 wide on these frames). An end it stopped within the border margin,
// on a ground-wall edge that runs on to the border, was cut by the border,
// not seen inside the image: it must not be marked inside (it would make an
// occluding end or a corner never seen). The edge "runs on" when the
// labels along the line's extension show a wall just above and the ground
// just below at every column up to the border. With the old 8 px margin
// all 4 such ends on these frames were marked inside.
TEST(EngineStages, BoundaryEndsStoppedShortOfTheImageBorderAreCutByIt) {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 40, 12, 1);
  const double margin = BoundaryOptions{}.border_margin_px * run.K.width / 965.0;
  int border_runs = 0, marked_inside = 0;
  for (const auto& f : run.frames) {
    const FrameBoundaries b = ExtractBoundaries(DetectLineSegments(Gray(f.frame.image)), run.K, f.frame.T_world_camera);
    for (const BoundaryCandidate& c : b.candidates) {
      for (int end = 0; end < 2; ++end) {
        const Vec2 p = end == 0 ? c.image.a : c.image.b, q = end == 0 ? c.image.b : c.image.a;
        const Vec2 dir = (p - q).normalized();
        if (std::abs(dir.x()) < 0.5) continue;  // follow mostly horizontal lines to the left or right border
        bool runs_on = true;
        int steps = 0;
        for (Vec2 x = p + dir; x.x() >= 1 && x.x() < run.K.width - 1; x += dir, ++steps) {
          const int col = static_cast<int>(x.x()), row = static_cast<int>(x.y());
          if (row < 3 || row + 3 >= run.K.height) break;
          const int above = f.images.labels.at<std::uint16_t>(row - 3, col), below = f.images.labels.at<std::uint16_t>(row + 3, col);
          if (above < 100 || below != 1) {
            runs_on = false;
            break;
          }
        }
        if (!runs_on || steps == 0 || steps > margin - 2) continue;
        ++border_runs;
        marked_inside += c.end_inside[end];
      }
    }
  }
  ASSERT_GE(border_runs, 3);
  EXPECT_EQ(marked_inside, 0) << marked_inside << " of " << border_runs << " ends stopped within the margin marked inside";
}

TEST(EngineStages, TrackLikelihoodPrefersTheTruthToLessOrMovedWalls) {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 30, 5, 1);
  PointTracker tracker;
  for (const auto& f : run.frames) tracker.Update(f.frame.index, Gray(f.frame.image));
  TrackPairs pairs;
  pairs.frame_before = run.frames.front().frame.index;
  pairs.T_world_before = run.frames.front().frame.T_world_camera;
  pairs.T_world_now = run.frames.back().frame.T_world_camera;
  for (const Track& t : tracker.tracks())
    if (t.history.size() == run.frames.size()) pairs.pairs.push_back({t.history.front().uv, t.newest().uv, t.id});
  ASSERT_GT(pairs.pairs.size(), 50u);
  const LikelihoodOptions o;
  const double truth = TrackLogLikelihood(run.truth, run.K, pairs, o);
  const double empty = TrackLogLikelihood(Psm{}, run.K, pairs, o);
  Psm moved = run.truth;
  for (Wall& w : moved.walls) {
    w.line.d += 0.3;
    for (WallSegment& s : w.segments) s.first.p += 0.3 * w.line.normal(), s.second.p += 0.3 * w.line.normal();
  }
  const double shifted = TrackLogLikelihood(moved, run.K, pairs, o);
  EXPECT_GT(truth, empty + 20) << "truth " << truth << " empty " << empty;
  EXPECT_GT(truth, shifted + 20) << "truth " << truth << " walls moved 0.3 m " << shifted;
}

// The quantitative refinement: the wall most tracks lie on, moved 0.2 m
// (either way) or turned 1.5 degrees, is put back by the tracks alone.
TEST(EngineStages, RefinementRecoversAWallMovedBy20cm) {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 30, 13, 1);
  PointTracker tracker;
  const LikelihoodOptions likelihood;
  std::deque<std::pair<int, Isometry3>> poses;
  std::vector<TrackPairs> window;  // each frame's pairs with the frame 4 before
  for (const auto& f : run.frames) {
    tracker.Update(f.frame.index, Gray(f.frame.image));
    poses.emplace_back(f.frame.index, f.frame.T_world_camera);
    TrackPairs p = PairTracks(tracker.tracks(), poses, f.frame.index, likelihood.frame_gap);
    if (!p.pairs.empty()) window.push_back(std::move(p));
  }
  ASSERT_GE(window.size(), 8u);
  // The wall most tracks lie on, and the points of it they see.
  std::vector<std::vector<Vec2>> seen(run.truth.walls.size());
  const PsmRayCaster caster(run.truth);
  for (const TrackPairs& pairs : window)
    for (const TrackPair& p : pairs.pairs)
      if (const PixelSurface s = caster.SurfaceAt(run.K, pairs.T_world_before, p.uv_before); s.kind == PixelSurface::Kind::kWall)
        seen[static_cast<std::size_t>(s.wall)].push_back(s.p_world.head<2>());
  const std::size_t wall = static_cast<std::size_t>(
      std::max_element(seen.begin(), seen.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); }) - seen.begin());
  ASSERT_GT(seen[wall].size(), 100u);
  // Where the tracks see it the wall is put back within 5 cm (measured: 4.1
  // cm after either shift, 4.5 after the turn: at 482 px wide the tracks'
  // own optimum lies there, 13 frames at 10 Hz); its far part, which they
  // do not see, is not asked for.
  auto error_where_seen = [&](const Psm& psm) {
    std::vector<double> e;
    for (const Vec2& p : seen[wall]) e.push_back(std::abs(psm.walls[wall].line.SignedDistance(p)));
    return Median(e);
  };
  for (const auto& [shift, turn] : {std::pair{0.2, 0.0}, {-0.2, 0.0}, {0.0, 0.026}}) {
    const Psm moved = MoveWall(run.truth, wall, shift, turn);
    ASSERT_GT(error_where_seen(moved), 0.05);
    const RefinedWall r = RefineWall(moved, wall, run.K, window, likelihood);
    EXPECT_LT(error_where_seen(r.psm), 0.05) << "moved " << shift << " m, turned " << turn << " rad";
    EXPECT_GT(r.gain, 0);
  }
}

// The filter run on the default T sequence with a hand-made boundary line
// laid across the corridor 3 m ahead, where the rendered floor runs on.
struct FakeLineRun {
  BoundaryMap map;
  HypothesisFilter filter;
  int fake_id = -1;
};
FakeLineRun RunWithALineAcrossTheFloor() {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 30, 14, 1);
  const Pose2 start = run.frames.front().frame.T_world_robot;
  const Vec2 ahead = start.position() + 3.0 * start.heading();
  const Vec2 across = Perp(start.heading());
  FakeLineRun out;
  PointTracker tracker;
  const LikelihoodOptions likelihood;
  std::deque<std::pair<int, Isometry3>> poses;
  for (const auto& f : run.frames) {
    const cv::Mat gray = Gray(f.frame.image);
    tracker.Update(f.frame.index, gray);
    FrameBoundaries b = ExtractBoundaries(DetectLineSegments(gray), run.K, f.frame.T_world_camera);
    BoundaryCandidate fake;
    fake.map = {ahead - 0.7 * across, ahead + 0.7 * across};
    if (Cross(fake.map.b - fake.map.a, b.camera - fake.map.a) > 0) std::swap(fake.map.a, fake.map.b);
    fake.range = DistanceToSegment(b.camera, fake.map);
    fake.metres_per_pixel = 0.05;
    b.candidates.push_back(fake);
    const auto merges = out.map.Add(f.frame.index, b, run.K.width / 965.0);
    poses.emplace_back(f.frame.index, f.frame.T_world_camera);
    out.filter.Step(out.map, merges, run.K, PairTracks(tracker.tracks(), poses, f.frame.index, likelihood.frame_gap), b.camera);
  }
  for (const LineCluster& c : out.map.clusters())
    if (c.Distance(ahead) < 0.05 && std::abs(c.direction().dot(across)) > 0.99) out.fake_id = c.id;
  return out;
}

// Its prior says "wall" (boundary evidence is evidence of a wall); the
// tracks on the floor beyond it must overturn that, while the real walls stay.
TEST(EngineStages, FilterRejectsAHandMadeWallAcrossTheFloor) {
  const FakeLineRun run = RunWithALineAcrossTheFloor();
  ASSERT_GE(run.fake_id, 0);
  EXPECT_LT(run.filter.Evidence(run.fake_id), -FilterOptions{}.wall_log_prior - FilterOptions{}.foot_log_prior)
      << "the tracks beyond the line must outweigh its prior";
  for (const Wall& w : run.filter.BestPsm().walls) EXPECT_NE(w.id, run.fake_id);
  EXPECT_GE(run.filter.BestPsm().walls.size(), 2u) << "the corridor's walls stay";
}

// The same line is seen through: the sight lines to the walls beyond it,
// better supported by the tracks, cross it, and a wall there would have
// hidden them. So it may not be picked whatever its evidence.
TEST(EngineStages, ALineAcrossTheFloorIsSeenThroughByTheSightLinesToTheWallsBeyond) {
  const FakeLineRun run = RunWithALineAcrossTheFloor();
  ASSERT_GE(run.fake_id, 0);
  bool found = false;
  for (const ClusterVerdict& v : run.filter.Explain()) {
    if (v.id != run.fake_id) continue;
    found = true;
    EXPECT_TRUE(v.hidden);
    EXPECT_FALSE(v.picked);
  }
  EXPECT_TRUE(found);
}

// A frame's work is bounded by what is near: clusters farther than
// context_radius from the camera are not weighed (their evidence stays as it
// was) while near ones are.
TEST(EngineStages, FilterWeighsOnlyClustersNearTheCamera) {
  const testing::RenderedRun run = testing::RenderDefaultWorld("T", 30, 10, 1);
  BoundaryMap map;
  HypothesisFilter filter;
  PointTracker tracker;
  const LikelihoodOptions likelihood;
  std::deque<std::pair<int, Isometry3>> poses;
  TrackPairs last;
  Vec2 camera_last = Vec2::Zero();
  for (const auto& f : run.frames) {
    const cv::Mat gray = Gray(f.frame.image);
    tracker.Update(f.frame.index, gray);
    const FrameBoundaries b = ExtractBoundaries(DetectLineSegments(gray), run.K, f.frame.T_world_camera);
    const auto merges = map.Add(f.frame.index, b, run.K.width / 965.0);
    poses.emplace_back(f.frame.index, f.frame.T_world_camera);
    last = PairTracks(tracker.tracks(), poses, f.frame.index, likelihood.frame_gap);
    camera_last = b.camera;
    filter.Step(map, merges, run.K, last, camera_last);
  }
  ASSERT_FALSE(last.pairs.empty());
  std::vector<double> before;
  for (const LineCluster& c : map.clusters()) before.push_back(filter.Evidence(c.id));
  HypothesisFilter far = filter, near = filter;
  far.Step(map, {}, run.K, last, camera_last + Vec2(1000, 0));
  near.Step(map, {}, run.K, last, camera_last);
  int changed = 0;
  for (std::size_t i = 0; i < map.clusters().size(); ++i) {
    EXPECT_EQ(far.Evidence(map.clusters()[i].id), before[i]) << "cluster " << map.clusters()[i].id;
    changed += near.Evidence(map.clusters()[i].id) != before[i];
  }
  EXPECT_GT(changed, 0) << "near the camera the same tracks weigh clusters";
  // The hypothesis set near the camera holds every wall of the MAP, and more.
  const Psm set = filter.HypothesisSet(map);
  EXPECT_FALSE(ValidatePsm(set));
  for (const Wall& w : filter.BestPsm().walls)
    EXPECT_TRUE(std::any_of(set.walls.begin(), set.walls.end(), [&](const Wall& s) { return s.id == w.id; })) << "wall " << w.id;
  EXPECT_GT(set.walls.size(), filter.BestPsm().walls.size());
}

}  // namespace
}  // namespace hallway
