// Floor plans: Boost.Geometry unions of known shapes with known areas and
// vertex counts, cleaning, orientation, Contains and DistanceToBoundary.
#include "worlds/floorplan.h"

#include <gtest/gtest.h>

namespace hallway {
namespace {

std::vector<Vec2> Box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

TEST(WorldsFloorPlan, OverlappingSquares) {
  // [0,2]^2 u [1,3]^2: area 4 + 4 - 1, an octagon-like outline of 8 vertices.
  const FloorPlan plan = UnionOfPolygons({Box(0, 0, 2, 2), Box(1, 1, 3, 3)});
  ASSERT_EQ(plan.regions.size(), 1u);
  EXPECT_TRUE(plan.regions[0].holes.empty());
  EXPECT_NEAR(Area(plan), 7.0, 1e-12);
  EXPECT_EQ(plan.regions[0].outer.size(), 8u);
  EXPECT_GT(SignedArea(plan.regions[0].outer), 0.0);  // counter-clockwise
}

TEST(WorldsFloorPlan, AdjacentBoxesMergeCollinearVertices) {
  // Two unit boxes sharing an edge: one 2 x 1 rectangle, 4 vertices (the
  // collinear vertices at x = 1 are merged away).
  const FloorPlan plan = UnionOfPolygons({Box(0, 0, 1, 1), Box(1, 0, 2, 1)});
  ASSERT_EQ(plan.regions.size(), 1u);
  EXPECT_NEAR(Area(plan), 2.0, 1e-12);
  EXPECT_EQ(plan.regions[0].outer.size(), 4u);
}

TEST(WorldsFloorPlan, FrameOfFourCorridorsHasAHole) {
  // A 10 x 10 square ring of 2 m wide corridors: outer 100, hole 6 x 6.
  const FloorPlan plan =
      UnionOfPolygons({Box(0, 0, 10, 2), Box(8, 0, 10, 10), Box(0, 8, 10, 10), Box(0, 0, 2, 10)});
  ASSERT_EQ(plan.regions.size(), 1u);
  ASSERT_EQ(plan.regions[0].holes.size(), 1u);
  EXPECT_NEAR(Area(plan), 100.0 - 36.0, 1e-12);
  EXPECT_EQ(plan.regions[0].outer.size(), 4u);
  EXPECT_EQ(plan.regions[0].holes[0].size(), 4u);
  EXPECT_LT(SignedArea(plan.regions[0].holes[0]), 0.0);  // holes clockwise
  EXPECT_TRUE(plan.Contains({1, 5}));
  EXPECT_FALSE(plan.Contains({5, 5}));  // in the hole
  EXPECT_TRUE(plan.Contains({2, 5}));   // on the hole's boundary
  EXPECT_FALSE(plan.Contains({11, 5}));
  EXPECT_NEAR(plan.DistanceToBoundary({5, 5}), 3.0, 1e-12);
  EXPECT_NEAR(plan.DistanceToBoundary({1, 5}), 1.0, 1e-12);
  EXPECT_NEAR(plan.DistanceToBoundary({13, 14}), 5.0, 1e-12);
}

TEST(WorldsFloorPlan, DisjointPiecesStaySeparateRegions) {
  const FloorPlan plan = UnionOfPolygons({Box(0, 0, 1, 1), Box(3, 0, 4, 2)});
  ASSERT_EQ(plan.regions.size(), 2u);
  EXPECT_NEAR(Area(plan), 3.0, 1e-12);
  EXPECT_EQ(VertexCount(plan), 8u);
  EXPECT_TRUE(plan.Contains({3.5, 1.5}));
  EXPECT_FALSE(plan.Contains({2, 0.5}));
}

TEST(WorldsFloorPlan, CrossOfTwoCorridors) {
  // A plus: two 2 m wide, 10 m long corridors crossing at their middles:
  // area 20 + 20 - 4, twelve vertices.
  const FloorPlan plan = UnionOfPolygons({Box(-5, -1, 5, 1), Box(-1, -5, 1, 5)});
  ASSERT_EQ(plan.regions.size(), 1u);
  EXPECT_NEAR(Area(plan), 36.0, 1e-12);
  EXPECT_EQ(plan.regions[0].outer.size(), 12u);
}

TEST(WorldsFloorPlan, SliversAreDropped) {
  // A hole of 1e-6 m^2 between four boxes is below min_ring_area.
  const double e = 1e-3;
  const FloorPlan plan = UnionOfPolygons(
      {Box(0, 0, 2, 1), Box(0, 1 + e, 2, 2 + e), Box(0, 0, 1, 2 + e), Box(1 + e, 0, 2, 2 + e)});
  ASSERT_EQ(plan.regions.size(), 1u);
  EXPECT_TRUE(plan.regions[0].holes.empty());
}

}  // namespace
}  // namespace hallway
