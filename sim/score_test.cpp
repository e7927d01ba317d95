// The scoring itself: truth against itself is correct, and each kind of
// structural change is caught.
#include <numbers>

#include <gtest/gtest.h>

#include "engine/geometry/convex.h"
#include "sim/knowledge.h"
#include "sim/region.h"
#include "sim/score.h"
#include "sim/sim_testing.h"

namespace hallway {
namespace {

using simtest::SmallCamera;
using simtest::TWorld;

struct Fixture {
  Psm truth;
  std::vector<Vec2> region;
};

// The knowledge after looking down the main corridor of the T from (-6, 0).
Fixture MainCorridorView() {
  const World w = TWorld();
  const Isometry3 T = CameraPoseOnRobot({-6, 0, 0}, {});
  KnowledgeAccumulator acc(w.truth);
  acc.Observe(SmallCamera(), T, {});
  return {acc.KnowledgePsm(), ScoringRegion(SmallCamera(), T, 10.0)};
}

Wall* FindMutable(Psm& psm, int id) {
  for (Wall& w : psm.walls)
    if (w.id == id) return &w;
  return nullptr;
}

TEST(SimScore, TruthAgainstItselfIsCorrect) {
  const Fixture f = MainCorridorView();
  ASSERT_GE(f.truth.walls.size(), 3u);
  const PsmScore s = ScorePsm(f.truth, f.truth, f.region);
  EXPECT_TRUE(s.correct) << (s.reasons.empty() ? "" : s.reasons[0]);
  EXPECT_EQ(s.matched_walls, s.truth_walls);
  for (double e : s.endpoint_errors) EXPECT_EQ(e, 0.0);
  // Renumbered wall ids do not matter.
  Psm renamed = f.truth;
  for (Wall& w : renamed.walls) w.id += 40;
  EXPECT_TRUE(ScorePsm(renamed, f.truth, f.region).correct);
}

TEST(SimScore, MissingWallIsDetected) {
  const Fixture f = MainCorridorView();
  Psm est = f.truth;
  est.walls.erase(est.walls.begin());
  const PsmScore s = ScorePsm(est, f.truth, f.region);
  EXPECT_FALSE(s.correct);
  ASSERT_FALSE(s.reasons.empty());
  EXPECT_NE(s.reasons[0].find("has no matching estimated wall"), std::string::npos) << s.reasons[0];
  // An extra wall is caught the other way round.
  EXPECT_FALSE(ScorePsm(f.truth, est, f.region).correct);
}

TEST(SimScore, WrongEndpointTypeIsDetected) {
  const Fixture f = MainCorridorView();
  Psm est = f.truth;
  Wall* top = FindMutable(est, 1);
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(top->segments[0].second.type, EndpointType::kOccluding);
  top->segments[0].second.type = EndpointType::kDihedral;
  const PsmScore s = ScorePsm(est, f.truth, f.region);
  EXPECT_FALSE(s.correct);
  ASSERT_EQ(s.reasons.size(), 1u);
  EXPECT_NE(s.reasons[0].find("dihedral, truth occluding"), std::string::npos) << s.reasons[0];
}

TEST(SimScore, WallMovedBeyondToleranceIsDetectedWithinToleranceIsNot) {
  const Fixture f = MainCorridorView();
  for (double shift : {0.05, 0.4}) {
    Psm est = f.truth;
    Wall* bottom = FindMutable(est, 0);
    ASSERT_NE(bottom, nullptr);
    const Vec2 n = bottom->line.normal();
    bottom->line.d += shift;
    for (WallSegment& s : bottom->segments) s.first.p += shift * n, s.second.p += shift * n;
    const PsmScore s = ScorePsm(est, f.truth, f.region);
    EXPECT_EQ(s.correct, shift < ScoreOptions{}.offset_tolerance) << "shift " << shift;
    if (shift < 0.1) {
      ASSERT_EQ(s.offset_errors.size(), static_cast<std::size_t>(s.matched_walls));
      EXPECT_NEAR(*std::max_element(s.offset_errors.begin(), s.offset_errors.end()), shift, 1e-9);
    }
  }
}

TEST(SimScore, MissingOpeningAndMovedEndpointAreDetected) {
  const Fixture f = MainCorridorView();
  Psm est = f.truth;
  Wall* top = FindMutable(est, 1);
  ASSERT_EQ(top->segments.size(), 2u);
  WallSegment joined{top->segments[0].first, top->segments[1].second};
  top->segments = {joined};
  EXPECT_FALSE(ScorePsm(est, f.truth, f.region).correct) << "the opening is missing";
  est = f.truth;
  FindMutable(est, 1)->segments[0].second.p += Vec2(-0.5, 0);
  EXPECT_FALSE(ScorePsm(est, f.truth, f.region).correct) << "the opening's edge moved 0.5 m";
}

TEST(SimScore, StructureOutsideTheRegionIsIgnored) {
  const Fixture f = MainCorridorView();
  Psm est = f.truth;
  est.walls.push_back(MakeWall(77, {simtest::Seg({100, 5}, {90, 5})}));
  EXPECT_TRUE(ScorePsm(est, f.truth, f.region).correct);
}

Aos TJunctionStar() {
  Aos a;
  a.paths = 2;
  a.opportunities = {{0, PathDirection::kPlus, OpportunityType::kObserved, {{1, -1}, Vec2(1, 1), 0.0}},
                     {1, PathDirection::kPlus, OpportunityType::kObserved, {{1, 1}, Vec2(-1, 1), std::numbers::pi / 2}},
                     {0, PathDirection::kMinus, OpportunityType::kObserved, {{-1, 1}, Vec2(-1, -1), std::numbers::pi}},
                     {1, PathDirection::kMinus, OpportunityType::kUnnavigable, {{-1, -1}, Vec2(1, -1), -std::numbers::pi / 2}}};
  return a;
}

TEST(SimScore, AosAgainstItselfAndRotatedIsCorrect) {
  const Aos t = TJunctionStar();
  EXPECT_TRUE(ScoreAos(t, t).correct);
  Aos rotated = t;
  std::rotate(rotated.opportunities.begin(), rotated.opportunities.begin() + 1, rotated.opportunities.end());
  EXPECT_TRUE(ScoreAos(rotated, t).correct);
  // Renaming paths and flipping a path's +/- changes nothing.
  Aos renamed = t;
  for (Opportunity& o : renamed.opportunities) {
    o.path = 1 - o.path;
    if (o.path == 0) o.direction = Opposite(o.direction);
  }
  EXPECT_TRUE(ScoreAos(renamed, t).correct);
}

TEST(SimScore, AosChangesAreDetected) {
  const Aos t = TJunctionStar();
  Aos swapped = t;  // pair 0 with 1 instead of 0 with 2
  swapped.opportunities[1].path = 0;
  swapped.opportunities[1].direction = PathDirection::kMinus;
  swapped.opportunities[2].path = 1;
  swapped.opportunities[2].direction = PathDirection::kPlus;
  const AosScore s = ScoreAos(swapped, t);
  EXPECT_FALSE(s.correct);
  ASSERT_FALSE(s.reasons.empty());
  EXPECT_NE(s.reasons[0].find("path"), std::string::npos) << s.reasons[0];

  Aos typed = t;
  typed.opportunities[3].type = OpportunityType::kPotential;
  EXPECT_FALSE(ScoreAos(typed, t).correct);

  Aos turned = t;
  turned.opportunities[1].gateway.psi += 0.5;
  EXPECT_FALSE(ScoreAos(turned, t).correct);
  turned.opportunities[1].gateway.psi = t.opportunities[1].gateway.psi + 0.1;
  EXPECT_TRUE(ScoreAos(turned, t).correct) << "within 15 degrees";

  Aos fewer = t;
  fewer.opportunities.pop_back();
  EXPECT_FALSE(ScoreAos(fewer, t).correct);
}

// Two opportunities pointing the same way, an opening along a wall and the
// unnavigable opposite of another way: the truth's directions tie exactly
// (ordered by type), the estimate's differ by a rounding, which orders them.
TEST(SimScore, OpportunitiesTiedWithinPsiTieCompareOrderedByType) {
  Aos t;
  t.paths = 3;
  t.opportunities = {{0, PathDirection::kPlus, OpportunityType::kExiting, {{-1, 0}, Vec2(-1, 1), -2.8}},
                     {1, PathDirection::kPlus, OpportunityType::kPartiallyObserved, {{1, 0}, std::nullopt, -1.2261}},
                     {2, PathDirection::kPlus, OpportunityType::kUnnavigable, {{0.5, -1}, std::nullopt, -1.2261}},
                     {0, PathDirection::kMinus, OpportunityType::kUnnavigable, {{0, 1}, std::nullopt, 0.34}},
                     {1, PathDirection::kMinus, OpportunityType::kUnnavigable, {{-1, 1}, std::nullopt, 1.0}},
                     {2, PathDirection::kMinus, OpportunityType::kObserved, {{-1, 2}, Vec2(1, 2), 1.9}}};
  Aos e = t;
  e.opportunities[1].gateway.psi = -1.2260;
  e.opportunities[2].gateway.psi = -1.2271;
  std::swap(e.opportunities[1], e.opportunities[2]);  // counter-clockwise by psi
  EXPECT_TRUE(ScoreAos(e, t).correct) << "0.06 degrees apart: one tie";
  ScoreOptions strict;
  strict.psi_tie = 0;
  EXPECT_FALSE(ScoreAos(e, t, strict).correct) << "compared as given, the rounding's order differs";
  Aos apart = t;  // 5 degrees apart: no tie, the order is the structure's
  apart.opportunities[1].gateway.psi = -1.2261 + 0.087;
  std::swap(apart.opportunities[1], apart.opportunities[2]);
  EXPECT_FALSE(ScoreAos(apart, t).correct);
}

TEST(SimScore, SequenceSummaryAndJson) {
  const Fixture f = MainCorridorView();
  Psm est = f.truth;
  est.walls.pop_back();
  std::vector<FrameScore> frames(4);
  for (int i = 0; i < 4; ++i) {
    frames[static_cast<std::size_t>(i)].frame = i;
    frames[static_cast<std::size_t>(i)].psm = ScorePsm(i == 3 ? est : f.truth, f.truth, f.region);
    frames[static_cast<std::size_t>(i)].aos = ScoreAos(TJunctionStar(), TJunctionStar());
  }
  const SequenceScore s = Summarize(frames);
  EXPECT_DOUBLE_EQ(s.psm_correct_fraction, 0.75);
  EXPECT_DOUBLE_EQ(s.aos_correct_fraction, 1.0);
  const Json j = ToJson(s, {});
  EXPECT_EQ(j["schema"], "hallway.score/1");
  EXPECT_EQ(j["frames"].size(), 4u);
  EXPECT_EQ(j["frames"][3]["psm"]["correct"], false);
  EXPECT_DOUBLE_EQ(j["summary"]["psm_correct_fraction"].get<double>(), 0.75);
}

TEST(SimRegion, IsTheVisionConeDilatedByFourMetres) {
  const PinholeIntrinsics K = SmallCamera();
  const Isometry3 T = CameraPoseOnRobot({0, 0, 0}, {});
  const std::vector<Vec2> region = ScoringRegion(K, T, 10.0);
  EXPECT_TRUE(InConvexPolygon({-3.9, 0}, region)) << "4 m behind the camera";
  EXPECT_FALSE(InConvexPolygon({-4.1, 0}, region));
  EXPECT_TRUE(InConvexPolygon({13.9, 0}, region));
  EXPECT_FALSE(InConvexPolygon({14.1, 0}, region));
  // Off the cone's left edge (at 41 degrees), along its outward normal.
  const double a = 41.0 * std::numbers::pi / 180.0;
  const Vec2 normal(-std::sin(a), std::cos(a));
  EXPECT_FALSE(InConvexPolygon(5.0 * UnitVector(a) + 4.1 * normal, region));
  EXPECT_TRUE(InConvexPolygon(5.0 * UnitVector(a) + 3.9 * normal, region));
}

// The hypothesis set's coverage: a set holds a truth wall when one of its
// walls matches it (one may match several); extra walls cost nothing, a
// missing or moved one is counted.
TEST(SimScore, CoverageCountsTheTruthWallsASetHolds) {
  const Fixture f = MainCorridorView();
  const Coverage all = CoverTruthWalls(f.truth, f.truth, f.region);
  ASSERT_GE(all.truth_walls, 3);
  EXPECT_TRUE(all.complete());
  Psm more = f.truth;
  Wall extra = f.truth.walls.front();
  extra.id = 99;
  for (WallSegment& s : extra.segments) s.first.p += 0.5 * s.free_normal(), s.second.p += 0.5 * s.free_normal();
  extra.line.d += 0.5 * (extra.line.normal().dot(extra.segments.front().free_normal()));
  more.walls.push_back(extra);
  EXPECT_TRUE(CoverTruthWalls(more, f.truth, f.region).complete()) << "an extra alternative costs nothing";
  Psm fewer = f.truth;
  fewer.walls.erase(fewer.walls.begin());
  const Coverage c = CoverTruthWalls(fewer, f.truth, f.region);
  EXPECT_EQ(c.covered, all.truth_walls - 1);
  EXPECT_FALSE(c.complete());
  EXPECT_EQ(CoverTruthWalls(Psm{}, f.truth, f.region).covered, 0);
}

}  // namespace
}  // namespace hallway
