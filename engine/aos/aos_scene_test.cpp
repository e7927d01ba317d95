// AosScene: the geometric questions every step of the star asks, on the
// hand-built T of tests/testing/aos_models.h (through corridor along x,
// y in [-1, 1]; stem towards -y, x in [-1, 1]; reflex corners at (+-1, -1)).
#include "engine/aos/aos_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;
using Kind = GatewayRayHit::Kind;

TEST(AosScene, FreeDirectionAtAReflexCorner) {
  const AosOptions o;
  const AosScene scene(Tee(), {0, 0, 0}, o);
  const Vec2 corner(1, -1);
  EXPECT_TRUE(scene.FreeDirection(corner, {0, 1}));                     // across the through corridor
  EXPECT_TRUE(scene.FreeDirection(corner, {-1, 0}));                    // past the end, over the stem's mouth
  EXPECT_FALSE(scene.FreeDirection(corner, {1, 0}));                    // along the wall
  EXPECT_FALSE(scene.FreeDirection(corner, {0, -1}));                   // along the stem's wall
  EXPECT_FALSE(scene.FreeDirection(corner, Vec2(1, -1).normalized()));  // into the solid corner
  // Within perpendicular_tolerance of a wall counts as along it.
  EXPECT_FALSE(scene.FreeDirection(corner, UnitVector(0.04)));
  EXPECT_TRUE(scene.FreeDirection(corner, UnitVector(0.06)));
}

TEST(AosScene, GatewayRayMeetsAPerpendicularWallAWallEndOrIsBlocked) {
  const AosOptions o;
  const AosScene scene(Tee(), {0, 0, 0}, o);
  // Across the through corridor from a stem corner: the far wall, perpendicular.
  GatewayRayHit hit = scene.CastGatewayRay({1, -1}, {0, 1});
  EXPECT_EQ(hit.kind, Kind::kValid);
  EXPECT_NEAR(hit.t, 2.0, 1e-12);
  EXPECT_EQ(hit.same_line_wall, -1);
  // Along the wall line over the stem's mouth: the other end of the opening
  // of the same wall.
  hit = scene.CastGatewayRay({1, -1}, {-1, 0});
  EXPECT_EQ(hit.kind, Kind::kValid);
  EXPECT_NEAR(hit.t, 2.0, 1e-12);
  EXPECT_GE(hit.same_line_wall, 0);
  // Slanted from the centre: the far wall is oblique, so a gateway would cross it.
  EXPECT_EQ(scene.CastGatewayRay({0, 0}, Vec2(1, 1).normalized()).kind, Kind::kBlocked);
  // A perpendicular wall beyond max_gateway_length: along the corridor.
  EXPECT_EQ(scene.CastGatewayRay({0, 0}, {1, 0}).kind, Kind::kBlocked);
  // Nothing met: p2 undetermined.
  const Psm one_wall = CutAway(Tee(), [](const WallSegment& s) { return s.first.p.x() > 0.5 || s.second.p.x() > 0.5; });
  EXPECT_EQ(AosScene(one_wall, {-3, 0, 0}, o).CastGatewayRay({-3, 0}, {1, 0}).kind, Kind::kNone);
}

TEST(AosScene, FirstWallNarrowSegmentsAndSight) {
  const AosOptions o;
  const AosScene scene(Tee(), {0, 0, 0}, o);
  EXPECT_NEAR(scene.FirstWall({0, 0}, {1, 0}), kArmLength, 1e-12);
  EXPECT_NEAR(scene.FirstWall({0, 0}, {0, -1}), kArmLength, 1e-12);
  EXPECT_NEAR(scene.FirstWall({0, 0}, {0, 1}), 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(AosScene(Psm{}, {0, 0, 0}, o).FirstWall({0, 0}, {1, 0})));
  EXPECT_TRUE(scene.TooNarrow(o.robot_width - 1e-9));
  EXPECT_FALSE(scene.TooNarrow(o.robot_width));
  EXPECT_TRUE(scene.OnOneSegment({2, 1}, {-5, 1}));    // the through corridor's far wall
  EXPECT_FALSE(scene.OnOneSegment({2, -1}, {-2, -1}));  // two segments of one wall, the stem between
  EXPECT_TRUE(scene.SightCrossesWall({0, 2}));
  EXPECT_FALSE(scene.SightCrossesWall({0, 0.5}));
  EXPECT_FALSE(scene.SightCrossesWall({0, -5}));  // into the stem
  EXPECT_TRUE(scene.InField({0, 4}));
  EXPECT_FALSE(scene.InField({0, 4.01}));
}

// Rare network seed 12015664: two corridors' walls on one line on either side
// of a wide corridor and a block leave a 15.6 m "gap" on that wall through
// the block's walls. It is no opening: a gateway that crosses it is not cut
// through a crossing (before, the wide corridor lost a cross-section).
TEST(AosScene, AGapOfAWallThroughAnotherWallIsNoOpening) {
  const AosOptions o;
  Psm psm;
  Wall w{0, {}, {}};
  w.segments.push_back({{{-6, 0}, EndpointType::kDihedral}, {{-2, 0}, EndpointType::kOccluding}});
  w.segments.push_back({{{2, 0}, EndpointType::kOccluding}, {{6, 0}, EndpointType::kDihedral}});
  psm.walls.push_back(w);
  ASSERT_EQ(AosScene(psm, {0, 1, 0}, o).WallOpenings().size(), 1u);
  Wall block{1, {}, {}};
  block.segments.push_back({{{0, -1}, EndpointType::kDihedral}, {{0, 1}, EndpointType::kDihedral}});
  psm.walls.push_back(block);
  EXPECT_TRUE(AosScene(psm, {0, 1, 0}, o).WallOpenings().empty());
}

// A wall's end of full knowledge D, along its line into free space, to the
// first wall met: an opening when that is an indefinite endpoint on the
// line, of any wall, the same one's included (a crossing whose far corner
// is indefinite, its arm not seen beyond the mouth); none when the line
// meets a wall's middle first or a dihedral corner (a pocket).
TEST(AosScene, AWallLineRunsOnToTheWallEndItMeetsFirst) {
  const AosOptions o;
  const auto openings = [&](const Psm& psm) { return AosScene(psm, {0, 1, 0}, o).WallOpenings(); };
  const auto has = [](const std::vector<Segment2>& v, const Vec2& a, const Vec2& b) {
    for (const Segment2& s : v)
      if (((s.a - a).norm() < 1e-9 && (s.b - b).norm() < 1e-9) || ((s.a - b).norm() < 1e-9 && (s.b - a).norm() < 1e-9)) return true;
    return false;
  };
  // The same wall, its far segment's end indefinite.
  Psm same;
  Wall w{0, {}, {}};
  w.segments.push_back({{{-6, 0}, EndpointType::kDihedral}, {{-2, 0}, EndpointType::kOccluding}});
  w.segments.push_back({{{2, 0}, EndpointType::kIndefinite}, {{6, 0}, EndpointType::kDihedral}});
  same.walls.push_back(w);
  EXPECT_TRUE(has(openings(same), {-2, 0}, {2, 0}));
  // Another wall's indefinite end on the line (a wall across it, ending there).
  Psm other;
  other.walls.push_back(MakeWall(0, {{{{-6, 0}, EndpointType::kDihedral}, {{-2, 0}, EndpointType::kOccluding}}}));
  other.walls.push_back(MakeWall(1, {{{{2, 0}, EndpointType::kIndefinite}, {{2, -3}, EndpointType::kDihedral}}}));
  EXPECT_TRUE(has(openings(other), {-2, 0}, {2, 0}));
  // A dihedral corner on the line (the far corner of a stub's end wall): the
  // line runs into a pocket, no opening.
  Psm pocket;
  pocket.walls.push_back(MakeWall(0, {{{{-6, 0}, EndpointType::kDihedral}, {{-2, 0}, EndpointType::kOccluding}}}));
  pocket.walls.push_back(MakeWall(1, {{{{2, 0}, EndpointType::kDihedral}, {{2, -3}, EndpointType::kDihedral}}}));
  pocket.walls.push_back(MakeWall(2, {{{{5, 3}, EndpointType::kDihedral}, {{2, 0}, EndpointType::kDihedral}}}));
  EXPECT_TRUE(openings(pocket).empty());
  // The line meets that wall's middle first: no opening.
  Psm middle;
  middle.walls.push_back(MakeWall(0, {{{{-6, 0}, EndpointType::kDihedral}, {{-2, 0}, EndpointType::kOccluding}}}));
  middle.walls.push_back(MakeWall(1, {{{{2, 1}, EndpointType::kIndefinite}, {{2, -3}, EndpointType::kDihedral}}}));
  EXPECT_TRUE(openings(middle).empty());
  // From an indefinite end (the wall may simply go on): none.
  Psm loose;
  loose.walls.push_back(MakeWall(0, {{{{-6, 0}, EndpointType::kDihedral}, {{-2, 0}, EndpointType::kIndefinite}}}));
  loose.walls.push_back(MakeWall(1, {{{{2, 0}, EndpointType::kIndefinite}, {{2, -3}, EndpointType::kDihedral}}}));
  EXPECT_TRUE(openings(loose).empty());
}

}  // namespace
}  // namespace hallway
