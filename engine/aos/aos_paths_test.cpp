// Steps 8 and 9 of the star: paths by the unambiguous match of eq. 6, the
// unnavigable opposite of a lone opportunity, and the CCW order.
#include "engine/aos/aos_paths.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;
constexpr double kPi = std::numbers::pi;

// The mouths of the hand-built T (east, west, stem) as seen from its centre.
std::vector<AosGateway> TeeMouths() { return {MakeGateway({1, -1}, {1, 1}), MakeGateway({-1, 1}, {-1, -1}), MakeGateway({-1, -1}, {1, -1})}; }

TEST(AosPaths, TheThroughCorridorOfATIsAnUnambiguousMatch) {
  const AosOptions o;
  const AosScene scene(Tee(), {0, 0, 0}, o);
  std::vector<AosGateway> mouths = TeeMouths();
  const PathCandidates c = FindPathCandidates(scene, mouths);
  EXPECT_EQ(c.count, (std::vector<int>{1, 1, 0}));
  EXPECT_EQ(c.only[0], 1);
  EXPECT_EQ(c.only[1], 0);
  EXPECT_EQ(MatchPaths(c, mouths), 2);
  EXPECT_EQ(mouths[0].path, mouths[1].path);
  EXPECT_NE(mouths[2].path, mouths[0].path);
}

TEST(AosPaths, AmbiguousCandidatesLeaveEveryOpportunityAlone) {
  // A symmetric Y: each mouth's candidates are the other two once the
  // threshold admits 120 degrees (seed figure 3b), so none is unambiguous.
  AosOptions o;
  o.path_similarity_threshold = 0.3;
  const AosScene scene(Junction({kPi / 2, kPi / 2 + 2 * kPi / 3, kPi / 2 + 4 * kPi / 3}), {0, 0, 0}, o);
  std::vector<AosGateway> mouths;
  for (double a : {kPi / 2, kPi / 2 + 2 * kPi / 3, kPi / 2 + 4 * kPi / 3}) {
    const Vec2 u = UnitVector(a), c = 1.5 * u;
    mouths.push_back(MakeGateway(c - Perp(u), c + Perp(u)));
  }
  const PathCandidates c = FindPathCandidates(scene, mouths);
  EXPECT_EQ(c.count, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(MatchPaths(c, mouths), 3);
}

TEST(AosPaths, TheUnnavigableOppositeMeetsTheFirstWall) {
  const AosOptions o;
  const AosScene scene(Tee(), {0, 0, 0}, o);
  const AosGateway stem = TeeMouths()[2];
  const AosGateway u = UnnavigableOpposite(scene, stem);
  EXPECT_EQ(u.type, OpportunityType::kUnnavigable);
  EXPECT_FALSE(u.has_p2);
  EXPECT_NEAR((u.p1 - Vec2(0, 1)).norm(), 0, 1e-12);  // the far wall of the through corridor
  EXPECT_NEAR((u.psi_v - Vec2(0, 1)).norm(), 0, 1e-12);
  // No wall within 2 field radii + the longest gateway: the marker lies at
  // that distance behind the lone gateway's centre (0, -1), wherever the
  // robot stands in the region (it was the centre mirrored across the
  // robot, and moved with it: a rare plus's region, RC seeds 5 - 7).
  const double range = 2 * o.field_radius + o.max_gateway_length;
  for (const Vec2& robot : {Vec2(0, 0), Vec2(0.4, 0.3), Vec2(-0.5, -0.2)}) {
    const AosGateway far = UnnavigableOpposite(AosScene(Psm{}, {robot.x(), robot.y(), 0}, o), stem);
    EXPECT_NEAR((far.p1 - Vec2(0, -1 + range)).norm(), 0, 1e-12) << robot.transpose();
  }

  std::vector<AosGateway> mouths = TeeMouths();
  const int paths = MatchPaths(FindPathCandidates(scene, mouths), mouths);
  AddUnnavigableOpposites(scene, paths, mouths);
  ASSERT_EQ(mouths.size(), 4u);
  EXPECT_EQ(mouths[3].path, mouths[2].path);
}

TEST(AosPaths, OrderedStarIsCounterClockwiseWithPathsByFirstAppearance) {
  std::vector<AosGateway> g = TeeMouths();  // psi 0, pi, -pi/2
  g[0].path = g[1].path = 2;  // renumbered 1: the stem comes first
  g[2].path = 0;
  const Aos aos = OrderedStar(g);
  ASSERT_EQ(aos.opportunities.size(), 3u);
  EXPECT_EQ(aos.paths, 2);
  EXPECT_NEAR(aos.opportunities[0].gateway.psi, -kPi / 2, 1e-12);
  EXPECT_NEAR(aos.opportunities[1].gateway.psi, 0, 1e-12);
  EXPECT_NEAR(aos.opportunities[2].gateway.psi, kPi, 1e-12);
  EXPECT_EQ(aos.opportunities[0].path, 0);
  EXPECT_EQ(aos.opportunities[1].path, 1);
  EXPECT_EQ(aos.opportunities[2].path, 1);
  EXPECT_EQ(aos.opportunities[1].direction, PathDirection::kPlus);
  EXPECT_EQ(aos.opportunities[2].direction, PathDirection::kMinus);
}

// Issue 11 (a rare T's dead end, RC seed 3): an exiting opportunity and an
// unnavigable one a rounding apart. By psi alone their order flips with the
// rounding, so the mirror of the world gave the other order; a tie (within
// kAosTieAngle) is ordered by type, the same way in both, and a checked star
// accepts it (InStarOrder).
TEST(AosPaths, ATieWithinARoundingIsOrderedByType) {
  for (const double sign : {1.0, -1.0}) {  // the world and its mirror: psi -> -psi
    const double psi = sign * 1.2;
    AosGateway exiting = MakeRay({0, 0}, {0, 1});
    exiting.type = OpportunityType::kExiting;
    exiting.psi_v = UnitVector(psi - sign * 4e-16);
    exiting.path = 0;
    AosGateway unnavigable = exiting;
    unnavigable.type = OpportunityType::kUnnavigable;
    unnavigable.psi_v = UnitVector(psi + sign * 4e-16);
    unnavigable.path = 1;
    AosGateway other = exiting;
    other.type = OpportunityType::kObserved;
    other.psi_v = UnitVector(psi + sign * 1e-6);  // a real difference: by psi
    other.path = 2;
    const Aos aos = OrderedStar({other, exiting, unnavigable});
    ASSERT_EQ(aos.opportunities.size(), 3u);
    const std::size_t tie = sign > 0 ? 0 : 1;  // the tie before `other`, or after it in the mirror
    EXPECT_EQ(aos.opportunities[tie].type, OpportunityType::kUnnavigable) << sign;
    EXPECT_EQ(aos.opportunities[tie + 1].type, OpportunityType::kExiting) << sign;
    for (std::size_t i = 1; i < 3; ++i) EXPECT_TRUE(InStarOrder(aos.opportunities[i - 1], aos.opportunities[i])) << sign << " " << i;
  }
  Opportunity a, b;
  a.type = OpportunityType::kExiting;
  b.type = OpportunityType::kUnnavigable;
  a.gateway.psi = 1.0;
  b.gateway.psi = 1.0 + 1e-12;
  EXPECT_FALSE(InStarOrder(a, b));  // a tie out of type order
  EXPECT_TRUE(InStarOrder(b, a));
  b.gateway.psi = 1.0 + 1e-6;
  EXPECT_TRUE(InStarOrder(a, b));  // not a tie: by psi
  EXPECT_FALSE(InStarOrder(b, a));
}

}  // namespace
}  // namespace hallway
