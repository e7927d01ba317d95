// DerivePsm on hand-written layouts whose walls, segments and endpoint types
// are known exactly.
#include "worlds/truth.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/testing/model_checks.h"
#include "worlds/floorplan.h"
#include "worlds/generate.h"
#include "worlds/layout_test_util.h"

namespace hallway {
namespace {

using testing::MakeSpec;
constexpr double kPi = std::numbers::pi;
constexpr NodeKind kDE = NodeKind::kDeadEnd;

// The wall on line n . p = d with n at `normal_angle`, in either (alpha, d) form.
const Wall* WallOn(const Psm& psm, double normal_angle, double d) {
  const Line2 want = Line2::FromNormal(normal_angle, d);
  for (const Wall& w : psm.walls)
    if (std::abs(w.line.alpha - want.alpha) < 1e-9 && std::abs(w.line.d - want.d) < 1e-9) return &w;
  return nullptr;
}

void ExpectSegment(const WallSegment& s, Vec2 first, EndpointType t1, Vec2 second, EndpointType t2) {
  EXPECT_NEAR((s.first.p - first).norm(), 0.0, 1e-9) << s.first.p.transpose() << " vs " << first.transpose();
  EXPECT_NEAR((s.second.p - second).norm(), 0.0, 1e-9) << s.second.p.transpose() << " vs " << second.transpose();
  EXPECT_EQ(s.first.type, t1);
  EXPECT_EQ(s.second.type, t2);
}

void ExpectIdsInOrder(const Psm& psm) {
  for (std::size_t i = 0; i < psm.walls.size(); ++i) EXPECT_EQ(psm.walls[i].id, static_cast<int>(i));
}

constexpr EndpointType kDih = EndpointType::kDihedral;
constexpr EndpointType kOcc = EndpointType::kOccluding;

TEST(WorldsTruth, StraightCorridorHasFourDihedralWalls) {
  const World w = GenerateLayout(MakeSpec("corridor", {{0, kDE, 0, 0}, {1, kDE, 10, 0}}, {{0, 1, 2.0}}));
  EXPECT_NEAR(Area(w.free_space), 20.0, 1e-9);  // end walls at the nodes
  ASSERT_EQ(w.truth.walls.size(), 4u);
  EXPECT_TRUE(testing::ExpectValidPsm(w.truth));
  ExpectIdsInOrder(w.truth);
  const Wall* top = WallOn(w.truth, kPi / 2, 1.0);  // y = 1, free space below: runs +x
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(top->segments.size(), 1u);
  ExpectSegment(top->segments[0], {0, 1}, kDih, {10, 1}, kDih);
  const Wall* end = WallOn(w.truth, 0.0, 10.0);  // x = 10, free space at x < 10: runs -y
  ASSERT_NE(end, nullptr);
  ExpectSegment(end->segments[0], {10, 1}, kDih, {10, -1}, kDih);
  EXPECT_NEAR(end->line.alpha, 0.0, 1e-12);
  EXPECT_NEAR(end->line.d, 10.0, 1e-12);
  for (const Wall& wall : w.truth.walls)
    for (const WallSegment& s : wall.segments) EXPECT_GT(s.free_normal().dot(Vec2(5, 0) - s.first.p), 0.0);  // free space faces the centre
}

TEST(WorldsTruth, PlusHasFourSideWallsOfTwoSegments) {
  const World w = GenerateLayout(MakeSpec(
      "plus", {{0, NodeKind::kPlus, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 0, 10}, {3, kDE, -10, 0}, {4, kDE, 0, -10}},
      {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}, {0, 4, 2.0}}));
  EXPECT_TRUE(testing::ExpectValidPsm(w.truth));
  EXPECT_EQ(w.truth.walls.size(), 8u);
  EXPECT_EQ(w.truth.SegmentCount(), 12u);
  EXPECT_NEAR(Area(w.free_space), 4 * 18.0 + 4.0, 1e-9);
  const Wall* top = WallOn(w.truth, kPi / 2, 1.0);  // y = 1 (free below), runs +x
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(top->segments.size(), 2u);
  ExpectSegment(top->segments[0], {-10, 1}, kDih, {-1, 1}, kOcc);
  ExpectSegment(top->segments[1], {1, 1}, kOcc, {10, 1}, kDih);
  const Wall* bottom = WallOn(w.truth, -kPi / 2, 1.0);  // y = -1 (free above), runs -x
  ASSERT_NE(bottom, nullptr);
  ASSERT_EQ(bottom->segments.size(), 2u);
  ExpectSegment(bottom->segments[0], {10, -1}, kDih, {1, -1}, kOcc);
  ExpectSegment(bottom->segments[1], {-1, -1}, kOcc, {-10, -1}, kDih);
  for (const auto& [angle, d] : {std::pair{0.0, 1.0}, std::pair{kPi, 1.0}}) {
    const Wall* side = WallOn(w.truth, angle, d);
    ASSERT_NE(side, nullptr);
    EXPECT_EQ(side->segments.size(), 2u);
  }
}

TEST(WorldsTruth, TeeSideOpeningIsOneWallWithTwoSegments) {
  const World w = GenerateLayout(MakeSpec("T", {{0, NodeKind::kT, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 0, 10}},
                                          {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}}));
  EXPECT_TRUE(testing::ExpectValidPsm(w.truth));
  EXPECT_EQ(w.truth.walls.size(), 7u);
  EXPECT_EQ(w.truth.SegmentCount(), 8u);
  const Wall* far = WallOn(w.truth, -kPi / 2, 1.0);  // y = -1: the wall facing the stem
  ASSERT_NE(far, nullptr);
  ASSERT_EQ(far->segments.size(), 1u);
  ExpectSegment(far->segments[0], {10, -1}, kDih, {-10, -1}, kDih);
  const Wall* near = WallOn(w.truth, kPi / 2, 1.0);  // y = 1: the side opening
  ASSERT_NE(near, nullptr);
  ASSERT_EQ(near->segments.size(), 2u);
  ExpectSegment(near->segments[0], {-10, 1}, kDih, {-1, 1}, kOcc);
  ExpectSegment(near->segments[1], {1, 1}, kOcc, {10, 1}, kDih);
  const Wall* stem_right = WallOn(w.truth, 0.0, 1.0);  // x = 1 (free at x < 1): runs -y
  ASSERT_NE(stem_right, nullptr);
  ExpectSegment(stem_right->segments[0], {1, 10}, kDih, {1, 1}, kOcc);
  const Wall* stem_left = WallOn(w.truth, kPi, 1.0);  // x = -1 (free at x > -1): runs +y
  ASSERT_NE(stem_left, nullptr);
  ExpectSegment(stem_left->segments[0], {-1, 1}, kOcc, {-1, 10}, kDih);
}

TEST(WorldsTruth, EllHasAnOccludingInnerCornerAndAMitredOuterCorner) {
  const World w = GenerateLayout(
      MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 0, 10}}, {{0, 1, 2.0}, {0, 2, 2.0}}));
  EXPECT_TRUE(testing::ExpectValidPsm(w.truth));
  ASSERT_EQ(w.truth.walls.size(), 6u);
  EXPECT_NEAR(Area(w.free_space), 11 * 2.0 + 9 * 2.0, 1e-9);  // [-1,10]x[-1,1] + [-1,1]x[1,10]
  const Wall* outer = WallOn(w.truth, -kPi / 2, 1.0);  // y = -1, runs -x to the mitre corner
  ASSERT_NE(outer, nullptr);
  ExpectSegment(outer->segments[0], {10, -1}, kDih, {-1, -1}, kDih);
  const Wall* inner = WallOn(w.truth, kPi / 2, 1.0);  // y = 1 from the inner corner
  ASSERT_NE(inner, nullptr);
  ExpectSegment(inner->segments[0], {1, 1}, kOcc, {10, 1}, kDih);
}

TEST(WorldsTruth, LoopGivesAHoleWithOccludingCorners) {
  const NodeKind L = NodeKind::kL;
  const World w = GenerateLayout(MakeSpec("network", {{0, L, 0, 0}, {1, L, 10, 0}, {2, L, 10, 10}, {3, L, 0, 10}},
                                          {{0, 1, 2.0}, {1, 2, 2.0}, {2, 3, 2.0}, {3, 0, 2.0}}));
  ASSERT_EQ(w.free_space.regions.size(), 1u);
  ASSERT_EQ(w.free_space.regions[0].holes.size(), 1u);
  EXPECT_NEAR(Area(w.free_space), 144.0 - 64.0, 1e-9);
  EXPECT_TRUE(testing::ExpectValidPsm(w.truth));
  ASSERT_EQ(w.truth.walls.size(), 8u);
  const Wall* pillar = WallOn(w.truth, kPi / 2, 1.0);  // y = 1: the hole's bottom side, free below
  ASSERT_NE(pillar, nullptr);
  ExpectSegment(pillar->segments[0], {1, 1}, kOcc, {9, 1}, kOcc);
  const Wall* outside = WallOn(w.truth, -kPi / 2, 1.0);  // y = -1, free above
  ASSERT_NE(outside, nullptr);
  ExpectSegment(outside->segments[0], {11, -1}, kDih, {-1, -1}, kDih);
}

TEST(WorldsTruth, WallIdsFollowTheCanonicalRingOrder) {
  const auto spec = MakeSpec("corridor", {{0, kDE, 0, 0}, {1, kDE, 10, 0}}, {{0, 1, 2.0}});
  const Psm a = GenerateLayout(spec).truth;
  const Psm b = GenerateLayout(spec).truth;
  EXPECT_TRUE(testing::ExpectPsmNear(a, b, 0.0));
  // The canonical start is the smallest vertex in the frame of edge 0,
  // (0, -1); walking with free space on the right, the first wall is x = 0.
  EXPECT_NEAR(a.walls[0].line.d, 0.0, 1e-12);
  EXPECT_NEAR(a.walls[0].line.alpha, 0.0, 1e-12);
}

TEST(WorldsTruth, OptionsValidate) {
  std::string why;
  EXPECT_TRUE(TruthOptions{}.IsValid(&why));
  TruthOptions bad;
  bad.collinear_offset = -1;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace hallway
