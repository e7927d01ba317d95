// Step 6: the points a trajectory from the robot reaches within its region,
// round wall corners, on an L-shaped room (free space (0,0)-(4,1) and
// (0,0)-(1,4), the reflex corner at (1,1)).
#include "engine/aos/region_paths.h"

#include <gtest/gtest.h>

#include "engine/aos/robot_region.h"
#include "tests/testing/aos_checks.h"
#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;

Psm Room() { return testing::PsmFromPolygon({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}); }

TEST(AosRegionPaths, AGatewayRoundACornerIsReachedOneBehindItOrAWallIsNot) {
  const AosOptions o;
  const Vec2 r(3, 0.5);
  const AosScene scene(Room(), {r.x(), r.y(), 0}, o);
  // Across the far arm at y = 3 (hidden by the reflex corner), at y = 3.5
  // behind it, and in solid space behind the wall y = 1.
  const std::vector<AosGateway> gateways = {MakeGateway({0, 3}, {1, 3}, r), MakeGateway({0, 3.5}, {1, 3.5}, r),
                                            MakeGateway({1.5, 2}, {2.5, 2}, r)};
  EXPECT_FALSE(RobotSees(scene, gateways, gateways[0].Centre(o.robot_width), &gateways[0]));
  RegionPaths paths(scene, gateways);
  EXPECT_TRUE(paths.Reaches(gateways[0]));
  EXPECT_FALSE(paths.Reaches(gateways[1]));
  EXPECT_FALSE(paths.Reaches(gateways[2]));
}

// A robot 1 cm from the wall y = 1 sees the corner (1, 1) 0.16 deg off that
// wall: a trajectory along a wall on its free side still leaves the corner
// into free space (rare Y seed 258445801: the centroid of a Y lies 1.1 cm
// from a narrow arm's wall, 1.4 deg off it seen from the tip, and the next
// arm's mouth round the tip was dropped). A gateway direction that close to
// a wall runs along it; a trajectory does not.
TEST(AosRegionPaths, ATrajectoryAlongAWallStillGoesRoundItsCorner) {
  const AosOptions o;
  // The room's lower arm runs on to x = 8, so that (1, 1) is the only
  // corner in the field from which the far arm is seen.
  const Vec2 r(4.5, 0.99);
  const AosScene scene(testing::PsmFromPolygon({{0, 0}, {8, 0}, {8, 1}, {1, 1}, {1, 4}, {0, 4}}), {r.x(), r.y(), 0}, o);
  const std::vector<AosGateway> gateways = {MakeGateway({0, 1.8}, {1, 1.8}, r)};
  EXPECT_FALSE(RobotSees(scene, gateways, gateways[0].Centre(o.robot_width), &gateways[0]));
  RegionPaths paths(scene, gateways);
  EXPECT_TRUE(paths.Reaches(gateways[0]));
}

TEST(AosRegionPaths, AGatewayHangingOnTheCornerSplitsItsFreeSpace) {
  const AosOptions o;
  const Vec2 r(3, 0.5);
  const AosScene scene(Room(), {r.x(), r.y(), 0}, o);
  // The mouth of the far arm hangs on the reflex corner: past it, the arm
  // is another region.
  const std::vector<AosGateway> gateways = {MakeGateway({1, 1}, {0, 1}, r), MakeGateway({0, 3}, {1, 3}, r)};
  RegionPaths paths(scene, gateways);
  EXPECT_TRUE(paths.Reaches(gateways[0]));
  EXPECT_FALSE(paths.Reaches(gateways[1]));
}

TEST(AosRegionPaths, KeepRobotRegionKeepsTheGatewayRoundTheCorner) {
  const AosOptions o;
  const Vec2 r(3, 0.5);
  const AosScene scene(Room(), {r.x(), r.y(), 0}, o);
  std::vector<AosGateway> gateways = {MakeGateway({0, 3}, {1, 3}, r), MakeGateway({0, 3.5}, {1, 3.5}, r)};
  KeepRobotRegion(scene, gateways);  // before step 6 used sight, and kept neither
  ASSERT_EQ(gateways.size(), 1u);
  EXPECT_NEAR(gateways[0].p1.y(), 3, 1e-12);
}

// The main job's kind of leak, found at 2000 cases of AosProperty (an L's
// stub seen from its dead end): a line from a corner of the region through
// the reflex corner, where the walls and the mouth only touch it, on into
// the arm beyond the mouth. A line through a corner is no way round it.
TEST(AosRegionPaths, NoTrajectoryPassesThroughACorner) {
  const AosOptions o;
  const Vec2 r(3, 0.5);
  const AosScene scene(Room(), {r.x(), r.y(), 0}, o);
  // The mouth hangs on the reflex corner (1, 1); beyond it, a gateway whose
  // near point lies on the line from the corner (4, 0) through (1, 1).
  const double y = 1.2 + o.reach_inset;
  const std::vector<AosGateway> gateways = {MakeGateway({1, 1}, {0, 1}, r), MakeGateway({0, y}, {0.8, y}, r)};
  RegionPaths paths(scene, gateways);
  EXPECT_FALSE(paths.Reaches(gateways[1]));
}

}  // namespace
}  // namespace hallway
