#include "engine/model/psm.h"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/core/random.h"
#include "tests/testing/model_checks.h"

namespace hallway {
namespace {

using std::numbers::pi;

Endpoint E(double x, double y, EndpointType t = EndpointType::kDihedral) { return {{x, y}, t}; }

// A corridor along +x between y = 0 and y = 2. Free space must be on the
// right of each segment: the south wall runs east to west (its right is
// north), the north wall west to east (its right is south).
Psm Corridor() {
  Psm psm;
  psm.walls.push_back(MakeWall(0, {{E(10, 0), E(0, 0)}}));   // south: free space north = right of -x
  psm.walls.push_back(MakeWall(1, {{E(0, 2), E(10, 2)}}));   // north: free space south = right of +x
  return psm;
}

TEST(ModelPsm, FreeSpaceIsOnTheRightOfEachSegment) {
  const Psm psm = Corridor();
  for (const Wall& w : psm.walls)
    for (const WallSegment& s : w.segments) {
      const Vec2 into_free = s.free_normal();
      const Vec2 probe = s.segment().midpoint() + 0.5 * into_free;
      EXPECT_GT(probe.y(), 0.0);
      EXPECT_LT(probe.y(), 2.0);
    }
}

TEST(ModelPsm, MakeWallFitsLineAndSortsSegments) {
  const Wall w = MakeWall(3, {{E(6, 1), E(9, 1)}, {E(0, 1), E(2, 1)}});
  EXPECT_NEAR(std::abs(w.line.alpha), pi / 2, 1e-12);
  EXPECT_NEAR(std::abs(w.line.d), 1.0, 1e-12);
  ASSERT_EQ(w.segments.size(), 2u);
  EXPECT_NEAR(w.segments[0].first.p.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.segments[1].first.p.x(), 6.0, 1e-12);
  Psm psm;
  psm.walls.push_back(w);
  EXPECT_TRUE(testing::ExpectValidPsm(psm));
}

TEST(ModelPsm, ValidCorridorPasses) { EXPECT_FALSE(ValidatePsm(Corridor()).has_value()); }

TEST(ModelPsm, RejectsAlphaOutOfRange) {
  Psm psm = Corridor();
  psm.walls[0].line.alpha = -pi / 2;  // excluded end of (-pi/2, pi/2]
  const auto why = ValidatePsm(psm);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("walls[0].alpha"), std::string::npos) << *why;
}

TEST(ModelPsm, RejectsEndpointOffTheLine) {
  Psm psm = Corridor();
  psm.walls[1].segments[0].second.p.y() += 0.2;
  const auto why = ValidatePsm(psm);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("walls[1].segments[0][1]: 0.2 m off the wall line"), std::string::npos) << *why;
}

TEST(ModelPsm, RejectsOverlappingAndUnsortedSegments) {
  Psm psm;
  Wall w = MakeWall(0, {{E(0, 0), E(4, 0)}, {E(6, 0), E(9, 0)}});
  w.segments[1].first.p.x() = 3.0;  // overlaps segment 0
  psm.walls.push_back(w);
  auto why = ValidatePsm(psm);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("walls[0].segments[1]: overlaps"), std::string::npos) << *why;

  std::swap(psm.walls[0].segments[0], psm.walls[0].segments[1]);
  psm.walls[0].segments[0].first.p.x() = 6.0;
  why = ValidatePsm(psm);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("out of order"), std::string::npos) << *why;
}

TEST(ModelPsm, RejectsSegmentsRunningBothWays) {
  Psm psm;
  Wall w = MakeWall(0, {{E(0, 0), E(4, 0)}, {E(6, 0), E(9, 0)}});
  std::swap(w.segments[1].first, w.segments[1].second);
  psm.walls.push_back(w);
  const auto why = ValidatePsm(psm);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("opposite way"), std::string::npos) << *why;
}

TEST(ModelPsm, RejectsDuplicateIdsAndNaN) {
  Psm psm = Corridor();
  psm.walls[1].id = 0;
  EXPECT_NE(ValidatePsm(psm)->find("duplicate wall id 0"), std::string::npos);
  psm = Corridor();
  psm.walls[0].segments[0].first.p.x() = std::nan("");
  EXPECT_NE(ValidatePsm(psm)->find("must be finite"), std::string::npos);
}

// Rigid motions and mirroring keep a model valid and move its geometry.
TEST(ModelPsm, TransformAndMirrorPreserveValidityAndFreeSide) {
  Rng rng(1, Stream::kTest);
  for (int i = 0; i < 200; ++i) {
    const Rigid2 T{rng.Uniform(-20, 20), rng.Uniform(-20, 20), rng.Uniform(-pi, pi)};
    const Psm moved = Transform(Corridor(), T);
    ASSERT_TRUE(testing::ExpectValidPsm(moved));
    // The free-space probe moves with the model.
    const Vec2 probe = T * Vec2(5, 1);
    for (const Wall& w : moved.walls)
      for (const WallSegment& s : w.segments) EXPECT_GT((probe - s.first.p).dot(s.free_normal()), 0.0);
    const Psm mirrored = MirrorY(moved);
    ASSERT_TRUE(testing::ExpectValidPsm(mirrored));
    const Vec2 mprobe(probe.x(), -probe.y());
    for (const Wall& w : mirrored.walls)
      for (const WallSegment& s : w.segments) EXPECT_GT((mprobe - s.first.p).dot(s.free_normal()), 0.0);
    testing::ExpectPsmNear(MirrorY(mirrored), moved, 1e-9);
  }
}

}  // namespace
}  // namespace hallway
