#include "engine/hypotheses/hypothesis_filter.h"

#include <gtest/gtest.h>

#include "engine/hypotheses/boundary_test_scenes.h"

#include <algorithm>
#include <numbers>

namespace hallway {
namespace {

using testing_scenes::Candidate;

// The filter's verdict on the cluster at y after `frames` frames that see
// the given boundaries from the origin, with no tracks (so every weighed
// cluster's evidence is its prior alone).
ClusterVerdict VerdictOn(double y, const std::vector<BoundaryCandidate>& seen, int frames) {
  BoundaryMap map;
  HypothesisFilter filter;
  for (int i = 0; i < frames; ++i) {
    FrameBoundaries f;
    f.candidates = seen;
    const auto merges = map.Add(i, f);
    filter.Step(map, merges, PinholeIntrinsics{}, TrackPairs{}, f.camera);
  }
  const auto verdicts = filter.Explain();
  for (const ClusterVerdict& v : verdicts)
    if (std::abs(map.Find(v.id)->offset - y) < 0.05 || std::abs(map.Find(v.id)->offset + y) < 0.05) return v;
  ADD_FAILURE() << "no cluster at y = " << y;
  return {};
}

TEST(EngineHypothesisFilter, ALineSeenOnlyThroughAnotherWallIsNoWall) {
  // A wall 1 m ahead, and a line 3 m ahead that every sighting saw through
  // it: the texture of that wall below the horizon, back-projected beyond it.
  const ClusterVerdict behind = VerdictOn(3.0, {Candidate(1.0, -3, 3), Candidate(3.0, -1, 1)}, 8);
  EXPECT_TRUE(behind.eligible);
  EXPECT_TRUE(behind.hidden);
  EXPECT_FALSE(behind.picked);
  const ClusterVerdict front = VerdictOn(1.0, {Candidate(1.0, -3, 3), Candidate(3.0, -1, 1)}, 8);
  EXPECT_TRUE(front.picked) << "the wall in front is one";
  EXPECT_FALSE(front.hidden);
}

TEST(EngineHypothesisFilter, TheFirstFramesPickWhatEveryFrameSoFarHasSeen) {
  // A 3 m boundary 1 m ahead, seen from the first frame on: picked from the
  // first frame, while a side line first seen at the second frame waits
  // for its frames. Without pick_from_start nothing is a wall before the
  // 4th frame.
  for (bool from_start : {true, false}) {
    FilterOptions options;
    options.pick_from_start = from_start;
    BoundaryMap map;
    HypothesisFilter filter(options);
    for (int i = 0; i < 3; ++i) {
      FrameBoundaries f;
      f.candidates = {Candidate(1.0, -1.5, 1.5)};
      if (i >= 1) {
        BoundaryCandidate side;  // along x = 2, free side towards the camera
        side.map = {{2.0, 3.0}, {2.0, -1.0}};
        side.range = 2.0;
        side.metres_per_pixel = 0.01;
        f.candidates.push_back(side);
      }
      filter.Step(map, map.Add(i, f), PinholeIntrinsics{}, TrackPairs{}, f.camera);
      std::vector<double> walls;
      for (const Wall& w : filter.BestPsm().walls) walls.push_back(w.line.d);
      if (from_start) {
        ASSERT_EQ(walls.size(), 1u) << "frame " << i;
        EXPECT_NEAR(std::abs(walls[0]), 1.0, 1e-6) << "the line seen in every frame, not the one seen since frame 1";
      } else {
        EXPECT_TRUE(walls.empty()) << "frame " << i;
      }
    }
  }
}

TEST(EngineHypothesisFilter, AShortLineNeedsTheTracksToBeAWallALongOneDoesNot) {
  // No tracks, so each line's evidence is its prior alone: under
  // short_length (2 m) the prior is below "no wall".
  const ClusterVerdict line = VerdictOn(1.0, {Candidate(1.0, 0, 1.5)}, 8);
  EXPECT_TRUE(line.eligible);
  EXPECT_LT(line.prior, 0.0);
  EXPECT_FALSE(line.picked) << "1.5 m of boundary evidence, unweighed by any track";
  const ClusterVerdict wall = VerdictOn(1.0, {Candidate(1.0, 0, 3.0)}, 8);
  EXPECT_GT(wall.prior, 0.0);
  EXPECT_TRUE(wall.picked);
}

// A line most of whose sightings had the same surface on both sides in the
// image (a floor joint) has alike_log_prior added: without tracks it is no
// wall, where the same line with a wall above it is one.
TEST(EngineHypothesisFilter, ALineSeenWithTheFloorOnBothSidesNeedsTheTracksToBeAWall) {
  BoundaryCandidate joint = Candidate(1.0, 0, 3.0);
  joint.sides_alike = true;
  const ClusterVerdict line = VerdictOn(1.0, {joint}, 8);
  const ClusterVerdict wall = VerdictOn(1.0, {Candidate(1.0, 0, 3.0)}, 8);
  EXPECT_NEAR(line.prior - wall.prior, FilterOptions{}.alike_log_prior, 1e-12);
  EXPECT_LT(line.prior, 0.0);
  EXPECT_FALSE(line.picked);
  EXPECT_TRUE(wall.picked);
}

// Of a wall's foot and the top of its baseboard, seen 0.8 m behind it on
// the map (as a far wall's are), the farther line is the preferred member
// and the pick, unless it was seen as the top of a band standing on the
// foot: then the foot is. A band's top with no other line in its slot is
// still a wall (it is evidence of the wall it stands on).
TEST(EngineHypothesisFilter, TheTopOfABandStandingOnAWallsFootIsNotPickedOverTheFoot) {
  const BoundaryCandidate foot = Candidate(3.0, -1.5, 1.5);
  BoundaryCandidate top = Candidate(3.8, -1.5, 1.5);
  EXPECT_TRUE(VerdictOn(3.8, {foot, top}, 8).picked) << "the farther line, without the band";
  top.band_top = true;
  const ClusterVerdict top_verdict = VerdictOn(3.8, {foot, top}, 8);
  EXPECT_FALSE(top_verdict.picked);
  EXPECT_NEAR(top_verdict.prior - VerdictOn(3.8, {foot, Candidate(3.8, -1.5, 1.5)}, 8).prior, FilterOptions{}.band_top_log_prior, 1e-12);
  EXPECT_TRUE(VerdictOn(3.0, {foot, top}, 8).picked);
  EXPECT_TRUE(VerdictOn(3.8, {top}, 8).picked) << "alone in its slot";
}

TEST(EngineHypothesisFilter, ALineSeenPastTheEndOfANearerWallStaysAWall) {
  // The nearer wall covers only x in [2, 3]: the rays to the far line pass it.
  const ClusterVerdict far = VerdictOn(3.0, {Candidate(1.0, 2, 3), Candidate(3.0, -1, 1)}, 8);
  EXPECT_FALSE(far.hidden);
  EXPECT_TRUE(far.picked);
}

TEST(EngineHypothesisFilter, ALineRisingFromAWallsFootBehindItIsNoWall) {
  // A wall along y = 1, and a line leaving its foot at x = 0.5 at 15 degrees
  // and running behind it: a texture line of the wall (a door's edge)
  // rising from the foot, back-projected onto the ground beyond. Its near
  // end lies on the wall, within occlusion_margin, the rest behind it, so
  // nothing of it was seen in front of the wall: it is hidden.
  BoundaryCandidate skew;
  skew.map = {{0.5, 1.0}, {0.5 + std::cos(0.26), 1.0 + std::sin(0.26)}};
  skew.range = 1.1;
  skew.metres_per_pixel = 0.01;
  BoundaryMap map;
  HypothesisFilter filter;
  for (int i = 0; i < 8; ++i) {
    FrameBoundaries f;
    f.candidates = {Candidate(1.0, -3, 3), skew};
    filter.Step(map, map.Add(i, f), PinholeIntrinsics{}, TrackPairs{}, f.camera);
  }
  int skews = 0;
  for (const ClusterVerdict& v : filter.Explain()) {
    const LineCluster& c = *map.Find(v.id);
    if (std::abs(c.free_normal.x()) < 0.05) {
      EXPECT_TRUE(v.picked) << "the wall stays";
      continue;
    }
    ++skews;
    EXPECT_TRUE(v.eligible);
    EXPECT_TRUE(v.hidden) << "the line seen on and behind the wall is hidden";
    EXPECT_FALSE(v.picked);
  }
  EXPECT_EQ(skews, 1);
}

TEST(EngineHypothesisFilter, ASideWallSeenPastALineAcrossTheCorridorIsNotHiddenByIt) {
  // A side wall along x = 1 from y = 0.5 to 6 (free space towards the
  // camera), and a line across the corridor at y = 3. The far half of the
  // side wall lies behind the line, so the sight line to its middle crosses
  // it; its near half was seen in front of it, so it is no texture of it.
  BoundaryCandidate side;
  side.map = {{1.0, 6.0}, {1.0, 0.5}};
  side.range = 1.0;
  side.metres_per_pixel = 0.01;
  const ClusterVerdict wall = VerdictOn(1.0, {side, Candidate(3.0, -1, 1)}, 8);
  EXPECT_TRUE(wall.eligible);
  EXPECT_FALSE(wall.hidden);
  EXPECT_TRUE(wall.picked);
}

// Two lines of one wall that the map keeps apart, 0.2 m from each other: a
// far wall's line fitted from sightings decimetres deep per pixel row (y =
// 3.0) and the line of its sightings a pixel row of centimetres deep (y =
// 3.2). Without tracks both score their prior, the nearer one more (the
// geometry takes it for the foot, the two being closer than
// baseboard_gap). The offset of the line that the MAP takes for the wall.
double WallOfTwoLinesMeasuredApart(const FilterOptions& options) {
  BoundaryCandidate rough = Candidate(3.0, -1.5, 1.5), fine = Candidate(3.2, -1.5, 1.5);
  rough.metres_per_pixel = 0.3;
  BoundaryMap map;
  HypothesisFilter filter(options);
  for (int i = 0; i < 8; ++i) {
    FrameBoundaries f;
    f.candidates = {rough, fine};
    filter.Step(map, map.Add(i, f), PinholeIntrinsics{}, TrackPairs{}, f.camera);
  }
  const Psm& psm = filter.BestPsm();
  if (psm.walls.size() != 1) {
    ADD_FAILURE() << psm.walls.size() << " walls, one wanted";
    return 0.0;
  }
  const double offset = std::abs(map.Find(psm.walls[0].id)->offset);
  // The MAP is the most probable hypothesis reported. Where the fine line
  // stands for the rough one, the two are one hypothesis, so the only rival
  // is "no wall"; otherwise the other line is.
  const std::vector<Hypothesis>& hs = filter.hypotheses();
  EXPECT_EQ(hs.size(), 2u);
  for (std::size_t i = 1; i < hs.size(); ++i) {
    EXPECT_LE(hs[i].log_posterior, hs[0].log_posterior) << "rival " << i;
    EXPECT_EQ(hs[i].walls.empty(), std::abs(offset - 3.2) < 0.01) << "rival " << i;
  }
  return offset;
}

TEST(EngineHypothesisFilter, OfTwoLinesOfOneWallTheBetterMeasuredIsTheWall) {
  const FilterOptions options;
  EXPECT_NEAR(WallOfTwoLinesMeasuredApart(options), 3.2, 0.01) << "the rough line lies within its errors of the fine one";
  FilterOptions off = options;
  off.equivalent_sigmas = 0;
  EXPECT_NEAR(WallOfTwoLinesMeasuredApart(off), 3.0, 0.01) << "without equivalents the best score wins";
  FilterOptions tight = options;
  tight.equivalent_margin = 0.5;
  EXPECT_NEAR(WallOfTwoLinesMeasuredApart(tight), 3.0, 0.01) << "the fine line scores a nat less than the rough one's";
}

// The cluster of the map whose line lies `offset` from the origin (either side).
const LineCluster* ClusterAtOffset(const BoundaryMap& map, double offset) {
  for (const LineCluster& c : map.clusters())
    if (std::abs(std::abs(c.offset) - offset) < 0.05) return &c;
  return nullptr;
}

// Drives a camera 0.55 m up the y axis in 12 frames. Every frame sees the
// boundaries `seen` (ranged from the camera); from the 5th frame on, the
// tracks are the `points` in view at both frames, moved exactly as the
// camera moved over the last 4.
// Frames first .. first + 11 of the drive, which goes on at the same pace.
void DriveUpTheYAxis(BoundaryMap& map, HypothesisFilter& filter, std::vector<BoundaryCandidate> seen, const std::vector<Vec3>& points,
                     int first = 0) {
  const PinholeIntrinsics K;
  const CameraMount mount;
  auto pose = [&](int i) { return CameraPoseOnRobot({0, 0.05 * i, std::numbers::pi / 2}, mount); };
  for (int i = first; i < first + 12; ++i) {
    FrameBoundaries f;
    f.camera = pose(i).translation().head<2>();
    for (BoundaryCandidate& c : seen) c.range = c.map.a.y() - f.camera.y();
    f.candidates = seen;
    const auto merges = map.Add(i, f);
    TrackPairs pairs;
    if (i >= first + 4) {
      pairs.frame_before = i - 4;
      pairs.T_world_before = pose(i - 4);
      pairs.T_world_now = pose(i);
      int id = 0;
      for (const Vec3& p : points) {
        const auto before = K.Project(pairs.T_world_before.inverse() * p), now = K.Project(pairs.T_world_now.inverse() * p);
        if (before && now && before->x() > 0 && before->x() < K.width && before->y() > 0 && before->y() < K.height)
          pairs.pairs.push_back({*before, *now, id++});
      }
    }
    filter.Step(map, merges, K, pairs, f.camera);
  }
}

// A wall's foot along y = 2 with an opening at |x| < 0.5 that a floor joint
// crosses on the same line, so every frame sees one boundary from x = -3
// to 3; a far wall along y = 4 seen through the opening. The camera drives
// up the corridor's axis towards it; the tracks are points on both walls
// and the floor, moved exactly as the camera moves. The sight lines to the
// far wall cross the joint, so that stretch is no wall, but the rest of the
// line (under a fifth of it is crossed) is: the wall is built with the
// opening open. Rejecting the whole line at any 2 crossing sightings (the
// rule before, seen_through_fraction 0) loses the wall.
TEST(EngineHypothesisFilter, AFloorJointAcrossAnOpeningIsCutOutOfTheWallItContinues) {
  std::vector<Vec3> points;
  for (double z = 0.1; z < 1.9; z += 0.3) {
    for (double x = -2.8; x <= 2.8; x += 0.35)
      if (std::abs(x) > 0.6) points.push_back({x, 2.0, z});  // the near wall, either side of the opening
    for (double x = -0.9; x <= 0.9; x += 0.15) points.push_back({x, 4.0, z});  // the far wall
  }
  for (double y = 0.8; y < 3.9; y += 0.3)
    for (double x = -0.4; x <= 0.4; x += 0.2) points.push_back({x, y, 0.0});  // the floor, through the opening
  BoundaryMap map;
  HypothesisFilter filter;
  DriveUpTheYAxis(map, filter, {Candidate(2.0, -6.0, 6.0), Candidate(4.0, -1.0, 1.0)}, points);
  const LineCluster* near = ClusterAtOffset(map, 2.0);
  ASSERT_NE(near, nullptr);
  const Psm& psm = filter.BestPsm();
  const Wall* wall = psm.FindWall(near->id);
  ASSERT_NE(wall, nullptr) << "the wall either side of the opening stays";
  ASSERT_EQ(wall->segments.size(), 2u) << "the joint across the opening is cut out";
  for (const WallSegment& s : wall->segments)
    for (const Vec2& p : {s.first.p, s.second.p}) EXPECT_GT(std::abs(p.x()), 0.2) << "no end inside the opening's middle";
  EXPECT_EQ(psm.walls.size(), 2u) << "and the far wall is one";
}

// The scene above with the joint's line 10 m long (x in [-5, 5]) and the
// far wall's boundary seen over x in [-1, 1] for the drive's first 12
// frames: under a fifth of the line is seen through, so the joint is cut
// out and the tracks on the wall either side come to support the line
// (the floor is bare). The next 12 frames see the far wall's boundary over
// x in [-2, 2], whose sight lines cross more than a fifth of the line.
// What the filter makes of the line when a member the tracks support by
// more than `keep` nats is only cut, never rejected whole.
struct CrossedWall {
  double evidence = 0.0;  // of the line, when the far wall's boundary widened
  int segments = 0;       // of its wall in the MAP at the end (0: no wall)
};
CrossedWall WallBesideAWideningView(double keep) {
  std::vector<Vec3> points;
  for (double z = 0.1; z < 1.9; z += 0.3) {
    for (double x = -4.8; x <= 4.8; x += 0.2)
      if (std::abs(x) > 0.6) points.push_back({x, 2.0, z});
    for (double x = -1.0; x <= 1.0; x += 0.1) points.push_back({x, 4.0, z});  // seen through the opening
  }
  BoundaryMap map;
  FilterOptions options;
  options.seen_through_keep_evidence = keep;
  HypothesisFilter filter(options);
  DriveUpTheYAxis(map, filter, {Candidate(2.0, -5.0, 5.0), Candidate(4.0, -1.0, 1.0)}, points);
  CrossedWall out;
  if (const LineCluster* c = ClusterAtOffset(map, 2.0)) out.evidence = filter.Evidence(c->id);
  DriveUpTheYAxis(map, filter, {Candidate(2.0, -5.0, 5.0), Candidate(4.0, -2.0, 2.0)}, points, 12);
  if (const LineCluster* c = ClusterAtOffset(map, 2.0))
    if (const Wall* w = filter.BestPsm().FindWall(c->id)) out.segments = static_cast<int>(w->segments.size());
  return out;
}

TEST(EngineHypothesisFilter, AWallTheTracksSupportIsCutWhereSeenThroughNotLostWhole) {
  const double keep = FilterOptions{}.seen_through_keep_evidence;
  const CrossedWall kept = WallBesideAWideningView(keep);
  ASSERT_GT(kept.evidence, keep) << "the tracks support the line before the far wall's boundary widens";
  EXPECT_EQ(kept.segments, 2) << "the wall either side of the opening stays, the joint across it cut out";
  EXPECT_EQ(WallBesideAWideningView(1e9).segments, 0) << "rejected whole, more than a fifth of it seen through";
}

// Tracked points of a hall along y: its side walls at x = -2.4 and 2.4 (to
// y = 6.5, up to 1.9 m high) and its floor up to y = floor_to.
std::vector<Vec3> HallPoints(double floor_to) {
  std::vector<Vec3> points;
  for (double y = 0.8; y < 6.5; y += 0.35)
    for (double z = 0.1; z < 1.9; z += 0.3) points.push_back({-2.4, y, z}), points.push_back({2.4, y, z});
  for (double y = 0.8; y < floor_to; y += 0.3)
    for (double x = -2.2; x <= 2.2; x += 0.2) points.push_back({x, y, 0.0});
  return points;
}

// The boundary x = x from y0 to y1 (free space on its right).
BoundaryCandidate Along(double x, double y0, double y1) {
  BoundaryCandidate c;
  c.map = {{x, y0}, {x, y1}};
  c.metres_per_pixel = 0.01;
  return c;
}

// A hall along y between side walls at x = -2.4 and 2.4 (to y = 6.5), a
// floor joint along it at x = 0.6 (to y = 7; 1.8 m from the right wall,
// so it competes with neither wall), and a short line across it at y = 6
// (x in [-0.6, 1]) that no wall's sight line crosses: those to the side
// walls pass its ends. The camera drives up the hall's axis; the tracks
// are points on the side walls and the floor. The sight lines to the right
// wall cross the joint, so it is seen through, and the tracks refute it as
// a wall: it is a floor line. The sight lines to its far part cross the
// line across the hall, which is then seen through too.
ClusterVerdict LineAcrossAHallWithAFloorJointBeyondIt(bool floor_lines) {
  const std::vector<Vec3> points = HallPoints(9.0);
  FilterOptions options;
  options.floor_lines = floor_lines;
  BoundaryMap map;
  HypothesisFilter filter(options);
  DriveUpTheYAxis(map, filter, {Along(-2.4, 0.5, 6.5), Along(2.4, 6.5, 0.5), Along(0.6, 7.0, 0.5), Candidate(6.0, -0.6, 1.0)}, points);
  for (const ClusterVerdict& v : filter.Explain())
    if (std::abs(std::abs(map.Find(v.id)->offset) - 6.0) < 0.05) return v;
  ADD_FAILURE() << "no cluster across the hall";
  return {};
}

TEST(EngineHypothesisFilter, ALineAcrossTheHallIsSeenThroughWhereAFloorJointWasSeenBeyondIt) {
  const ClusterVerdict across = LineAcrossAHallWithAFloorJointBeyondIt(true);
  EXPECT_TRUE(across.eligible);
  EXPECT_TRUE(across.hidden) << "the joint was seen beyond it";
  EXPECT_FALSE(across.picked);
  EXPECT_FALSE(LineAcrossAHallWithAFloorJointBeyondIt(false).hidden) << "without the floor lines, nothing was seen past it";
}

// The walls of the MAP after a camera drives 0.55 m up the y axis past a
// far wall A (y = 4, x in [-1.2, 0.8]) and a nearer wall B on the right
// (y = 2.6, x in [1, 2.2]), both facing the camera, with a floor joint F
// (y = 3.25, x in [-1.2, 2.2]) between them. F competes with both (parallel, overlapping,
// 0.65 - 0.75 m apart), so the three are one slot, but A and B do not
// overlap, so they do not compete. The tracks are points on A, on B and on
// the floor, moved exactly as the camera moves: the floor beyond F refutes
// it, and B explains points that A, the slot's pick, cannot.
std::vector<double> WallsAtTwoDepthsChainedByAFloorJoint(const FilterOptions& options) {
  std::vector<Vec3> points;
  for (double z = 0.1; z < 1.9; z += 0.3) {
    for (double x = -1.1; x <= 0.7; x += 0.15) points.push_back({x, 4.0, z});
    for (double x = 1.05; x <= 2.15; x += 0.1) points.push_back({x, 2.6, z});
  }
  for (double y = 0.8; y < 3.95; y += 0.15)
    for (double x = -1.1; x <= 0.7; x += 0.2) points.push_back({x, y, 0.0});
  for (double y = 0.8; y < 2.55; y += 0.15)
    for (double x = 1.05; x <= 2.15; x += 0.2) points.push_back({x, y, 0.0});
  BoundaryMap map;
  HypothesisFilter filter(options);
  DriveUpTheYAxis(map, filter, {Candidate(4.0, -1.2, 0.8), Candidate(2.6, 1.0, 2.2), Candidate(3.25, -1.2, 2.2)}, points);
  std::vector<double> depths;
  for (const Wall& w : filter.BestPsm().walls) depths.push_back(std::abs(map.Find(w.id)->offset));
  std::sort(depths.begin(), depths.end());
  return depths;
}

TEST(EngineHypothesisFilter, TwoWallsThatDoNotCompeteAreBothPickedFromTheSlotAFloorJointChains) {
  const std::vector<double> depths = WallsAtTwoDepthsChainedByAFloorJoint(FilterOptions{});
  ASSERT_EQ(depths.size(), 2u) << "B and A, not the joint";
  EXPECT_NEAR(depths[0], 2.6, 0.05);
  EXPECT_NEAR(depths[1], 4.0, 0.05);
  FilterOptions one_pick;
  one_pick.extra_walls = false;
  EXPECT_EQ(WallsAtTwoDepthsChainedByAFloorJoint(one_pick).size(), 1u) << "one pick a slot loses a wall";
}

// B is the slot's pick while the camera sees it (the floor joint F chains
// it to A's slot, A not yet seen); then B leaves the view, A comes into it
// and overtakes B as the pick. What B explained while it was the pick,
// with the rest of the MAP in place, is its evidence beside the MAP, so it
// stays a wall beside A, which it does not compete with. Counting B's
// evidence beside the MAP only from when it stopped being the pick left it
// out: a crossing corridor's near wall lost to the far end wall its floor
// joints chain it to.
TEST(EngineHypothesisFilter, AWallThatWasTheSlotsPickStaysAWallBesideTheWallThatOvertakesIt) {
  std::vector<Vec3> on_b, on_a;
  for (double z = 0.1; z < 1.9; z += 0.3) {
    for (double x = 1.05; x <= 2.15; x += 0.1) on_b.push_back({x, 2.6, z});
    for (double x = -1.1; x <= 0.7; x += 0.15) on_a.push_back({x, 4.0, z});
  }
  for (double y = 0.8; y < 2.55; y += 0.15)
    for (double x = 1.05; x <= 2.15; x += 0.2) on_b.push_back({x, y, 0.0});
  for (double y = 0.8; y < 3.95; y += 0.15)
    for (double x = -1.1; x <= 0.7; x += 0.2) on_a.push_back({x, y, 0.0});
  BoundaryMap map;
  HypothesisFilter filter;
  auto depths = [&] {
    std::vector<double> out;
    for (const Wall& w : filter.BestPsm().walls) out.push_back(std::abs(map.Find(w.id)->offset));
    std::sort(out.begin(), out.end());
    return out;
  };
  DriveUpTheYAxis(map, filter, {Candidate(2.6, 1.0, 2.2), Candidate(3.25, -1.2, 2.2)}, on_b);
  ASSERT_EQ(depths().size(), 1u);
  EXPECT_NEAR(depths()[0], 2.6, 0.05) << "B, the slot's pick";
  for (int first : {12, 24}) DriveUpTheYAxis(map, filter, {Candidate(4.0, -1.2, 0.8), Candidate(3.25, -1.2, 2.2)}, on_a, first);
  const std::vector<double> walls = depths();
  ASSERT_EQ(walls.size(), 2u) << "A and B, not the joint";
  EXPECT_NEAR(walls[0], 2.6, 0.05);
  EXPECT_NEAR(walls[1], 4.0, 0.05);
}

// A hall along y between walls at x = -2.4 and 2.4 (to y = 6.5) and a 3 m
// line across it at y = 8, past the walls' ends; the camera drives up the
// hall's axis; the tracks are points on the walls and the floor up to y =
// 5. No track's ray reaches the line before it meets the ground or leaves
// the hall: the tracks never test it, a floor joint far down a corridor
// seen past its walls. Its prior alone made it a wall.
std::vector<double> WallsOfAHallWithALineNoTrackReaches(const FilterOptions& options) {
  const std::vector<Vec3> points = HallPoints(5.0);
  BoundaryMap map;
  HypothesisFilter filter(options);
  DriveUpTheYAxis(map, filter, {Along(-2.4, 0.5, 6.5), Along(2.4, 6.5, 0.5), Candidate(8.0, -1.5, 1.5)}, points);
  std::vector<double> out;
  for (const Wall& w : filter.BestPsm().walls) out.push_back(std::abs(map.Find(w.id)->offset));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(EngineHypothesisFilter, ALineNoTrackEverReachesIsNoWall) {
  const std::vector<double> walls = WallsOfAHallWithALineNoTrackReaches(FilterOptions{});
  ASSERT_EQ(walls.size(), 2u) << "the two side walls the tracks test, not the line across";
  EXPECT_NEAR(walls[0], 2.4, 0.05);
  EXPECT_NEAR(walls[1], 2.4, 0.05);
  FilterOptions off;
  off.untested_frames = 0;
  const std::vector<double> all = WallsOfAHallWithALineNoTrackReaches(off);
  ASSERT_EQ(all.size(), 3u) << "without the untested prior, its wall prior makes it a wall";
  EXPECT_NEAR(all[2], 8.0, 0.05);
}

// A hall along y (side walls at x = -2.4 and 2.4); the right wall's foot
// was seen up to y = 6 only, the top of its baseboard (x = 2.64, 0.24 m
// behind it, over the whole foot) up to y = 8, as at far range where LSD
// follows the top, not the foot. The camera drives up the hall's axis. The
// far end of the MAP's right wall, as its own evidence or with its
// baseboard's, carried along the sight lines onto the foot's line.
double FarEndOfAWallWhoseBaseboardWasSeenFarther(bool borrow) {
  FilterOptions options;
  options.borrow_baseboard = borrow;
  BoundaryMap map;
  HypothesisFilter filter(options);
  DriveUpTheYAxis(map, filter, {Along(-2.4, 0.5, 6.5), Along(2.4, 6.0, 0.5), Along(2.64, 8.0, 0.6)}, HallPoints(6.0));
  double far = 0.0;
  for (const Wall& w : filter.BestPsm().walls)
    for (const WallSegment& s : w.segments)
      if (std::abs(s.first.p.x() - 2.4) < 0.05) far = std::max({far, s.first.p.y(), s.second.p.y()});
  return far;
}

TEST(EngineHypothesisFilter, AWallTakesItsBaseboardsEvidencePastItsFarEnd) {
  // The last camera (y = 0.55) saw the top's end at (2.64, 8) along the
  // ray that crosses the foot's line at y = 0.55 + 7.45 * 2.4 / 2.64.
  EXPECT_NEAR(FarEndOfAWallWhoseBaseboardWasSeenFarther(true), 0.55 + 7.45 * 2.4 / 2.64, 0.05);
  EXPECT_NEAR(FarEndOfAWallWhoseBaseboardWasSeenFarther(false), 6.0, 0.05) << "its own evidence alone";
}

}  // namespace
}  // namespace hallway
