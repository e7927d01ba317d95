// ExtractAos on hand-built models whose stars are known exactly.
#include "engine/aos/extract_aos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <iostream>

#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "tests/testing/aos_checks.h"
#include "tests/testing/aos_models.h"

namespace hallway {
namespace {

using testing::ExpectAosInvariants;
using testing::PsmFromPolygon;
using namespace testing::aos_models;
constexpr double kPi = std::numbers::pi;
constexpr double h = kHalfWidth;
constexpr double L = kArmLength;

using OT = OpportunityType;

std::vector<OT> Types(const Aos& aos) {
  std::vector<OT> t;
  for (const auto& o : aos.opportunities) t.push_back(o.type);
  return t;
}
std::vector<double> Psis(const Aos& aos) {
  std::vector<double> t;
  for (const auto& o : aos.opportunities) t.push_back(o.gateway.psi);
  return t;
}
void ExpectPsis(const Aos& aos, const std::vector<double>& want) {
  ASSERT_EQ(aos.opportunities.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(aos.opportunities[i].gateway.psi, want[i], 1e-9) << i;
}
bool SamePath(const Aos& aos, int i, int j) { return aos.opportunities[i].path == aos.opportunities[j].path; }

Aos Extract(const Psm& psm, Pose2 at) {
  Aos aos = ExtractAos(psm, at);
  EXPECT_TRUE(ExpectAosInvariants(psm, at, aos));
  if (::testing::Test::HasFailure()) std::cerr << DumpJson(ToJson(aos));
  return aos;
}

TEST(AosExtract, PlusHasFourObservedOnTwoPaths) {
  const Aos aos = Extract(Plus(), {0.2, -0.3, 1.0});
  ExpectPsis(aos, {-kPi / 2, 0, kPi / 2, kPi});
  EXPECT_EQ(Types(aos), std::vector<OT>(4, OT::kObserved));
  EXPECT_EQ(aos.paths, 2);
  EXPECT_TRUE(SamePath(aos, 0, 2));
  EXPECT_TRUE(SamePath(aos, 1, 3));
  EXPECT_TRUE(aos.AtPlace());
  // The mouth of the east arm: x = h from y = -h to h.
  const Gateway& east = aos.opportunities[1].gateway;
  ASSERT_TRUE(east.p2);
  EXPECT_NEAR(east.p1.x(), h, 1e-12);
  EXPECT_NEAR(std::abs(east.p1.y() - east.p2->y()), 2 * h, 1e-12);
}

TEST(AosExtract, TeeHasThreeObservedAndOneUnnavigable) {
  const Aos aos = Extract(Tee(), {0, 0, 0});
  ExpectPsis(aos, {-kPi / 2, 0, kPi / 2, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kObserved, OT::kObserved, OT::kUnnavigable, OT::kObserved}));
  EXPECT_EQ(aos.paths, 2);
  EXPECT_TRUE(SamePath(aos, 1, 3));
  EXPECT_TRUE(SamePath(aos, 0, 2));
  // The unnavigable gateway marks the wall opposite the stem.
  EXPECT_NEAR(aos.opportunities[2].gateway.p1.y(), h, 1e-12);
  EXPECT_FALSE(aos.opportunities[2].gateway.p2);
}

TEST(AosExtract, EllHasTwoObservedAndTwoUnnavigable) {
  const Aos aos = Extract(Ell(), {0, 0, 0});
  ExpectPsis(aos, {-kPi / 2, 0, kPi / 2, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kUnnavigable, OT::kUnnavigable, OT::kObserved, OT::kObserved}));
  EXPECT_EQ(aos.paths, 2);
  EXPECT_TRUE(SamePath(aos, 0, 2));
  EXPECT_TRUE(SamePath(aos, 1, 3));
}

TEST(AosExtract, SymmetricYHasThreePaths) {
  const Aos aos = Extract(Junction({0, 2 * kPi / 3, -2 * kPi / 3}), {0, 0, 0});
  EXPECT_EQ(aos.paths, 3);
  int observed = 0, unnavigable = 0;
  for (const auto& o : aos.opportunities) (o.type == OT::kObserved ? observed : unnavigable) += 1;
  EXPECT_EQ(observed, 3);
  EXPECT_EQ(unnavigable, 3);
  for (const auto& o : aos.opportunities)
    if (o.type == OT::kObserved) {
      const double a = std::remainder(o.gateway.psi, 2 * kPi / 3);
      EXPECT_NEAR(a, 0, 1e-9) << "observed psi along a branch: " << o.gateway.psi;
    }
}

// Issue 11: at a Y whose two branches are 30 - 50 deg apart the two mouths
// meet at the corner between the branches, and the similar-gateway rule took
// the touching mouths for one gap (30 - 32 deg: a branch missing; 35 - 45:
// one branch typed exiting). Each is its own gap: 3 observed, and the star of
// the mirror-symmetric fork is mirror-symmetric about the fork's bisector.
TEST(AosExtract, AcuteYHasBothBranchesObserved) {
  for (double deg : {30.0, 31.0, 32.0, 35.0, 40.0, 45.0, 49.0}) {
    const double g = deg * kPi / 180;
    const Aos aos = Extract(Junction({0, g, kPi + g / 2}), {0, 0, 0});
    std::vector<double> observed;
    for (const auto& o : aos.opportunities)
      if (o.type == OT::kObserved) observed.push_back(o.gateway.psi);
    ASSERT_EQ(observed.size(), 3u) << deg << " deg: " << DumpJson(ToJson(aos));
    for (double want : {0.0, g, WrapAngle(kPi + g / 2)}) {
      bool found = false;
      for (double psi : observed) found = found || std::abs(WrapAngle(psi - want)) < 1e-6;
      EXPECT_TRUE(found) << deg << " deg: no observed opportunity along " << want;
    }
    // Mirror symmetry about the bisector at g / 2: psi -> g - psi.
    for (const auto& o : aos.opportunities) {
      bool mirrored = false;
      for (const auto& m : aos.opportunities)
        mirrored = mirrored || (m.type == o.type && std::abs(WrapAngle(g - o.gateway.psi - m.gateway.psi)) < 1e-6);
      EXPECT_TRUE(mirrored) << deg << " deg: psi " << o.gateway.psi << " has no mirror image";
    }
  }
}

TEST(AosExtract, SkewBranchGivesOneOpportunityAlongTheBranch) {
  // A straight corridor (0 and 180 deg) with a branch at 60 deg.
  const Aos aos = Extract(Junction({0, kPi / 3, kPi}), {0, 0, 0});
  ExpectPsis(aos, {-2 * kPi / 3, 0, kPi / 3, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kUnnavigable, OT::kObserved, OT::kObserved, OT::kObserved}));
  EXPECT_TRUE(SamePath(aos, 1, 3));
  EXPECT_TRUE(SamePath(aos, 0, 2));
}

// Issue 11 (rare network seed 0, node 4): a 1.31 m corridor crossing a
// 4.51 m one at 50 deg. The narrow corridor's openings in the wide one's
// walls do not overlap along it, so the cross-sections of the wide corridor
// from the two obtuse corners leave a strip with both wide walls between
// them; they cross the narrow corridor's wall line through its opening and
// cut through the crossing, and the star at its centre was 2 observed on 1
// path. The crossing is one junction (docs/worlds.md: each mouth at the
// farther corner): 4 observed along the arms, opposite arms paired.
TEST(AosExtract, SkewPlusOfUnequalWidthsHasFourArms) {
  const double a = 50 * kPi / 180;
  const std::vector<double> arms = {0, a, kPi, kPi + a};
  for (double narrow : {0.655, 0.45}) {
    const Psm plus = Junction(arms, {2.255, narrow, 2.255, narrow});
    // Every corner of the crossing inside the field (the farthest 3.6 m away).
    for (const Pose2 at : {Pose2{0, 0, 0}, Pose2{0.1, 0.1, 1}, Pose2{-0.1, 0.05, 2}}) {
      const Aos aos = Extract(plus, at);
      ExpectPsis(aos, {WrapAngle(kPi + a), 0, a, kPi});
      EXPECT_EQ(Types(aos), std::vector<OT>(4, OT::kObserved)) << DumpJson(ToJson(aos));
      EXPECT_EQ(aos.paths, 2);
      if (aos.opportunities.size() == 4) {
        EXPECT_TRUE(SamePath(aos, 0, 2));
        EXPECT_TRUE(SamePath(aos, 1, 3));
      }
    }
  }
}

// Rare Y seed 154: two narrow arms (1.85 m and 1.68 m) meet at an acute tip
// inside the junction, beside a 4.03 m arm. From the centroid the tip hides
// the whole mouth of the NW arm, yet that mouth bounds the robot's region: a
// trajectory round the tip reaches it (step 6). Before, the star was 2
// observed on 1 path (the mouth dropped as unseen).
TEST(AosExtract, AMouthHiddenByAnAcuteTipStillBoundsTheRegion) {
  const double deg = kPi / 180;
  const Psm y = Junction({-24.6415 * deg, 125.8622 * deg, 171.2395 * deg}, {2.0148, 0.9252, 0.8388});
  const Aos aos = Extract(y, {-2.818, 0.507, 0});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kUnnavigable, OT::kObserved, OT::kObserved, OT::kObserved})) << DumpJson(ToJson(aos));
  ASSERT_EQ(aos.opportunities.size(), 4u);
  EXPECT_NEAR(aos.opportunities[2].gateway.psi, 125.86 * deg, 1e-3);  // the hidden mouth, along its arm
  EXPECT_EQ(aos.paths, 2);
}

// Rare Y seed 4507561325404332 (RC seed 4 of the region property): a 2.56 m
// arm (N) between a 4.40 m one (SE) and a 1.48 m one (NW). The N mouth runs
// from the N arm's east corner to its west wall, 6 cm from the acute tip
// between the N and NW arms; beyond the tip its line runs on through the
// junction. A robot there, on the far side of that line, reaches the mouth
// round the tip, and its trajectories cross it northward, as from the
// centre: psi is taken from the side they come from, not from the side of
// the line the robot stands on (which reversed the N mouth: observed
// southward and unnavigable northward). On the line itself the tip hides
// the mouth's near end, so it is not seen edge-on (before, it was dropped:
// one path of two observed). Rare Y seed 8125726058407671 (RC seed 6) is
// the same beyond the tip of its W and SW arms. (The generated truth's
// corners.)
void ExpectTheCentresStarAcrossAMouthsLine(const Psm& y, const Pose2& centre_at, const Vec2& on_line, const Vec2& across, int hidden, double psi) {
  const Aos centre = Extract(y, centre_at);
  ASSERT_EQ(centre.opportunities.size(), 4u) << DumpJson(ToJson(centre));
  EXPECT_NEAR(centre.opportunities[hidden].gateway.psi, psi, 1e-3);  // the hidden mouth, along its arm
  // On one side of the mouth's line, 1 mm from it, on it, 1 mm beyond it and beyond.
  for (const double t : {-0.05, -0.001, 0.0, 0.001, 0.05, 0.2}) {
    const Vec2 p = on_line + t * across;
    const Aos aos = Extract(y, {p.x(), p.y(), 1.57});
    EXPECT_EQ(Types(aos), Types(centre)) << t << ": " << DumpJson(ToJson(aos));
    ASSERT_EQ(aos.opportunities.size(), 4u) << t;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(aos.opportunities[i].gateway.psi, centre.opportunities[i].gateway.psi, 1e-9) << t << " " << i;
      EXPECT_NEAR((aos.opportunities[i].gateway.p1 - centre.opportunities[i].gateway.p1).norm(), 0, 1e-9) << t << " " << i;
    }
  }
}

TEST(AosExtract, AMouthReachedRoundATipIsCrossedTheWayItsTrajectoriesGo) {
  const Psm y4 = PsmFromPolygon({{-1.4971913483374535, 2.380606810830585},
                                 {-4.502745123763626, 5.139253328210051},
                                 {-5.505468994810204, 4.046782619350678},
                                 {-3.953644569716155, 2.622441095046037},
                                 {3.2074619361487127, -10.412392397938106},
                                 {7.068088133922922, -8.291432786411528},
                                 {1.0462421908427082, 2.6696888117894138},
                                 {0.2757538629934616, 11.29858580548697},
                                 {-2.2731697228056715, 11.070988248942689}});
  ExpectTheCentresStarAcrossAMouthsLine(y4, {-1.6, 1.8, 0}, {-2.1531213208251936, 2.3840}, {0, 1}, 2, 1.6598);
  const Psm y6 = PsmFromPolygon({{-2.6511272179364744, -6.961400853920779},
                                 {-0.419999615943722, -7.437282951270557},
                                 {0.6848014517045231, -2.2575290364488643},
                                 {10.245400910277018, 6.23728310462521},
                                 {7.399313149180953, 9.440450479712613},
                                 {-4.806720919859757, -1.4048910549208882},
                                 {-12.840191234172362, -5.386001083245933},
                                 {-12.062655399711415, -6.954988375738392},
                                 {-1.5372183343568828, -1.7389458170533938}});
  ExpectTheCentresStarAcrossAMouthsLine(y6, {-2.3, -2.0, 0}, {-2.5537324809118322, -1.5657547190121941}, {0, 1}, 1, -1.7809);
}

// Rare Y seed 1648: the mouths of a 1.45 m S arm and a 2.63 m SE arm, each
// anchored at its outer corner, end 0.35 m apart on either wall of the tip
// between the arms, 49.6 deg apart: two gaps with a wall between them, not one
// way found twice (step 5). Before, the SE mouth was dropped as similar and
// the SE way was an exit.
TEST(AosExtract, MouthsEndingOnEitherWallOfATipAreTwoGaps) {
  const double deg = kPi / 180;
  const Psm y = Junction({-99.4863 * deg, -49.8754 * deg, 110.3737 * deg}, {0.7235, 1.3164, 2.0194});
  for (const Pose2 at : {Pose2{0.354, -2.079, -3.141}, Pose2{0.3, -2.0, 0}, Pose2{0.5, -1.9, 1}}) {
    const Aos aos = Extract(y, at);
    int observed = 0;
    for (const Opportunity& o : aos.opportunities) observed += o.type == OT::kObserved;
    EXPECT_EQ(observed, 3) << DumpJson(ToJson(aos));
    EXPECT_EQ(aos.opportunities.size(), 6u);
  }
}

// Rare network seed 810432514436, the T at node 3: a 4.49 m corridor ends
// in a short stub (a dead end), and beside the stub a 1.36 m slot leaves it,
// its walls 1.1 deg off perpendicular. The slot's cross-section from the
// block's corner passes 2.7 cm beside the slot's outer corner and runs on
// along the stub to its end wall; the one from the outer corner ends on the
// block's wall 3 cm from that corner. The two lie across each other (one
// passage cut twice), though the way between their near ends runs round
// the block's corner: the longer one hid the stub's mouth. (World
// coordinates of the generated truth, the far ends cut off.)
TEST(AosExtract, TwoCutsOfOneSlotBesideAStubAreOneGap) {
  const Vec2 block{7.4104483463684225, 3.5466060754985382}, outer{8.431608058543492, 4.447922831043245};
  const Vec2 end_r{10.199844513267442, 6.00863965663461}, end_l{7.228870439720138, 9.374647235168608};
  const Vec2 along{0.7497309480948213, 0.661742778932147}, slot{0.6763152356933239, -0.7366123145651883};
  const Vec2 back = block - 8 * along;
  const Psm t = PsmFromPolygon({block, block + 6 * slot, outer + 6 * slot, outer, end_r, end_l, back + (end_l - end_r), back});
  const Aos aos = Extract(t, {6.4394584365400211, 5.6748138861655057, 0});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kObserved, OT::kObserved, OT::kObserved, OT::kUnnavigable})) << DumpJson(ToJson(aos));
  ASSERT_EQ(aos.opportunities.size(), 4u);
  EXPECT_NEAR(aos.opportunities[2].gateway.psi, 0.7231409223068423, 1e-6);  // the stub's mouth, along the corridor
  EXPECT_EQ(aos.paths, 2);
  EXPECT_TRUE(SamePath(aos, 0, 2));
}

// A stem 36 - 39 deg off the main corridor (rare T seed 1743): its opening
// along the main wall and its cross-section travel more than
// similar_gateway_angle apart, yet they cut one passage (the triangle
// between them is walled on its third side); the cross-section is kept.
TEST(AosExtract, AcuteSkewStemIsCutOnceAcrossIt) {
  for (double deg : {36.0, 38.2, 39.0}) {
    const double a = deg * kPi / 180;
    const Psm t = Junction({0, a, kPi}, {1.245, 0.87, 1.245});
    for (const Pose2 at : {Pose2{1.4, 0, 0}, Pose2{1.6, 0.37, kPi}, Pose2{2.2, -0.3, 1}}) {
      const Aos aos = Extract(t, at);
      ExpectPsis(aos, {WrapAngle(kPi + a), 0, a, kPi});
      EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kUnnavigable, OT::kObserved, OT::kObserved, OT::kObserved})) << deg << " deg: " << DumpJson(ToJson(aos));
    }
  }
}

// A stem wider than the corridor it leaves, 30.3 deg off it (rare T seed
// 28824: a 3.11 m stem off a 1.27 m corridor; rare T seed 4736589584 is the
// same at 37 deg). The stem's opening along the main wall (6.2 m) and its
// cross-section from the obtuse corner (3.11 m) share that corner, and
// their other ends lie on the stem's other wall: the triangle between them
// is walled on its third side, one passage cut twice, though they travel
// 120 deg apart (more than similar_gateway_angle from opposite). Kept
// apart, the triangle was a region of its own, and the corridor's two arms
// lay beyond the opening: 2 observed on 2 paths instead of the T's 3
// observed (eq. 6 does not pair the narrow through corridor beside so wide
// a stem, as on the graph's mouths, so each has its unnavigable opposite).
TEST(AosExtract, AWideSkewStemIsCutOnceAcrossIt) {
  const double a = 30.3 * kPi / 180;
  const Psm t = Junction({0, a, kPi}, {0.635, 1.556, 0.635});
  // Points of the triangle from which every mouth corner lies in the field.
  for (const Pose2 at : {Pose2{1.1, 1.2, 0}, Pose2{1.2, 1.0, 2}, Pose2{0.9, 1.4, -1}}) {
    const Aos aos = Extract(t, at);
    ExpectPsis(aos, {WrapAngle(a - kPi), 0, 0, a, kPi, kPi});
    EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kUnnavigable, OT::kObserved, OT::kUnnavigable, OT::kObserved, OT::kObserved, OT::kUnnavigable}))
        << DumpJson(ToJson(aos));
    EXPECT_EQ(aos.paths, 3);
  }
}

TEST(AosExtract, MiddleOfALongCorridorIsOnAPath) {
  const Pose2 at{0.0, 0.3, 0.0};
  const Aos aos = Extract(Corridor(), at);
  ExpectPsis(aos, {0, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kExiting, OT::kExiting}));
  EXPECT_EQ(aos.paths, 1);
  EXPECT_FALSE(aos.AtPlace());
  for (const auto& o : aos.opportunities) {
    ASSERT_TRUE(o.gateway.p2);
    EXPECT_NEAR(std::abs(o.gateway.p1.x() - o.gateway.p2->x()), 0, 1e-9) << "perpendicular to the walls";
    EXPECT_LE((o.gateway.p1 - at.position()).norm(), 4.0 + 1e-9);
    EXPECT_LE((*o.gateway.p2 - at.position()).norm(), 4.0 + 1e-9);
  }
}

TEST(AosExtract, DeadEndIsTheEndOfAPath) {
  const Aos aos = Extract(Corridor(-L, 0.0), {-1.0, 0.0, 0.0});
  ExpectPsis(aos, {0, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kUnnavigable, OT::kExiting}));
  EXPECT_EQ(aos.paths, 1);
  EXPECT_TRUE(aos.AtPlace());
}

TEST(AosExtract, ApproachingAJunctionIsOnAPath) {
  // In the east arm of the plus, outside the junction square.
  const Aos aos = Extract(Plus(), {2.0, 0.2, 0.0});
  ExpectPsis(aos, {0, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kExiting, OT::kObserved}));
  EXPECT_FALSE(aos.AtPlace());
  EXPECT_NEAR(aos.opportunities[1].gateway.p1.x(), h, 1e-12);
}

TEST(AosExtract, ShortCorridorBetweenJunctionMouthsIsOnAPath) {
  // Two plus-like mouths 3 m apart seen from between them: a corridor closed
  // by two observed gateways.
  const Psm psm = PsmFromPolygon({{-2.5, -h}, {2.5, -h}, {2.5, -5}, {4.5, -5}, {4.5, 5}, {2.5, 5}, {2.5, h}, {-2.5, h},
                                  {-2.5, 5}, {-4.5, 5}, {-4.5, -5}, {-2.5, -5}});
  const Aos aos = Extract(psm, {0, 0, 0});
  ExpectPsis(aos, {0, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kObserved, OT::kObserved}));
  EXPECT_FALSE(aos.AtPlace());
}

// Cutting the walls of the plus's east arm away leaves the corners at its
// mouth indefinite: the opportunity they bounded becomes potential.
TEST(AosExtract, CutArmBecomesPotential) {
  const Psm cut = CutAway(Plus(), InEastArm);
  const Aos aos = Extract(cut, {0, 0, 0});
  ExpectPsis(aos, {-kPi / 2, 0, kPi / 2, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kObserved, OT::kPotential, OT::kObserved, OT::kObserved}));
  EXPECT_TRUE(SamePath(aos, 1, 3));
  // Observed region (the junction) on the right of p1 -> p2.
  const Gateway& g = aos.opportunities[1].gateway;
  ASSERT_TRUE(g.p2);
  EXPECT_LT(Cross(*g.p2 - g.p1, Vec2(-1, 0)), 0);
}

// A T whose stem leaves the through corridor 49.6 deg off its west arm (as
// at rare network seed 0, node 0), the west arm cut at its mouth: the tip B
// between the arm and the stem and the corner A above it are indefinite.
// The across gateway from A ends at B (the arm's mouth line, potential,
// westward) and the stem's cross-section from B (beginning) shares B, 49.6
// deg apart, its other end on the stem's other wall: two gaps meeting at
// the tip, as the mouths of an acute fork's branches are (step 5). Merged
// as one way, the shorter cross-section won and the west way was
// unnavigable.
TEST(AosExtract, ACutArmsMouthAndTheNextArmsCrossSectionAtTheTipAreTwoGaps) {
  const Vec2 u = UnitVector(kPi + 49.6 * kPi / 180), n = Perp(u);
  const double w = 0.81;  // the stem's half width
  // The stem's walls meet the corridor's bottom wall y = -1 at the tip B
  // (west) and the obtuse corner C.
  const double sb = (1 - w * n.y()) / -u.y(), sc = (1 + w * n.y()) / -u.y();
  const Vec2 B = sb * u - w * n, C = sc * u + w * n, A(B.x(), 1);
  const Psm t = PsmFromPolygon({{-L, -1}, B, 12 * u - w * n, 12 * u + w * n, C, {L, -1}, {L, 1}, A, {-L, 1}});
  const Psm cut = CutAway(t, [&](const WallSegment& s) {
    return std::max(s.first.p.x(), s.second.p.x()) <= B.x() + 1e-9 && std::min(s.first.p.y(), s.second.p.y()) >= -1 - 1e-9;
  });
  for (const Pose2 at : {Pose2{-0.8, 0, 0}, Pose2{-1.2, 0.3, 1}, Pose2{-0.5, -0.4, 2}}) {
    const Aos aos = Extract(cut, at);
    const Opportunity* west = nullptr;
    for (const Opportunity& o : aos.opportunities)
      if (!west || std::abs(std::remainder(o.gateway.psi - kPi, 2 * kPi)) < std::abs(std::remainder(west->gateway.psi - kPi, 2 * kPi))) west = &o;
    ASSERT_NE(west, nullptr);
    EXPECT_EQ(west->type, OT::kPotential) << DumpJson(ToJson(aos));
    EXPECT_NEAR(std::abs(std::remainder(west->gateway.psi - kPi, 2 * kPi)), 0, 1e-9);
    ASSERT_TRUE(west->gateway.p2);
    EXPECT_NEAR(std::min((west->gateway.p1 - A).norm(), (west->gateway.p1 - B).norm()), 0, 1e-9);  // from A to B
    EXPECT_NEAR(std::min((*west->gateway.p2 - A).norm(), (*west->gateway.p2 - B).norm()), 0, 1e-9);
  }
}

TEST(AosExtract, WallsSeenOnlyAheadGiveABeginning) {
  // Seed figure 5, frame 20: the robot stands behind what it has observed.
  Psm psm = Corridor(2.0, L);
  for (Wall& w : psm.walls)
    for (WallSegment& s : w.segments)
      for (Endpoint* e : {&s.first, &s.second})
        if (std::abs(e->p.x() - 2.0) < 1e-9 || std::abs(e->p.x() - L) < 1e-9) e->type = EndpointType::kIndefinite;
  psm.walls.erase(std::remove_if(psm.walls.begin(), psm.walls.end(),
                                 [](const Wall& w) { return std::abs(w.segments[0].first.p.x() - w.segments[0].second.p.x()) < 1e-9; }),
                  psm.walls.end());
  const Aos aos = Extract(psm, {0, 0, 0});
  ASSERT_GE(aos.opportunities.size(), 1u);
  bool beginning = false;
  for (const auto& o : aos.opportunities)
    if (o.type == OT::kBeginning) {
      beginning = true;
      EXPECT_NEAR(o.gateway.psi, 0, 1e-9);
      EXPECT_NEAR(o.gateway.p1.x(), 2.0, 1e-9);
    }
  EXPECT_TRUE(beginning);
}

TEST(AosExtract, IndefiniteEndsAheadArePotential) {
  Psm psm = Corridor(-L, 3.0);
  psm.walls.erase(std::remove_if(psm.walls.begin(), psm.walls.end(),
                                 [](const Wall& w) { return std::abs(w.segments[0].first.p.x() - w.segments[0].second.p.x()) < 1e-9; }),
                  psm.walls.end());
  for (Wall& w : psm.walls)
    for (WallSegment& s : w.segments)
      for (Endpoint* e : {&s.first, &s.second}) e->type = EndpointType::kIndefinite;
  const Aos aos = Extract(psm, {0, 0, 0});
  ExpectPsis(aos, {0, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kPotential, OT::kExiting}));
  EXPECT_FALSE(aos.AtPlace());
}

TEST(AosExtract, OccludingEndAtAnOpeningWithUnseenFarWallIsPartiallyObserved) {
  // One wall with a side opening, the opposite wall not seen: the gateway
  // across the opening is observed (p2 is the other end of the opening), the
  // one into the opening finds no far wall.
  Psm psm;
  psm.walls.push_back(MakeWall(0, {{{{5, -h}, EndpointType::kIndefinite}, {{1, -h}, EndpointType::kOccluding}},
                                   {{{-1, -h}, EndpointType::kOccluding}, {{-5, -h}, EndpointType::kIndefinite}}}));
  const Aos aos = Extract(psm, {0, 0, 0});
  bool across = false, partial = false;
  for (const auto& o : aos.opportunities) {
    if (o.type == OT::kObserved && std::abs(o.gateway.psi + kPi / 2) < 1e-9) across = true;
    if (o.type == OT::kPartiallyObserved) partial = true;
  }
  EXPECT_TRUE(across);
  EXPECT_TRUE(partial);
}

TEST(AosExtract, NarrowStemIsNotAGateway) {
  // A T whose stem is 0.4 m wide: too narrow for a 0.6 m robot, so only the
  // through corridor remains and the robot is on a path.
  const double n = 0.2;
  const Psm psm = PsmFromPolygon({{n, -h}, {L, -h}, {L, h}, {-L, h}, {-L, -h}, {-n, -h}, {-n, -L}, {n, -L}});
  const Aos aos = Extract(psm, {0, 0, 0});
  ExpectPsis(aos, {0, kPi});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kObserved, OT::kObserved}));
  EXPECT_FALSE(aos.AtPlace());
}

TEST(AosExtract, InvariantUnderRigidMotionAndMirror) {
  const std::vector<std::pair<Psm, std::vector<Pose2>>> cases = {
      {Plus(), {{0.1, 0.2, 0}, {2.5, 0.1, 0}, {-0.3, 3.0, 0}, {0.0, 7.0, 0}}},
      {Tee(), {{0.1, 0.2, 0}, {-4.5, 0.3, 0}, {0.2, -6.0, 0}}},
      {Ell(), {{0.1, 0.2, 0}, {-3.0, -0.5, 0}, {0.5, 9.0, 0}}},
      {Junction({0.3, 2.0, 3.9}), {{0.1, 0.2, 0}, {2.5, 0.5, 0}}}};
  for (const auto& [psm, poses] : cases) {
    for (const Pose2& at : poses) {
      const Aos a = ExtractAos(psm, at);
      const Rigid2 T{3.0, -7.0, 0.7};
      const Aos b = ExtractAos(Transform(psm, T), T * at);
      ASSERT_EQ(a.opportunities.size(), b.opportunities.size());
      ASSERT_EQ(a.paths, b.paths);
      // Same multiset of (type, psi + 0.7).
      for (const auto& oa : a.opportunities) {
        bool found = false;
        for (const auto& ob : b.opportunities)
          if (ob.type == oa.type && std::abs(std::remainder(ob.gateway.psi - oa.gateway.psi - 0.7, 2 * kPi)) < 1e-9) found = true;
        EXPECT_TRUE(found) << ToString(oa.type) << " " << oa.gateway.psi;
      }
      const Aos m = ExtractAos(MirrorY(psm), {at.x, -at.y, -at.theta});
      ASSERT_EQ(a.opportunities.size(), m.opportunities.size());
      for (const auto& oa : a.opportunities) {
        bool found = false;
        for (const auto& om : m.opportunities)
          if (om.type == oa.type && std::abs(std::remainder(om.gateway.psi + oa.gateway.psi, 2 * kPi)) < 1e-9) found = true;
        EXPECT_TRUE(found) << ToString(oa.type) << " " << oa.gateway.psi << " at " << at.x << "," << at.y << "\n"
                           << DumpJson(ToJson(a)) << DumpJson(ToJson(m));
      }
    }
  }
}

TEST(AosExtract, HeadingDoesNotMatter) {
  const Aos a = ExtractAos(Tee(), {0.1, 0.1, 0.0});
  const Aos b = ExtractAos(Tee(), {0.1, 0.1, 2.0});
  EXPECT_EQ(Psis(a), Psis(b));
  EXPECT_EQ(Types(a), Types(b));
}

// The star of an empty Psm (nothing observed yet: a sequence starting close
// to a wall whose foot is below the image) is empty: no opportunity, no path,
// at a place (not on a path). So is the star of a robot whose field holds no
// wall and no unexplained arc crossing an element (every wall far away).
TEST(AosExtract, EmptyModelGivesEmptyStar) {
  for (const Pose2& at : {Pose2{0, 0, 0}, Pose2{12.5, -3, 2}}) {
    const Aos aos = ExtractAos(Psm{}, at);
    EXPECT_TRUE(aos.opportunities.empty());
    EXPECT_EQ(aos.paths, 0);
    EXPECT_TRUE(aos.AtPlace());
    EXPECT_TRUE(ExpectAosInvariants(Psm{}, at, aos));
  }
  // Only a wall far outside the field: nothing anchors or bounds an arc.
  const Psm far = Corridor(30, 40);
  const Aos aos = ExtractAos(far, {0, 0, 0});
  EXPECT_TRUE(aos.opportunities.empty());
  EXPECT_TRUE(aos.AtPlace());
}

TEST(AosExtract, InvalidOptionsAreInputErrors) {
  AosOptions o;
  o.field_radius = -1;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("field_radius"), std::string::npos);
  EXPECT_THROW(ExtractAos(Plus(), {0, 0, 0}, o), InputError);
  EXPECT_TRUE(AosOptions{}.IsValid(&why));
}

}  // namespace
}  // namespace hallway

namespace hallway {
namespace {

// A knowledge Psm from a T-world sequence (t3, frame 299): the robot is in
// the main corridor, 4 m from a seen dead end (end wall 0 with dihedral
// corners, just inside the field's circle), the stem's opening (walls 2, 4)
// behind it outside the field. The end wall's chord split the arc ahead in
// two, which gave two exiting gateways into the 0.2 m pocket before the end
// wall (plus their unnavigable opposites and a third one): 6 opportunities
// on 3 paths with the same psi. Expected: the end of a path, one exiting
// way back towards the junction and one unnavigable into the end wall.
Psm SequenceT3Frame299() {
  using E = Endpoint;
  const auto D = EndpointType::kDihedral, O = EndpointType::kOccluding, I = EndpointType::kIndefinite;
  Psm psm;
  psm.walls.push_back(MakeWall(0, {{E{{8.352165179433163, -3.28508590086482}, D}, E{{7.000573659183891, -5.616263971977928}, D}}}));
  psm.walls.push_back(MakeWall(1, {{E{{7.0005736591838925, -5.61626397197793}, D}, E{{0.23218225781300883, -1.6920247483939197}, O}},
                                   {E{{-2.149280975936268, -0.3112784414487738}, O}, E{{-5.014862268083194, 1.3501542148739512}, I}}}));
  psm.walls.push_back(MakeWall(2, {{E{{0.23218225781300927, -1.6920247483939193}, O}, E{{-1.734040856811637, -3.7466612677516764}, I}}}));
  psm.walls.push_back(MakeWall(4, {{E{{-3.666818287774289, -1.8970535028845792}, I}, E{{-2.1492809759362674, -0.31127844144877326}, O}}}));
  psm.walls.push_back(MakeWall(6, {{E{{-3.6632707478339324, 3.681332285987066}, I}, E{{8.352165179433165, -3.2850859008648214}, D}}}));
  return psm;
}

TEST(AosExtract, SeenDeadEndAtTheFieldsEdgeIsTheEndOfAPath) {
  const Psm psm = SequenceT3Frame299();
  const Pose2 robot{4.23, -2.45, 2.62};
  const Aos aos = ExtractAos(psm, robot);
  ASSERT_EQ(aos.opportunities.size(), 2u);
  EXPECT_EQ(aos.paths, 1);
  EXPECT_TRUE(aos.AtPlace());
  const double along = std::atan2(-5.616263971977928 + 3.28508590086482, 7.000573659183891 - 8.352165179433163);  // wall 0's direction
  const double to_end = WrapAngle(along + kPi / 2);  // perpendicular to the end wall, away from the robot
  // CCW: the unnavigable one into the end wall (psi about -0.53), then the way back (about 2.62).
  EXPECT_EQ(aos.opportunities[0].type, OT::kUnnavigable);
  EXPECT_NEAR(std::remainder(aos.opportunities[0].gateway.psi - to_end, 2 * kPi), 0.0, 1e-6);
  EXPECT_EQ(aos.opportunities[1].type, OT::kExiting);
  EXPECT_NEAR(std::remainder(aos.opportunities[1].gateway.psi - to_end - kPi, 2 * kPi), 0.0, 1e-6);
  EXPECT_EQ(aos.opportunities[0].path, aos.opportunities[1].path);
  EXPECT_TRUE(ExpectAosInvariants(psm, robot, aos));
}

// Cutting the east arm of a skew Y: the corners left are on the other two
// arms' walls, which are neither parallel nor perpendicular to each other,
// so no wall-aligned gateway joins them; the frontier between the two
// indefinite ends is the potential way east.
TEST(AosExtract, FrontierJoinsTheMouthOfACutSkewArm) {
  const Psm y = Junction({-2.2, 0.0, 2.0});
  const Psm cut = CutAway(y, [](const WallSegment& s) { return std::max(s.first.p.x(), s.second.p.x()) > L - 1; });
  const Aos aos = Extract(cut, {0, 0, 0});
  const Opportunity* east = nullptr;
  for (const Opportunity& o : aos.opportunities)
    if (o.type == OT::kPotential) east = &o;
  ASSERT_NE(east, nullptr);
  EXPECT_LT(std::abs(east->gateway.psi), 20 * kPi / 180);
  // p1 and p2 are the two corners the east arm hung on, the junction (the
  // observed side) on the right of p1 -> p2.
  ASSERT_TRUE(east->gateway.p2);
  const Vec2 d = *east->gateway.p2 - east->gateway.p1;
  EXPECT_GT(std::abs(d.y()), 1.0);
  EXPECT_LT(Cross(d, Vec2(-east->gateway.p1)), 0);
}

// The east arm's walls are seen 0.2 m past its corners: the mouth at the
// corners is observed, the frontier where the walls end is potential, and
// the way east is potential, at the frontier.
TEST(AosExtract, PotentialFrontierBeyondAnObservedMouthWins) {
  const double seen = h + 0.2;
  Psm cut = CutAway(Plus(), InEastArm);
  // Put back the first 0.2 m of the two east walls, ending indefinite.
  // (Free space on the right of first -> second.)
  cut.walls.push_back(MakeWall(100, {{Endpoint{{seen, -h}, EndpointType::kIndefinite}, Endpoint{{h, -h}, EndpointType::kOccluding}}}));
  cut.walls.push_back(MakeWall(101, {{Endpoint{{h, h}, EndpointType::kOccluding}, Endpoint{{seen, h}, EndpointType::kIndefinite}}}));
  for (const Vec2& corner : {Vec2(h, -h), Vec2(h, h)}) SetTypeAt(cut, corner, EndpointType::kOccluding);
  ASSERT_FALSE(ValidatePsm(cut).has_value());
  const Aos aos = Extract(cut, {0, 0, 0});
  ExpectPsis(aos, {-kPi / 2, 0, kPi / 2, kPi});
  EXPECT_EQ(aos.opportunities[1].type, OT::kPotential);
  EXPECT_NEAR(aos.opportunities[1].gateway.p1.x(), seen, 1e-9);
}

// A T whose stem leaves the main corridor at 70 degrees: its opening along
// the main wall and its cross-section from the obtuse corner share that
// corner and bound a thin triangle. Standing in it, the robot sees the
// junction's star, not one of a region of its own.
TEST(AosExtract, ThinTriangleOfASkewStemIsPartOfTheJunction) {
  const double a = 70 * kPi / 180;
  const Vec2 u = UnitVector(a), v = Perp(u);
  const auto corner = [&](double o) { return Vec2(o * v + (h - o * v.y()) / u.y() * u); };  // stem wall o v + s u on y = h
  const Vec2 cl = corner(h), cr = corner(-h);
  Psm tee = PsmFromPolygon({{-L, -h}, {L, -h}, {L, h}, cr, -h * v + L * u, h * v + L * u, cl, {-L, h}});
  // The cross-section from cr meets the left stem wall at q.
  const Vec2 q = h * v + (cr - h * v).dot(u) * u;
  const Vec2 in_triangle = (cl + cr + q) / 3;
  ASSERT_GT(in_triangle.y(), h);
  const Aos centre = Extract(tee, {0, 0, 0});
  const Aos inside = Extract(tee, {in_triangle.x(), in_triangle.y(), 0});
  EXPECT_EQ(Types(inside), Types(centre));
  EXPECT_EQ(Types(centre), (std::vector<OT>{OT::kUnnavigable, OT::kObserved, OT::kObserved, OT::kObserved}));
  ASSERT_EQ(inside.opportunities.size(), centre.opportunities.size());
  for (std::size_t i = 0; i < centre.opportunities.size(); ++i) {
    EXPECT_NEAR(inside.opportunities[i].gateway.psi, centre.opportunities[i].gateway.psi, 1e-9) << i;
    EXPECT_LT((inside.opportunities[i].gateway.p1 - centre.opportunities[i].gateway.p1).norm(), 1e-9) << i;
  }
}

// A knowledge Psm from the main job's Y world (Y-5, frame 109): the robot
// in the stem, at the junction, with the corner between the two branches
// unseen. The branch ahead (NW) has an observed mouth; its left wall (5)
// crosses the field's circle, and behind that wall, seen only through the
// unseen corner, lies an unexplained arc. It is not a way out: the star is
// the beginning behind, the observed mouth ahead, and their unnavigable
// opposites, one opportunity per way.
TEST(AosExtract, NoExitBehindAWallSeenThroughAnUnobservedGap) {
  using E = Endpoint;
  const auto O = EndpointType::kOccluding, I = EndpointType::kIndefinite;
  Psm psm;
  psm.walls.push_back(MakeWall(1, {{E{{8.560396061333783, -2.6292187528671755}, I}, E{{0.4692533547534825, -1.420878218265321}, O}}}));
  psm.walls.push_back(MakeWall(2, {{E{{0.4692533547534834, -1.420878218265321}, O}, E{{-6.588750046504787, -9.52867092671296}, I}}}));
  psm.walls.push_back(MakeWall(4, {{E{{-8.529984640503944, -7.838785546095035}, I}, E{{-3.22967139122484, -1.7501173106373493}, I}}}));
  psm.walls.push_back(MakeWall(5, {{E{{-1.5696895744256394, 0.15676594022660506}, O}, E{{-2.6963405706537147, 2.468998281528185}, I}}}));
  psm.walls.push_back(MakeWall(7, {{E{{-0.282761922742073, 3.645030957644878}, I}, E{{0.9006566000674215, 1.2162942939429295}, O}}}));
  const Aos aos = Extract(psm, {-1.05, -1.20, -2.29});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kBeginning, OT::kUnnavigable, OT::kUnnavigable, OT::kObserved}));
  EXPECT_EQ(aos.paths, 2);
}

// The main job's plus-4 frame 97: the robot stands in the junction and sees
// all four mouths, but not the north wall of the east arm. The north-east
// corner's ray across the junction, parallel to the south mouth, reaches the
// west mouth before any wall: it bounds nothing, and the star is the four
// mouths, one opportunity per way.
TEST(AosExtract, NoRayAcrossAJunctionWhoseMouthsAreSeen) {
  using E = Endpoint;
  const auto D = EndpointType::kDihedral, O = EndpointType::kOccluding, I = EndpointType::kIndefinite;
  Psm psm;
  psm.walls.push_back(MakeWall(1, {{E{{1.6624488561957613, 5.56133095415689}, I}, E{{1.305110289385275, 1.1912045354953964}, O}},
                                   {E{{1.0769253602865592, -1.599417803132718}, O}, E{{0.7002738392765695, -6.205734936171845}, D}}}));
  psm.walls.push_back(MakeWall(4, {{E{{3.669754553663487, -2.0437550982524}, I}, E{{1.0769253602865596, -1.5994178031327178}, O}},
                                   {E{{-1.3051102893852748, -1.1912045354953955}, O}, E{{-3.50577206763815, -0.8140735989416426}, I}}}));
  psm.walls.push_back(MakeWall(5, {{E{{0.70027383927657, -6.205734936171845}, D}, E{{-1.699098383703399, -6.009541931836021}, D}}}));
  psm.walls.push_back(MakeWall(6, {{E{{-1.6990983837033986, -6.009541931836023}, D}, E{{-1.3051102893852746, -1.1912045354953962}, O}},
                                   {E{{-1.0769253602865587, 1.599417803132718}, O}, E{{-0.7369233667842061, 5.757523958492718}, I}}}));
  ASSERT_FALSE(ValidatePsm(psm).has_value());
  const Aos aos = Extract(psm, {0.11, 1.32, -1.65});
  EXPECT_EQ(Types(aos), (std::vector<OT>{OT::kObserved, OT::kObserved, OT::kObserved, OT::kObserved}));
}

// Issue 11, the cut arm (AosRareProperty.CuttingAnArmMakesItsOpportunityPotential):
// a junction of the rare worlds (its arms' angles, opposite arms exactly pi
// apart so that their walls are one wall as in the generated world, and half
// widths), its arm
// `arm` cut beyond its mouth (CutArmBeyond: the walls past the farther
// corner, which become indefinite). At the junction's centre the complete
// star's opportunity along that arm is observed, and the cut star's is
// potential, within 20 deg of it (as in the property).
struct CutArmCase {
  const char* where;
  std::vector<double> angles, half_widths;
  int arm;
};

void ExpectCutArmPotential(const Psm& complete, const Vec2& at_p, double psi, double half_width, double mouth) {
  const Pose2 at{at_p.x(), at_p.y(), 0};
  const Aos full = Extract(complete, at);
  const Opportunity* before = testing::NearestByPsi(full, psi);
  ASSERT_NE(before, nullptr);
  ASSERT_EQ(before->type, OT::kObserved);
  const Psm cut = CutArmBeyond(complete, UnitVector(psi), half_width, mouth);
  const Aos aos = Extract(cut, at);
  const Opportunity* after = testing::NearestByPsi(aos, before->gateway.psi);
  ASSERT_NE(after, nullptr);
  EXPECT_EQ(after->type, OT::kPotential) << DumpJson(ToJson(aos));
  EXPECT_LT(std::abs(std::remainder(after->gateway.psi - before->gateway.psi, 2 * kPi)), 20 * kPi / 180);
}
void ExpectCutArmPotential(const CutArmCase& c) {
  SCOPED_TRACE(c.where);
  ExpectCutArmPotential(Junction(c.angles, c.half_widths), JunctionCentre(c.angles, c.half_widths), c.angles[c.arm],
                        c.half_widths[c.arm], JunctionMouth(c.angles, c.half_widths, c.arm));
}
// A T's stem cut (MakeSkewTee: Junction cannot make a T).
void ExpectCutStemPotential(const char* where, double through, double H, double stem, double w) {
  SCOPED_TRACE(where);
  const SkewTee t = MakeSkewTee(through, H, stem, w);
  ExpectCutArmPotential(t.psm, t.centre, stem, w, t.mouth);
}

// Step 6: at a crossing of unequal widths the crossing corridor's wall line
// runs on through the wide corridor from its end of full knowledge D to the
// cut arm's farther corner B, now indefinite, and a cross-section of the
// wide corridor that crosses it cuts through the junction. B is an endpoint
// of the wide corridor's wall (the narrow arm cut: rare network seed 0, node
// 4) or of the crossing wall's own next segment (the wide arm cut: rare plus
// seed 4); before, the opening needed both its ends of full knowledge, the
// wide corridor's cross-section from the nearer corner was kept, observed,
// and the cut arm's frontier beyond it was dropped. And a gateway that ends
// at an opening's end does not cross it, however nearly it runs along it:
// with the wide arm cut at rare network seed 4 (the plus at node 1) or a
// stem 0.25 deg off perpendicular at rare T seed 19, the nearer wall keeps a
// stub of 5 cm or 1 cm, and the frontier from its end to B, 1e-6 m from B
// and 0.25 - 1 deg off the opening, was found to cross it 2e-4 m short of B.
TEST(AosExtract, ACutArmOfASkewCrossingKeepsTheJunctionsBoundary) {
  const std::vector<CutArmCase> cases = {
      {"rare plus seed 4, the wide arm", {-1.652383, -0.598745, -1.652383 + kPi, -0.598745 + kPi}, {2.139658, 0.479161, 2.139658, 0.479161}, 0},
      {"rare plus seed 4, a narrow arm", {-1.652383, -0.598745, -1.652383 + kPi, -0.598745 + kPi}, {2.139658, 0.479161, 2.139658, 0.479161}, 1},
      {"rare network seed 0 node 4, a narrow arm", {-2.292458, -1.425439, -2.292458 + kPi, -1.425439 + kPi}, {0.654957, 2.253857, 0.654957, 2.253857}, 0},
      {"rare network seed 0 node 4, the wide arm", {-2.292458, -1.425439, -2.292458 + kPi, -1.425439 + kPi}, {0.654957, 2.253857, 0.654957, 2.253857}, 1},
      {"rare network seed 4 node 1", {-1.652383, -0.071926, -1.652383 + kPi, -0.071926 + kPi}, {2.469243, 1.351551, 2.469243, 1.351551}, 0},
  };
  for (const CutArmCase& c : cases) ExpectCutArmPotential(c);
  ExpectCutStemPotential("rare T seed 19, the stem", 1.644918, 2.369718, -3.071654, 1.238474);
}

// Step 5: a cut arm's frontier and the mouth of full knowledge beside it
// are one gap or two by where their ends lie, whatever their knowledge.
// - Sharing one end, their other ends on one wall segment: one passage cut
//   twice, at any angle below 90 deg (an acute stem 38.6 deg off the
//   corridor, rare T seed 1490624410909543: the stem's opening along the
//   corridor wall from the obtuse corner to the tip, now indefinite, and the
//   stem's frontier across it from the tip travel 51.4 deg apart, just over
//   similar_gateway_angle, and the opening bounded the region).
// - Sharing no end, one wall between them (WallBetween, or a wall segment
//   that holds an end of each with their other ends on either side of it,
//   OnEitherSideOfAWall): two gaps (a stub's mouth ending on the stub's
//   wall 1.9 cm from that wall's end, now indefinite, where the cut wide
//   arm's frontier begins, rare Y seed 443551874225765017; a stub's mouth
//   ending on the tip's wall 0.15 m from the tip, the cut arm's frontier
//   ending at the tip's stub, rare Y seed 2196632). Merged, the shorter
//   mouth won and the cut arm had no opportunity.
TEST(AosExtract, ACutArmsFrontierAndTheMouthBesideItAreOneGapOrTwoByTheirEnds) {
  const std::vector<CutArmCase> cases = {
      {"rare Y seed 443551874225765017", {-1.698766, -0.983712, 1.841929}, {2.380869, 0.48053, 1.763049}, 0},
      {"rare Y seed 2196632", {-2.140713, -1.324959, 1.442328}, {0.948444, 1.074666, 1.931895}, 1},
      {"rare Y seed 71425234043789445", {-2.851254, -0.162101, 2.653461}, {0.870125, 2.13484, 1.423607}, 2},
      {"rare Y seed 344305", {-2.320267, 0.5426, 1.106497}, {2.00406, 1.69705, 0.781454}, 1},
      {"rare Y seed 11989493", {-0.611329, 0.035108, 2.820571}, {1.064985, 0.929764, 1.981749}, 0},
  };
  for (const CutArmCase& c : cases) ExpectCutArmPotential(c);
  ExpectCutStemPotential("rare T seed 1490624410909543, the stem", 0.63643, 1.57277, 1.309557, 0.892547);
}

// Step 2: the frontier across a cut arm whose two corners lie on walls that
// leave on either side of its line, both facing one side: a wall line that
// bends outwards at the arm (the Y's other two arms 20 deg off straight;
// the farther wall runs on 7.6 deg off the frontier's line, beyond it).
// Before, no frontier was drawn, since the walls were not on one side.
TEST(AosExtract, ACutArmInAWallLineThatBendsAtItHasAFrontier) {
  const std::vector<CutArmCase> cases = {
      {"rare Y seed 214884570", {-2.5634, -0.518565, 0.919596}, {2.135343, 1.534696, 1.394673}, 1},
      {"rare Y seed 215613", {-1.099761, 0.347625, 2.697434}, {1.543684, 1.548741, 2.331988}, 1},
  };
  for (const CutArmCase& c : cases) ExpectCutArmPotential(c);
}

}  // namespace
}  // namespace hallway
