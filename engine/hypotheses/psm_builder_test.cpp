#include "engine/hypotheses/psm_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

namespace hallway {
namespace {

// One frame seeing the boundary y = 1 from x = 0 to x = x_end (free space,
// the camera, below it) from `camera`; when `end_seen`, the evidence ends
// inside the image at the foot of a vertical edge.
FrameBoundaries Sighting(double x_end, Vec2 camera, bool end_seen) {
  BoundaryCandidate c;
  c.map = {{0, 1}, {x_end, 1}};
  c.range = 1.0;
  c.metres_per_pixel = 0.01;
  c.image = {{100, 150}, {400, 150}};
  c.end_inside[1] = end_seen;
  FrameBoundaries f;
  f.camera = camera;
  f.candidates = {c};
  if (end_seen) f.verticals.push_back({{{400, 60}, {400, 150}}, false, {}});
  return f;
}

// The x of the wall's far end after the frames' evidence.
double FarEnd(const std::vector<FrameBoundaries>& frames) {
  BoundaryMap map;
  for (std::size_t i = 0; i < frames.size(); ++i) map.Add(static_cast<int>(i), frames[i]);
  EXPECT_EQ(map.clusters().size(), 1u);
  const Psm psm = BuildPsm(map, {map.clusters().front().id});
  EXPECT_EQ(psm.walls.size(), 1u);
  if (psm.walls.empty() || psm.walls.front().segments.size() != 1) return -1.0;
  const WallSegment& s = psm.walls.front().segments.front();
  return std::max(s.first.p.x(), s.second.p.x());
}

TEST(EnginePsmBuilder, BorrowedEvidenceJoinsTheWallsOwnBeforeItIsBuilt) {
  BoundaryMap map;
  map.Add(0, Sighting(2.0, {0, 0}, false));
  const int id = map.clusters().front().id;
  const BorrowedEvidence borrowed = {{id, {{2.0, 2.9}}}};
  const Psm psm = BuildPsm(map, {id}, {}, {}, borrowed);
  ASSERT_EQ(psm.walls.size(), 1u);
  ASSERT_EQ(psm.walls.front().segments.size(), 1u);
  const WallSegment& s = psm.walls.front().segments.front();
  EXPECT_NEAR(std::max(s.first.p.x(), s.second.p.x()), 2.9, 1e-9) << "the borrowed stretch carries the end on";
  EXPECT_NEAR(std::min(s.first.p.x(), s.second.p.x()), 0.0, 1e-9);
  const Psm other = BuildPsm(map, {id}, {}, {}, {{id + 1, {{2.0, 2.9}}}});
  ASSERT_EQ(other.walls.size(), 1u);
  const WallSegment& o = other.walls.front().segments.front();
  EXPECT_NEAR(std::max(o.first.p.x(), o.second.p.x()), 2.0, 1e-9) << "another cluster's stretch is not this wall's";
}

TEST(EnginePsmBuilder, AWallEndsWhereItsVerticalEdgeWasSeenFromSeveralBearings) {
  // The union of the evidence reaches 3 m (one far, imprecise sighting);
  // three cameras saw the evidence end at 2.6 m under a vertical edge.
  const double x = FarEnd({Sighting(3.0, {0, 0}, false), Sighting(2.6, {0, 0}, true), Sighting(2.6, {1.5, -1}, true), Sighting(2.6, {2.5, -0.5}, true)});
  EXPECT_NEAR(x, 2.6, 0.02);
}

TEST(EnginePsmBuilder, AFarSightingsOvershootOfMoreThanHalfAMetreStillGivesWayToTheSightedEnd) {
  // One far frame ran the line on 0.8 m past the end (3 rows of depth at
  // 7.5 m, 482 wide); the end sightings 0.8 m short of the union's end are
  // still within end_reach of it.
  const std::vector<FrameBoundaries> frames = {Sighting(3.4, {0, 0}, false), Sighting(2.6, {0, 0}, true), Sighting(2.6, {1.5, -1}, true),
                                               Sighting(2.6, {2.5, -0.5}, true)};
  EXPECT_NEAR(FarEnd(frames), 2.6, 0.02);
}

// A camera walking towards a wall's end sees it at a grazing angle: the
// bearings from the end to three cameras 1 m apart on its way differ by
// 0.023 rad, under end_parallax, but at that angle (sine 0.066) an
// occlusion would have moved along the line far more than the sightings do.
TEST(EnginePsmBuilder, AnEndSeenAtAGrazingAngleNeedsLessParallaxToTrimAnOvershoot) {
  const Vec2 cameras[3] = {{-5.0, 0.5}, {-4.0, 0.5}, {-3.0, 0.5}};
  auto frames = [&](double union_end) {
    return std::vector<FrameBoundaries>{Sighting(union_end, cameras[0], false), Sighting(2.6, cameras[0], true), Sighting(2.6, cameras[1], true),
                                        Sighting(2.6, cameras[2], true)};
  };
  EXPECT_NEAR(FarEnd(frames(3.05)), 2.6, 0.02);
  // An end 0.8 m in from the evidence's needs the full parallax.
  EXPECT_NEAR(FarEnd(frames(3.4)), 3.4, 0.02);
}

TEST(EnginePsmBuilder, SightingsFromOneBearingOrDisagreeingLeaveTheEndWhereTheEvidenceEnds) {
  // From one place the end of an occluded line and a wall's end look alike.
  EXPECT_NEAR(FarEnd({Sighting(3.0, {0, 0}, false), Sighting(2.6, {0, 0}, true), Sighting(2.6, {0, 0}, true), Sighting(2.6, {0, 0}, true)}),
              3.0, 0.02);
  // Where a nearer wall hides the line, the end moves with the camera.
  EXPECT_NEAR(FarEnd({Sighting(3.0, {0, 0}, false), Sighting(2.3, {0, 0}, true), Sighting(2.6, {1.5, -1}, true), Sighting(2.85, {2.5, -0.5}, true)}),
              3.0, 0.02);
}

// One frame seeing the boundary from a to b (free space on its right) from
// `camera`, its ends seen inside the image or cut by the image border.
FrameBoundaries Seen(Vec2 a, Vec2 b, Vec2 camera, bool a_inside, bool b_inside) {
  BoundaryCandidate c;
  c.map = {a, b};
  c.range = 1.0;
  c.metres_per_pixel = 0.01;
  c.image = {{100, 150}, {400, 150}};
  c.end_inside[0] = a_inside;
  c.end_inside[1] = b_inside;
  FrameBoundaries f;
  f.camera = camera;
  f.candidates = {c};
  return f;
}

// The corner of a corridor's end: wall A along y = 1 (going +x), wall B
// along x = 3 (going -y), free space at x < 3, y < 1; both walls' evidence
// stops 0.2 m short of the corner. The type of A's end there and of B's.
std::pair<EndpointType, EndpointType> CornerTypes(bool b_seen_ending) {
  BoundaryMap map;
  map.Add(0, Seen({0, 1}, {2.8, 1}, {0, 0}, false, true));
  map.Add(1, Seen({3, 0.8}, {3, -2}, {0, 0}, b_seen_ending, false));
  EXPECT_EQ(map.clusters().size(), 2u);
  std::vector<int> ids;
  for (const LineCluster& c : map.clusters()) ids.push_back(c.id);
  const Psm psm = BuildPsm(map, ids);
  EXPECT_EQ(psm.walls.size(), 2u);
  if (psm.walls.size() != 2 || psm.walls[0].segments.size() != 1 || psm.walls[1].segments.size() != 1) return {};
  return {psm.walls[0].segments[0].second.type, psm.walls[1].segments[0].first.type};
}

// A wall seen ending at a vertical edge with no wall behind it ends
// occluding, but only where walls would be seen behind it: near the edge of
// the range nothing behind is seen either way (the wall may go on past it).
TEST(EnginePsmBuilder, AnEndWithNothingBehindIsOccludingOnlyWellInsideTheRange) {
  auto far_end_type = [](double x_end, const PsmBuilderOptions& o) {
    BoundaryMap map;
    map.Add(0, Sighting(x_end, {0, 0}, true));
    const Psm psm = BuildPsm(map, {map.clusters().front().id}, o);
    EXPECT_EQ(psm.walls.size(), 1u);
    const WallSegment& s = psm.walls.front().segments.front();
    return s.first.p.x() > s.second.p.x() ? s.first.type : s.second.type;
  };
  const PsmBuilderOptions o;  // range 10 m, behind_free 0.5 m
  EXPECT_EQ(far_end_type(3.0, o), EndpointType::kOccluding);
  EXPECT_EQ(far_end_type(9.3, o), EndpointType::kOccluding) << "9.35 m away: 0.65 m of the range behind it";
  EXPECT_EQ(far_end_type(9.6, o), EndpointType::kIndefinite) << "9.65 m away: walls behind it would lie beyond the range";
  PsmBuilderOptions wider = o;
  wider.range = 12.0;
  EXPECT_EQ(far_end_type(9.6, wider), EndpointType::kOccluding);
}

// The far wall F of a junction, along y = 4 from x = -1 to 2, seen from
// (0.3, 0) ending at x = -1 under a vertical edge; a nearer wall N along y =
// 2 up to x = -0.5, whose edge hides F from x = -1.3 on. The rays past F's
// end go on behind it for 0.3 m, then meet N: F was seen ending where N hid
// it, short by what LSD lost beside N's vertical edge (unless a camera saw
// the rays past the end go on behind). The end of F (its
// first, x, and type) as built, after the frames from `cameras`.
std::pair<double, EndpointType> EndOfAWallSeenPastANearerWallsEdge(const PsmBuilderOptions& o, const std::vector<Vec2>& cameras = {{0.3, 0}}) {
  BoundaryMap map;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    FrameBoundaries f;
    f.camera = cameras[i];
    BoundaryCandidate far;
    far.map = {{-1, 4}, {2, 4}};
    far.range = 4.0;
    far.metres_per_pixel = 0.01;
    far.image = {{100, 150}, {400, 150}};
    far.end_inside[0] = true;
    BoundaryCandidate near;
    near.map = {{-3, 2}, {-0.5, 2}};
    near.range = 2.0;
    near.metres_per_pixel = 0.01;
    near.image = {{10, 250}, {90, 250}};
    f.candidates = {far, near};
    f.verticals.push_back({{{100, 60}, {100, 150}}, false, {}});
    map.Add(static_cast<int>(i), f);
  }
  EXPECT_EQ(map.clusters().size(), 2u);
  std::vector<int> ids;
  for (const LineCluster& c : map.clusters()) ids.push_back(c.id);
  const Psm psm = BuildPsm(map, ids, o);
  for (const Wall& w : psm.walls)
    if (std::abs(w.segments.front().first.p.y() - 4.0) < 1e-6) return {w.segments.front().first.p.x(), w.segments.front().first.type};
  ADD_FAILURE() << "no wall along y = 4";
  return {};
}

TEST(EnginePsmBuilder, AnEndANearerWallsEdgeHidJustPastItIsCarriedToThatEdgeIndefinite) {
  const auto [x, type] = EndOfAWallSeenPastANearerWallsEdge(PsmBuilderOptions{});
  EXPECT_NEAR(x, -1.3, 0.02) << "carried to the sight line past N's edge";
  EXPECT_EQ(type, EndpointType::kIndefinite);
  PsmBuilderOptions off;
  off.occluder_reach = 0;
  const auto [x_off, type_off] = EndOfAWallSeenPastANearerWallsEdge(off);
  EXPECT_NEAR(x_off, -1.0, 1e-6);
  EXPECT_EQ(type_off, EndpointType::kOccluding) << "the rays just past it went on behind";
  PsmBuilderOptions short_reach;
  short_reach.occluder_reach = 0.2;
  EXPECT_EQ(EndOfAWallSeenPastANearerWallsEdge(short_reach).second, EndpointType::kOccluding) << "N's edge hides it 0.3 m past the end";
  // Seen ending there from (1.5, 0) too, past N's edge with nothing behind
  // for 0.5 m: the wall was seen ending against what lies behind it.
  const auto [x_both, type_both] = EndOfAWallSeenPastANearerWallsEdge(PsmBuilderOptions{}, {{0.3, 0}, {1.5, 0}});
  EXPECT_NEAR(x_both, -1.0, 1e-6);
  EXPECT_EQ(type_both, EndpointType::kOccluding);
}

TEST(EnginePsmBuilder, TwoWallsSeenEndingNearTheirIntersectionMeetInADihedralCorner) {
  const auto [a, b] = CornerTypes(true);
  EXPECT_EQ(a, EndpointType::kDihedral);
  EXPECT_EQ(b, EndpointType::kDihedral);
}

// The corridor's end of CornerTypes, and C, a short line 12 degrees off B
// that leaves A's end nearer their lines' intersection than B does, and
// crosses B 0.33 m below the corner: C's part behind B is cut, and the
// 0.34 m left is too short to be a segment. A wall the building leaves
// without a piece takes no part in it: A and B meet at their corner.
// Snapped to C, A's end stayed dihedral at a corner with nothing, 0.07 m
// short of B's line, and B's end was left free.
TEST(EnginePsmBuilder, AWallTheBuildingLeavesWithoutAPieceMakesNoCorner) {
  BoundaryMap map;
  map.Add(0, Seen({0, 1}, {2.8, 1}, {0, 0}, false, true));
  map.Add(1, Seen({3, 0.85}, {3, -2}, {0, 0}, true, false));
  map.Add(2, Seen({2.9333, 0.98}, {3.0247, 0.55}, {0, 0}, true, false));
  ASSERT_EQ(map.clusters().size(), 3u);
  std::vector<int> ids;
  for (const LineCluster& c : map.clusters()) ids.push_back(c.id);
  const Psm psm = BuildPsm(map, ids);
  ASSERT_EQ(psm.walls.size(), 2u) << "C is left without a piece";
  ASSERT_EQ(psm.walls[0].segments.size(), 1u);
  ASSERT_EQ(psm.walls[1].segments.size(), 1u);
  const Endpoint& a = psm.walls[0].segments[0].second;
  const Endpoint& b = psm.walls[1].segments[0].first;
  EXPECT_EQ(a.type, EndpointType::kDihedral);
  EXPECT_EQ(b.type, EndpointType::kDihedral);
  EXPECT_NEAR((a.p - Vec2(3, 1)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((b.p - Vec2(3, 1)).norm(), 0.0, 1e-6);
}

TEST(EnginePsmBuilder, AWallCutByTheImageBorderNearTheCornerMakesNoDihedral) {
  // B was only ever seen with the corner outside the image (the far side of
  // an opening passed by): it was not seen up to the corner.
  const auto [a, b] = CornerTypes(false);
  EXPECT_NE(a, EndpointType::kDihedral);
  EXPECT_EQ(b, EndpointType::kIndefinite);
}

TEST(EnginePsmBuilder, AWallPokingThroughAnotherIsCutWhereTheyCross) {
  // Wall A along y = 1 (free space below), x from 0 to 3; a line across
  // the floor, B along x = 2 (going -y, free space at x < 2), from y = 1.3
  // down to y = -1: B runs 0.3 m on behind A. Walls do not pass through
  // each other, so B's 0.3 m beyond A is cut off at y = 1 (and A stays whole).
  BoundaryMap map;
  map.Add(0, Seen({0, 1}, {3, 1}, {0, 0}, false, false));
  map.Add(1, Seen({2, 1.3}, {2, -1}, {0, 0}, false, false));
  ASSERT_EQ(map.clusters().size(), 2u);
  const Psm psm = BuildPsm(map, {map.clusters()[0].id, map.clusters()[1].id});
  ASSERT_EQ(psm.walls.size(), 2u);
  ASSERT_EQ(psm.walls[0].segments.size(), 1u);
  ASSERT_EQ(psm.walls[1].segments.size(), 1u);
  EXPECT_NEAR(psm.walls[0].segments[0].first.p.x(), 0.0, 1e-6);
  EXPECT_NEAR(psm.walls[0].segments[0].second.p.x(), 3.0, 1e-6);
  EXPECT_NEAR(psm.walls[1].segments[0].first.p.y(), 1.0, 1e-6);
  EXPECT_EQ(psm.walls[1].segments[0].first.type, EndpointType::kIndefinite);
  EXPECT_NEAR(psm.walls[1].segments[0].second.p.y(), -1.0, 1e-6);
}

TEST(EnginePsmBuilder, TwoWallsOvershootingAnOutsideCornerAreCutBackToIt) {
  // The outside corner of a block at x < 2, y < 1: wall A along y = 1
  // (free space above), seen from x = 2.2 to 0, and wall B along x = 2
  // (free space on the right), seen from y = -1 to 1.5; each runs on past
  // the corner into the free space (0.2 and 0.5 m). Each wall's body lies
  // on the other's back side, so the parts on the back sides are not what
  // poked through: the two overshoots are cut, and both walls end at the
  // corner. Cutting the shorter part on a back side, as for a wall poking
  // through another, took A's body and left its 0.2 m overshoot.
  BoundaryMap map;
  map.Add(0, Seen({2.2, 1}, {0, 1}, {3, 3}, false, false));
  map.Add(1, Seen({2, -1}, {2, 1.5}, {3, 3}, false, false));
  ASSERT_EQ(map.clusters().size(), 2u);
  const Psm psm = BuildPsm(map, {map.clusters()[0].id, map.clusters()[1].id});
  ASSERT_EQ(psm.walls.size(), 2u);
  ASSERT_EQ(psm.walls[0].segments.size(), 1u);
  ASSERT_EQ(psm.walls[1].segments.size(), 1u);
  const WallSegment& a = psm.walls[0].segments[0];
  const WallSegment& b = psm.walls[1].segments[0];
  EXPECT_NEAR(a.first.p.x(), 2.0, 1e-6);
  EXPECT_NEAR(a.second.p.x(), 0.0, 1e-6);
  EXPECT_NEAR(b.first.p.y(), -1.0, 1e-6);
  EXPECT_NEAR(b.second.p.y(), 1.0, 1e-6);
  EXPECT_EQ(a.first.type, EndpointType::kOccluding) << "a reflex corner: each end occluding";
  EXPECT_EQ(b.second.type, EndpointType::kOccluding);
}

TEST(EnginePsmBuilder, TwoEstimatesOfOneWallCrossingAtAShallowAngleAreNoCorner) {
  // A along y = 1 from x = 0 to 3, and B, 8 degrees off it, crossing it at
  // x = 2.5 (another estimate of the same wall). Each wall's part in front
  // of the other is shorter than both parts behind, as at an outside
  // corner, but walls this close in angle make no corner: B's part behind
  // A, the shorter of the two behind, is cut, as for a wall poking through
  // another, and A stays whole.
  const double t = std::tan(8 * std::numbers::pi / 180);
  BoundaryMap map;
  map.Add(0, Seen({0, 1}, {3, 1}, {1, 0}, false, false));
  map.Add(1, Seen({2.3, 1 - 0.2 * t}, {4.5, 1 + 2 * t}, {1, 0}, false, false));
  ASSERT_EQ(map.clusters().size(), 2u);
  const Psm psm = BuildPsm(map, {map.clusters()[0].id, map.clusters()[1].id});
  ASSERT_FALSE(psm.walls.empty());
  ASSERT_EQ(psm.walls[0].segments.size(), 1u);
  EXPECT_NEAR(psm.walls[0].segments[0].first.p.x(), 0.0, 1e-6);
  EXPECT_NEAR(psm.walls[0].segments[0].second.p.x(), 3.0, 1e-6);
}

TEST(EnginePsmBuilder, EvidenceSeenThroughIsCutOutOfTheWallEvenWhereAGapWouldBeBridged) {
  // A wall's foot along y = 1 from x = 0 to 4, continued by a floor joint
  // across an opening at x in [1.8, 2.4] (narrower than opening_gap, so a
  // gap there would be bridged): the filter found that stretch seen through.
  BoundaryMap map;
  map.Add(0, Seen({0, 1}, {4, 1}, {0, 0}, false, false));
  ASSERT_EQ(map.clusters().size(), 1u);
  const LineCluster& c = map.clusters().front();
  const double s0 = c.Coordinate({1.8, 1}), s1 = c.Coordinate({2.4, 1});
  const Refutations refuted{{c.id, {{std::min(s0, s1), std::max(s0, s1)}}}};
  ASSERT_EQ(BuildPsm(map, {c.id}).walls.front().segments.size(), 1u);
  const Psm psm = BuildPsm(map, {c.id}, {}, refuted);
  ASSERT_EQ(psm.walls.size(), 1u);
  ASSERT_EQ(psm.walls[0].segments.size(), 2u);
  std::vector<double> xs;
  for (const WallSegment& s : psm.walls[0].segments) xs.push_back(s.first.p.x()), xs.push_back(s.second.p.x());
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], 0.0, 1e-6);
  EXPECT_NEAR(xs[1], 1.8, 1e-6);
  EXPECT_NEAR(xs[2], 2.4, 1e-6);
  EXPECT_NEAR(xs[3], 4.0, 1e-6);
}

}  // namespace
}  // namespace hallway
