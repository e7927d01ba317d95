// Steps 2 - 4 of the star: anchored gateways, their far ends and types.
#include "engine/aos/anchored_gateways.h"

#include <gtest/gtest.h>

#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;
using OT = OpportunityType;

// A gateway of `all` from a to b (either way round), or nullptr.
const AosGateway* Find(const std::vector<AosGateway>& all, const Vec2& a, const Vec2& b) {
  for (const AosGateway& c : all)
    if (c.has_p2 && (((c.p1 - a).norm() < 1e-9 && (c.p2 - b).norm() < 1e-9) || ((c.p1 - b).norm() < 1e-9 && (c.p2 - a).norm() < 1e-9)))
      return &c;
  return nullptr;
}

TEST(AosAnchoredGateways, AcrossAndPastTheEndOfAnOpening) {
  const AosOptions o;
  const AosScene scene(Tee(), {0, 0, 0}, o);
  // Across: from the stem's corner over the through corridor.
  auto across = AnchoredGateway(scene, {{1, -1}, EndpointType::kOccluding, {0, 1}, {1, 0}, {0, 1}, false, 1});
  ASSERT_TRUE(across);
  EXPECT_TRUE(across->has_p2 && across->across && across->full_knowledge);
  EXPECT_NEAR((across->p2 - Vec2(1, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(across->length, 2, 1e-12);
  EXPECT_NEAR((across->psi_v - Vec2(1, 0)).norm(), 0, 1e-12);  // away from the robot
  // Into the solid corner: not a free direction.
  EXPECT_FALSE(AnchoredGateway(scene, {{1, -1}, EndpointType::kOccluding, Vec2(1, -1).normalized(), {1, 0}, {0, 1}, false, 1}));
  // The whole set: the two through mouths and the stem's opening along the wall line.
  const auto all = AnchoredGateways(scene);
  for (const auto& [a, b] : {std::pair<Vec2, Vec2>{{1, -1}, {1, 1}}, {{-1, -1}, {-1, 1}}, {{1, -1}, {-1, -1}}}) {
    const AosGateway* c = Find(all, a, b);
    ASSERT_NE(c, nullptr) << a.transpose() << " - " << b.transpose();
    EXPECT_EQ(c->type, OT::kObserved);
  }
  // The stem's mouth is found across the stem's wall and past the end of
  // the through corridor's wall (the seed's opening rule); both point down the stem.
  int past_the_end = 0;
  for (const AosGateway& c : all)
    if (Find({c}, {1, -1}, {-1, -1})) {
      past_the_end += !c.across;
      EXPECT_NEAR((c.psi_v - Vec2(0, -1)).norm(), 0, 1e-12);
    }
  EXPECT_GE(past_the_end, 1);
}

TEST(AosAnchoredGateways, NarrowGatewaysAreDropped) {
  AosOptions o;
  o.robot_width = 2.5;  // wider than the 2 m corridors
  const AosScene scene(Tee(), {0, 0, 0}, o);
  for (const AosGateway& c : AnchoredGateways(scene)) EXPECT_TRUE(!c.has_p2 || c.length >= 2.5) << c.length;
  EXPECT_FALSE(AnchoredGateway(scene, {{1, -1}, EndpointType::kOccluding, {0, 1}, {1, 0}, {0, 1}, false, 1}));
}

TEST(AosAnchoredGateways, TypeFromTheAnchorP2AndTheRobotsSide) {
  AosGateway full = MakeRay({0, 0}, {0, 1});
  full.full_knowledge = true;
  TypeGateway(full);
  EXPECT_EQ(full.type, OT::kPartiallyObserved);
  full = MakeGateway({0, 0}, {0, 2});
  TypeGateway(full);
  EXPECT_EQ(full.type, OT::kObserved);
  // Indefinite anchor, observed side +x: potential when the robot is there,
  // beginning otherwise; p1 -> p2 ordered with the observed side on the right.
  // (The robot's side is the near side, behind psi, which MakeGateway turns
  // away from the robot.)
  AosGateway frontier = MakeGateway({0, 0}, {0, 2}, {1, 1});
  frontier.full_knowledge = false;
  frontier.observed_normal = {1, 0};
  AosGateway seen = frontier;
  TypeGateway(seen);
  EXPECT_EQ(seen.type, OT::kPotential);
  EXPECT_LT(Cross(seen.p2 - seen.p1, Vec2(1, 1) - seen.p1), 0);  // the robot (observed side) on the right
  AosGateway behind = MakeGateway({0, 0}, {0, 2}, {-1, 1});
  behind.full_knowledge = false;
  behind.observed_normal = {1, 0};
  TypeGateway(behind);
  EXPECT_EQ(behind.type, OT::kBeginning);
  EXPECT_NEAR((behind.p1 - Vec2(0, 0)).norm(), 0, 1e-12);
  AosGateway swapped = behind;
  swapped.observed_normal = {-1, 0};
  TypeGateway(swapped);
  EXPECT_EQ(swapped.type, OT::kPotential);
  EXPECT_NEAR((swapped.p1 - Vec2(0, 2)).norm(), 0, 1e-12);  // observed (-x) now on the right of p1 -> p2
  // Crossed from the +x side (step 6: the robot's trajectories come round a
  // corner there), the robot at -x is typed from +x: potential.
  AosGateway round = behind;
  round.psi_v = {-1, 0};
  TypeGateway(round);
  EXPECT_EQ(round.type, OT::kPotential);
}

// Two walls of a corridor leaving towards -y whose tops, at y = 0, are
// indefinite: the mouth between them is a frontier.
Psm OpenCorridorTop() {
  Psm psm;
  psm.walls.push_back(MakeWall(0, {{{{-1, -5}, EndpointType::kDihedral}, {{-1, 0}, EndpointType::kIndefinite}}}));
  psm.walls.push_back(MakeWall(1, {{{{1, 0}, EndpointType::kIndefinite}, {{1, -5}, EndpointType::kDihedral}}}));
  return psm;
}

TEST(AosAnchoredGateways, FrontierBetweenIndefiniteEndsFacingEachOther) {
  const AosOptions o;
  const auto inside = FrontierGateways(AosScene(OpenCorridorTop(), {0, -2, 0}, o));
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_NEAR((inside[0].p1 - Vec2(-1, 0)).norm(), 0, 1e-12);  // observed (-y) on the right of p1 -> p2
  EXPECT_NEAR((inside[0].p2 - Vec2(1, 0)).norm(), 0, 1e-12);
  AosGateway typed = inside[0];
  TypeGateway(typed);
  EXPECT_EQ(typed.type, OT::kPotential);
  typed = FrontierGateways(AosScene(OpenCorridorTop(), {0, 2, 0}, o)).at(0);
  TypeGateway(typed);
  EXPECT_EQ(typed.type, OT::kBeginning);
  // Walls that leave the frontier's line by less than frontier_min_side do
  // not say which side is observed.
  AosOptions strict;
  strict.frontier_min_side = 0.999;
  Psm slanted;
  slanted.walls.push_back(MakeWall(0, {{{{-6, -5}, EndpointType::kDihedral}, {{-1, 0}, EndpointType::kIndefinite}}}));
  slanted.walls.push_back(MakeWall(1, {{{{1, 0}, EndpointType::kIndefinite}, {{6, -5}, EndpointType::kDihedral}}}));
  EXPECT_EQ(FrontierGateways(AosScene(slanted, {0, -0.1, 0}, o)).size(), 1u);
  EXPECT_TRUE(FrontierGateways(AosScene(slanted, {0, -0.1, 0}, strict)).empty());
}

// A corner of full knowledge beyond the frontier's line, within its span
// and the field, says that side is observed there: no frontier (the main
// job's T-3 frames 97 - 139, a frontier from the near wall's end across the
// junction to the far wall's end with the stem's seen corners beyond it;
// network-29 frames 257 - 278, the far wall's two ends at a plus with its
// fourth corner 5 cm beyond). An indefinite end there, or a corner beyond
// the span, says nothing of the gap.
TEST(AosAnchoredGateways, NoFrontierWithACornerOfFullKnowledgeBeyondIt) {
  const AosOptions o;
  const auto with_wall = [](const Vec2& q, EndpointType t) {
    Psm psm = OpenCorridorTop();
    psm.walls.push_back(MakeWall(2, {{{q, t}, {q + Vec2(0, 2.5), EndpointType::kDihedral}}}));
    return psm;
  };
  EXPECT_TRUE(FrontierGateways(AosScene(with_wall({0.3, 0.05}, EndpointType::kOccluding), {0, -2, 0}, o)).empty());
  EXPECT_TRUE(FrontierGateways(AosScene(with_wall({-0.9, 1.0}, EndpointType::kDihedral), {0, -2, 0}, o)).empty());
  EXPECT_EQ(FrontierGateways(AosScene(with_wall({0.3, 0.05}, EndpointType::kIndefinite), {0, -2, 0}, o)).size(), 1u);
  EXPECT_EQ(FrontierGateways(AosScene(with_wall({1.5, 0.05}, EndpointType::kOccluding), {0, -2, 0}, o)).size(), 1u);
}

}  // namespace
}  // namespace hallway
