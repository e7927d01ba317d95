// Step 7 of the star: exiting opportunities from the unexplained arcs of the
// field's circle.
#include "engine/aos/exiting_gateways.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/aos/anchored_gateways.h"
#include "engine/aos/robot_region.h"
#include "engine/aos/similar_gateways.h"
#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;

std::vector<FieldInterval> WallIntervals(const AosScene& scene) {
  std::vector<FieldInterval> out;
  for (const AosSegment& s : scene.segments()) AddFieldInterval(scene, s.a, s.b, true, out);
  return out;
}

TEST(AosExitingGateways, ACorridorMiddleLeavesTwoArcs) {
  const AosOptions o;  // field radius 4, walls 1 m to each side
  const AosScene scene(Corridor(), {0, 0, 0}, o);
  std::vector<FieldInterval> intervals = WallIntervals(scene);
  ASSERT_EQ(intervals.size(), 2u);
  const auto arcs = UnexplainedArcs(scene, intervals);
  ASSERT_EQ(arcs.size(), 2u);
  for (const UnexplainedArc& a : arcs) EXPECT_NEAR(a.end - a.start, 2 * std::asin(1.0 / 4.0), 1e-12);
  AosOptions coarse;
  coarse.min_exit_arc = 0.6;  // wider than both arcs: slivers
  const AosScene coarse_scene(Corridor(), {0, 0, 0}, coarse);
  std::vector<FieldInterval> again = WallIntervals(coarse_scene);
  EXPECT_TRUE(UnexplainedArcs(coarse_scene, again).empty());
}

TEST(AosExitingGateways, ACorridorMiddleHasTwoExitsWhereTheWallsCrossTheCircle) {
  const AosOptions o;
  const AosScene scene(Corridor(), {0, 0, 0}, o);
  const auto exits = ExitingGateways(scene, {});
  ASSERT_EQ(exits.size(), 2u);
  for (const AosGateway& e : exits) {
    EXPECT_EQ(e.type, OpportunityType::kExiting);
    ASSERT_TRUE(e.has_p2);
    EXPECT_NEAR(e.length, 2, 1e-12);
    EXPECT_NEAR(std::abs(e.p1.x()), std::sqrt(15.0), 1e-9);  // on the circle
    EXPECT_NEAR(std::abs(e.psi_v.x()), 1, 1e-12);              // along the corridor
  }
  EXPECT_LT(exits[0].psi_v.dot(exits[1].psi_v), -0.99);
}

TEST(AosExitingGateways, NoExitAtAJunctionCentreNorIntoAPocket) {
  const AosOptions o;
  const AosScene plus(Plus(), {0, 0, 0}, o);
  std::vector<AosGateway> kept = AnchoredGateways(plus);
  RemoveSimilarGateways(plus, kept);
  RemoveCrossingGateways(plus, kept);
  KeepRobotRegion(plus, kept);
  EXPECT_EQ(kept.size(), 4u);
  EXPECT_TRUE(ExitingGateways(plus, kept).empty());
  // An end wall 0.33 m beyond the circle: the east arc is the mouth of a pocket.
  const AosScene pocket(Corridor(-kArmLength, 4.2), {0, 0, 0}, o);
  const auto exits = ExitingGateways(pocket, {});
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_LT(exits[0].psi_v.x(), 0);
}

}  // namespace
}  // namespace hallway
