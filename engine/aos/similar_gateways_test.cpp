// Step 5 of the star: one way found twice keeps one gateway.
#include "engine/aos/similar_gateways.h"

#include <gtest/gtest.h>

#include "engine/aos/anchored_gateways.h"
#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using namespace testing::aos_models;
using OT = OpportunityType;

TEST(AosSimilarGateways, OneMouthFromItsTwoCornersIsOneGap) {
  const AosOptions o;
  const AosScene scene(Plus(), {0, 0, 0}, o);
  EXPECT_TRUE(SameGap(scene, MakeGateway({1, -1}, {1, 1}), MakeGateway({1, 1}, {1, -1})));
  // Perpendicular mouths sharing a corner are two ways.
  EXPECT_FALSE(SameGap(scene, MakeGateway({1, -1}, {1, 1}), MakeGateway({1, 1}, {-1, 1})));
}

TEST(AosSimilarGateways, MouthsSharingACornerAreOneGapOnlyWhenTheirOtherEndsShareAWall) {
  const AosOptions o;
  const AosScene scene(Plus(), {0, 0, 0}, o);
  const AosGateway mouth = MakeGateway({1, -1}, {1, 1});
  // The two arms of an acute fork: their mouths meet at the corner between
  // the arms and travel within similar_gateway_angle, and are two gaps.
  const AosGateway fork = MakeGateway({1, 1}, {1.6, 2.8});
  ASSERT_GT(fork.psi_v.dot(mouth.psi_v), scene.cos_similar());
  EXPECT_FALSE(SameGap(scene, mouth, fork));
  // A skew branch cut along the main wall and across the branch: the other
  // ends lie on one wall segment (y = -1, x >= 1), one gap.
  const AosGateway cut = MakeGateway({1, 1}, {3, -1});
  EXPECT_TRUE(SameGap(scene, mouth, cut));
}

TEST(AosSimilarGateways, FrontiersAreTheSameGapWithinTheOffset) {
  const AosOptions o;
  const AosScene scene(Psm{}, {0, 0, 0}, o);
  AosGateway a = MakeGateway({2, -1}, {2, 1}), near = MakeGateway({2.3, -1}, {2.3, 1}), far = MakeGateway({2.7, -1}, {2.7, 1});
  for (AosGateway* g : {&a, &near, &far}) g->full_knowledge = false;
  EXPECT_TRUE(SameGap(scene, a, near));
  EXPECT_FALSE(SameGap(scene, a, far));
  AosOptions wide;
  wide.similar_gateway_offset = 1.0;
  EXPECT_TRUE(SameGap(AosScene(Psm{}, {0, 0, 0}, wide), a, far));
}

TEST(AosSimilarGateways, InSeriesAndSpanningOnePassage) {
  const AosOptions o;
  const AosScene plus(Plus(), {0, 0, 0}, o);
  // The ray from the end of the wall y = 1 (x >= 1) and a mouth ending on that wall.
  const AosGateway ray = MakeRay({1, 1}, {0, 1});
  EXPECT_TRUE(InSeries(plus, ray, MakeGateway({5, 1}, {5, -1})));
  EXPECT_FALSE(InSeries(plus, ray, MakeGateway({-5, 1}, {-5, -1})));
  EXPECT_FALSE(InSeries(plus, MakeGateway({5, 1}, {5, -1}), MakeGateway({6, 1}, {6, -1})));  // both determined
  // The opening of the T's stem along the main wall and a cross-section of
  // the stem from its corner: one passage.
  const AosScene tee(Tee(), {0, 0, 0}, o);
  AosGateway opening = MakeGateway({1, -1}, {-1, -1});
  opening.across = false;
  EXPECT_TRUE(SpanOnePassage(tee, opening, MakeGateway({-1, -1}, {1, -1.5})));
  EXPECT_FALSE(SpanOnePassage(tee, opening, MakeGateway({-1, -1}, {-1, 1})));  // the other end on the far wall
  opening.full_knowledge = false;  // a frontier, not an opening
  EXPECT_FALSE(SpanOnePassage(tee, opening, MakeGateway({-1, -1}, {1, -1.5})));
}

TEST(AosSimilarGateways, BetterKeepsTheDeterminedShorterFullKnowledgeOne) {
  const AosOptions o;
  const AosScene scene(Psm{}, {0, 0, 0}, o);
  const AosGateway mouth = MakeGateway({2, -1}, {2, 1});
  EXPECT_TRUE(Better(scene, mouth, MakeRay({2, -1}, {0, 1})));
  EXPECT_FALSE(Better(scene, MakeRay({2, -1}, {0, 1}), mouth));
  EXPECT_TRUE(Better(scene, mouth, MakeGateway({2, -1}, {2.5, 1.5})));  // shorter
  AosGateway frontier = mouth;
  frontier.full_knowledge = false;
  frontier.type = OT::kBeginning;
  EXPECT_TRUE(Better(scene, mouth, frontier));
  // A potential frontier beyond the mouth (deeper along psi) says where the way leads.
  AosGateway beyond = MakeGateway({3, -1}, {3, 1});
  beyond.full_knowledge = false;
  beyond.type = OT::kPotential;
  EXPECT_TRUE(Better(scene, beyond, mouth));
}

TEST(AosSimilarGateways, EachMouthOfAPlusOnce) {
  const AosOptions o;
  const AosScene scene(Plus(), {0, 0, 0}, o);
  std::vector<AosGateway> gateways = AnchoredGateways(scene);
  ASSERT_GE(gateways.size(), 8u);  // each mouth from both corners
  RemoveSimilarGateways(scene, gateways);
  ASSERT_EQ(gateways.size(), 4u);
  for (const AosGateway& c : gateways) {
    EXPECT_EQ(c.type, OT::kObserved);
    EXPECT_NEAR(c.length, 2, 1e-12);
  }
}

TEST(AosSimilarGateways, NoRayThroughARegionWhoseMouthsAreSeen) {
  const AosOptions o;
  const AosScene scene(Plus(), {0, 0, 0}, o);
  // A ray from the corner (-1, 1) along +x meets the wall end (1, 1) 2 m
  // on; an observed mouth across its way before that drops it.
  std::vector<AosGateway> gateways = {MakeRay({-1, 1}, {1, 0}), MakeGateway({0.5, 0}, {0.5, 3})};
  gateways[0].full_knowledge = true;
  RemoveRaysIntoObservedMouths(scene, gateways);
  ASSERT_EQ(gateways.size(), 1u);
  EXPECT_TRUE(gateways[0].has_p2);
  // Beyond the first wall the mouth does not count.
  gateways = {MakeRay({-1, 1}, {1, 0}), MakeGateway({1.5, 0}, {1.5, 3})};
  gateways[0].full_knowledge = true;
  RemoveRaysIntoObservedMouths(scene, gateways);
  EXPECT_EQ(gateways.size(), 2u);
}

}  // namespace
}  // namespace hallway
