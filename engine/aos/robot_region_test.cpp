// Step 6 of the star: crossing gateways, then the robot's region.
#include "engine/aos/robot_region.h"

#include <gtest/gtest.h>

#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;

TEST(AosRobotRegion, OfTwoCrossingGatewaysTheShorterStays) {
  const AosOptions o;
  const AosScene scene(Psm{}, {0, -3, 0}, o);
  std::vector<AosGateway> gateways = {MakeGateway({-3, 0}, {3, 0}), MakeGateway({0, -1}, {0, 1}), MakeRay({-0.3, 0.5}, {1, 0})};
  RemoveCrossingGateways(scene, gateways);
  ASSERT_EQ(gateways.size(), 1u);
  EXPECT_NEAR(gateways[0].length, 2, 1e-12);
  // Touching at an end is not crossing.
  gateways = {MakeGateway({-3, 0}, {3, 0}), MakeGateway({0, 0}, {0, 1})};
  RemoveCrossingGateways(scene, gateways);
  EXPECT_EQ(gateways.size(), 2u);
}

TEST(AosRobotRegion, GatewaysBehindAnotherOrAWallAreNotTheRobotsRegion) {
  const AosOptions o;
  const AosScene scene(Corridor(), {0, 0, 0}, o);
  std::vector<AosGateway> gateways = {MakeGateway({5, -1}, {5, 1}), MakeGateway({8, -1}, {8, 1}), MakeGateway({-1, 3}, {1, 3})};
  KeepRobotRegion(scene, gateways);
  ASSERT_EQ(gateways.size(), 1u);  // the second behind the first, the third behind the wall y = 1
  EXPECT_NEAR(gateways[0].p1.x(), 5, 1e-12);
  EXPECT_TRUE(RobotSees(scene, gateways, {4, 0}, nullptr));
  EXPECT_FALSE(RobotSees(scene, gateways, {6, 0}, nullptr));
  EXPECT_TRUE(RobotSees(scene, gateways, {6, 0}, &gateways[0]));
}

TEST(AosRobotRegion, AGatewaySeenEdgeOnIsDropped) {
  const AosOptions o;
  std::vector<AosGateway> on_line = {MakeGateway({0, 1}, {0, 3})};
  KeepRobotRegion(AosScene(Psm{}, {0, 0, 0}, o), on_line);
  EXPECT_TRUE(on_line.empty());
  std::vector<AosGateway> beside = {MakeGateway({0, 1}, {0, 3}, {0.01, 0})};
  KeepRobotRegion(AosScene(Psm{}, {0.01, 0, 0}, o), beside);
  EXPECT_EQ(beside.size(), 1u);
  AosOptions coarse;
  coarse.edge_on_tolerance = 0.02;
  KeepRobotRegion(AosScene(Psm{}, {0.01, 0, 0}, coarse), beside);
  EXPECT_TRUE(beside.empty());
}

// Issue 11 (same-direction pairs on different paths): a corner's partly
// observed cross-section, and straight ahead of it the arm's seen mouth, is
// one way crossed twice; the undetermined one goes. Not when a wall lies in
// between, nor for a gateway of another direction.
TEST(AosRobotRegion, AnUndeterminedGatewayInSeriesBeforeADeterminedOneIsDropped) {
  const AosOptions o;
  const AosScene open(Corridor(), {0, 0, 0}, o);
  std::vector<AosGateway> gateways = {MakeGateway({5, -1}, {5, 1}), MakeRay({3, 1}, {0, -1}), MakeRay({-3, 1}, {0, -1})};
  RemoveWaysInSeries(open, gateways);
  ASSERT_EQ(gateways.size(), 2u);
  EXPECT_TRUE(gateways[0].has_p2);
  EXPECT_NEAR(gateways[1].p1.x(), -3, 1e-12);  // leads the other way
  const AosScene closed(Corridor(-kArmLength, 4), {0, 0, 0}, o);
  gateways = {MakeGateway({5, -1}, {5, 1}), MakeRay({3, 1}, {0, -1})};
  RemoveWaysInSeries(closed, gateways);
  EXPECT_EQ(gateways.size(), 2u);  // the end wall at x = 4 first
  // Two undetermined ones in series: the farther stays.
  gateways = {MakeRay({3, 1}, {0, -1}), MakeRay({6, 1}, {0, -1})};
  RemoveWaysInSeries(open, gateways);
  ASSERT_EQ(gateways.size(), 1u);
  EXPECT_NEAR(gateways[0].p1.x(), 6, 1e-12);
}

}  // namespace
}  // namespace hallway
