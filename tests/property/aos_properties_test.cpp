// Properties of the Action Opportunity Star over generated worlds
// (RapidCheck, seeded by RC_PARAMS in CTest). Each case samples a layout
// kind and a seed; a failure logs the world spec as JSON, which replays with
// `hallway gen --spec spec.json --out DIR && hallway aos DIR/psm.json --at X,Y,THETA`
// (docs/aos.md).
#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "engine/aos/extract_aos.h"
#include "engine/core/json_reader.h"
#include "engine/model/model_json.h"
#include "tests/property/aos_expected.h"
#include "tests/property/aos_psm_edit.h"
#include "tests/testing/aos_checks.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway {
namespace {

using aos_testing::CompareStar;
using aos_testing::ExpectedStar;
using aos_testing::Signature;
constexpr double kPi = std::numbers::pi;
// Worlds per RapidCheck case: the CTest run of 100 cases per property
// checks 1000 worlds per property, 6000 in all, in under a second.
constexpr int kWorldsPerCase = 10;

struct Case {
  WorldSpec spec;
  World world;
};

// A world of a random kind from the given ranges (worlds/layout_ranges.h);
// its spec is logged for replay.
Case AnyWorld(const SampleRanges& ranges = kDefaultRanges,
              const std::vector<std::string>& kinds = {"corridor", "L", "T", "plus", "Y", "deadend", "network"}) {
  const std::string layout = *rc::gen::elementOf(kinds);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const bool rare = &ranges == &kRareRanges;
  Case c;
  c.spec = SampleSpec(layout, seed, ranges);
  RC_LOG() << "layout " << layout << (rare ? " (kRareRanges)" : "") << " seed " << seed << "\nspec.json:\n" << DumpJson(ToJson(c.spec));
  c.world = GenerateLayout(c.spec);
  return c;
}

// Runs one check on kWorldsPerCase random worlds (one RapidCheck case).
void ForEachWorld(void (*check)(const Case&), const SampleRanges& ranges = kDefaultRanges) {
  for (int k = 0; k < kWorldsPerCase; ++k) check(AnyWorld(ranges));
}

std::string Replay(const Pose2& at) {
  std::ostringstream s;
  s.precision(17);
  s << "replay: hallway aos psm.json --at " << at.x << "," << at.y << "," << at.theta;
  return s.str();
}

// Every expected star of a world (junction centres, dead ends, corridor middles).
std::vector<ExpectedStar> ExpectedStars(const LayoutGraph& graph, const AosOptions& o) {
  std::vector<ExpectedStar> out;
  for (int i = 0; i < static_cast<int>(graph.nodes.size()); ++i) {
    if (auto s = aos_testing::ExpectedJunctionStar(graph, i, o)) out.push_back(*s);
    if (auto s = aos_testing::ExpectedDeadEndStar(graph, i, o)) out.push_back(*s);
  }
  for (int e = 0; e < static_cast<int>(graph.edges.size()); ++e)
    if (auto s = aos_testing::ExpectedCorridorStar(graph, e, o)) out.push_back(*s);
  return out;
}


void CheckSignatures(const Case& c) {
  const AosOptions o;
  const auto stars = ExpectedStars(c.spec.graph, o);
  RC_CLASSIFY(stars.empty(), "no unambiguous place");
  for (const ExpectedStar& e : stars) {
    const Pose2 at{e.at.x(), e.at.y(), 0.0};
    const Aos aos = ExtractAos(c.world.truth, at, o);
    const std::string why = CompareStar(aos, e);
    if (!why.empty()) RC_FAIL(why + "\n" + Replay(at));
    RC_ASSERT(testing::ExpectAosInvariants(c.world.truth, at, aos, o));
  }
}

// Every layout kind (corridor, L, T, plus, Y, deadend, network).
RC_GTEST_PROP(AosProperty, SignatureMatchesTheGraphInEveryKind, ()) {
  ForEachWorld(CheckSignatures);
}

// Same types, pairing and psi (psi rotated by dtheta, or negated and
// rotated when mirrored) after sorting counter-clockwise.
std::string CompareMoved(const Aos& a, const Aos& b, double dtheta, bool mirrored) {
  struct Item {
    double psi;
    OpportunityType type;
    int path;
  };
  std::vector<Item> moved;
  for (const Opportunity& o : a.opportunities) moved.push_back({WrapAngle((mirrored ? -o.gateway.psi : o.gateway.psi) + dtheta), o.type, o.path});
  std::stable_sort(moved.begin(), moved.end(), [](const Item& x, const Item& y) {
    if (std::abs(x.psi - y.psi) > kAosTieAngle) return x.psi < y.psi;
    return static_cast<int>(x.type) < static_cast<int>(y.type);
  });
  if (moved.size() != b.opportunities.size()) return "count differs: " + Signature(a) + " vs " + Signature(b);
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const Opportunity& o = b.opportunities[i];
    if (std::abs(std::remainder(o.gateway.psi - moved[i].psi, 2 * kPi)) > 1e-6 || o.type != moved[i].type)
      return "opportunity " + std::to_string(i) + " differs: " + Signature(a) + " vs " + Signature(b);
    for (std::size_t j = i + 1; j < moved.size(); ++j)
      if ((moved[i].path == moved[j].path) != (o.path == b.opportunities[j].path)) return "pairing differs: " + Signature(a) + " vs " + Signature(b);
  }
  return "";
}

void CheckRigidMotionAndMirror(const Case& c) {
  const double angle = *rc::gen::inRange(-3141, 3141) * 1e-3;
  const Rigid2 T{*rc::gen::inRange(-50, 50) * 1.0, *rc::gen::inRange(-50, 50) * 1.0, angle};
  const Psm moved = Transform(c.world.truth, T);
  const Psm mirrored = MirrorY(c.world.truth);
  const AosOptions o;
  for (const ExpectedStar& e : ExpectedStars(c.spec.graph, o)) {
    // Off the symmetric point, so that ties cannot hide a difference.
    const Pose2 at{e.at.x() + 0.13, e.at.y() - 0.07, 0.4};
    const Aos a = ExtractAos(c.world.truth, at, o);
    const Aos b = ExtractAos(moved, T * at, o);
    std::string why = CompareMoved(a, b, angle, false);
    if (!why.empty()) RC_FAIL("rigid motion at " + e.what + ": " + why + "\n" + Replay(at));
    const Aos m = ExtractAos(mirrored, {at.x, -at.y, -at.theta}, o);
    why = CompareMoved(a, m, 0.0, true);
    if (!why.empty()) RC_FAIL("mirror at " + e.what + ": " + why + "\n" + Replay(at));
  }
}

RC_GTEST_PROP(AosProperty, RigidMotionRotatesTheStarAndMirrorReversesIt, ()) {
  ForEachWorld(CheckRigidMotionAndMirror);
}

// Seed figure 2: the star is the same everywhere in a junction's region (the
// part of the junction inside all its mouths), and differs just past a mouth.
void CheckRegions(const Case& c) {
  const AosOptions o;
  const LayoutGraph& g = c.spec.graph;
  for (int i = 0; i < static_cast<int>(g.nodes.size()); ++i) {
    const auto expected = aos_testing::ExpectedJunctionStar(g, i, o);
    if (!expected) continue;
    const auto arms = aos_testing::Arms(g, i);
    // A disc inside the region, about the point the star was derived at.
    const double inner = aos_testing::DistanceToBoundary(aos_testing::JunctionPolygon(g, i), expected->at);
    if (inner < 0.2) continue;
    const Vec2 centre = expected->at;
    const Aos at_centre = ExtractAos(c.world.truth, {centre.x(), centre.y(), 0}, o);
    for (int k = 0; k < 3; ++k) {
      const double r = 0.7 * inner * std::sqrt(*rc::gen::inRange(0, 1000) * 1e-3);
      const double phi = *rc::gen::inRange(-3141, 3141) * 1e-3;
      const Vec2 p = centre + r * UnitVector(phi);
      const Pose2 at{p.x(), p.y(), phi};
      // The region as the robot's field of interest sees it: every mouth
      // corner inside the field (with the margin the expected star at the
      // centre uses); farther, the mouth is rightly an exiting opportunity.
      bool all_in_field = true;
      for (const auto& a : arms)
        for (double side : {-1.0, 1.0}) {
          const Vec2 q = g.nodes[i].p + a.mouth * a.u + side * a.h * Perp(a.u);
          all_in_field = all_in_field && (q - p).norm() <= o.field_radius - aos_testing::kFieldMargin;
        }
      if (!all_in_field) continue;
      const Aos aos = ExtractAos(c.world.truth, at, o);
      const std::string why = CompareStar(aos, *expected);
      if (!why.empty()) RC_FAIL("inside the region: " + why + "\nat its centre: " + Signature(at_centre) + "\n" + Replay(at));
      // Not only the signature: the gateways are the same too.
      for (std::size_t j = 0; j < aos.opportunities.size(); ++j) {
        const Gateway& x = aos.opportunities[j].gateway;
        const Gateway& y = at_centre.opportunities[j].gateway;
        if ((x.p1 - y.p1).norm() >= 1e-9 || x.p2.has_value() != y.p2.has_value())
          RC_FAIL("inside the region, gateway " + std::to_string(j) + " differs from the one at the centre (" + Signature(aos) + ")\n" +
                  Replay(at) + "\ncentre: " + Replay({centre.x(), centre.y(), 0}));
      }
    }
    // Just past each mouth, inside the arm: a different star.
    for (const auto& a : arms) {
      const Vec2 p = g.nodes[i].p + (a.mouth + 0.3) * a.u;
      const Pose2 at{p.x(), p.y(), 0};
      const Aos aos = ExtractAos(c.world.truth, at, o);
      RC_ASSERT(testing::ExpectAosInvariants(c.world.truth, at, aos, o));
      if (CompareStar(aos, *expected).empty()) RC_FAIL("past the mouth the star did not change\n" + Replay(at));
    }
  }
}

// Every kind.
RC_GTEST_PROP(AosProperty, SameStarWithinAJunctionRegionAndADifferentOneAcrossItsBoundary, ()) {
  ForEachWorld(CheckRegions);
}

void CheckInvariantsInFreeSpace(const Case& c) {
  const AosOptions o;
  // Points along the corridor centrelines and across them.
  const LayoutGraph& g = c.spec.graph;
  for (int k = 0; k < 6; ++k) {
    const GraphEdge& e = g.edges[*rc::gen::inRange<std::size_t>(0, g.edges.size())];
    const Vec2 a = g.FindNode(e.a)->p, b = g.FindNode(e.b)->p;
    const double t = *rc::gen::inRange(0, 1000) * 1e-3;
    const double lateral = (*rc::gen::inRange(-800, 800) * 1e-3) * e.width / 2;
    const Vec2 p = a + t * (b - a) + lateral * Perp(Vec2((b - a).normalized()));
    if (!c.world.free_space.Contains(p) || c.world.free_space.DistanceToBoundary(p) < 0.05) continue;
    const Pose2 at{p.x(), p.y(), 0};
    const Aos aos = ExtractAos(c.world.truth, at, o);
    if (!testing::ExpectAosInvariants(c.world.truth, at, aos, o)) RC_FAIL(Signature(aos) + "\n" + Replay(at));
  }
}

RC_GTEST_PROP(AosProperty, InvariantsHoldAnywhereInFreeSpace, ()) {
  ForEachWorld(CheckInvariantsInFreeSpace);
}

// Cutting one arm's walls away at a junction (the corners at its mouth
// become indefinite) turns that arm's opportunity into a potential one: the
// opportunity of the cut star nearest (in psi) to the arm's observed one in
// the complete star is potential, within 20 degrees of it (the frontier can
// run across the arm rather than along the junction's wall at a skew mouth).
// The neighbouring arms' mouths may hang on the corners made indefinite, so
// only the cut arm is checked (and the invariants).
void CheckCutArms(const Case& c) {
  const AosOptions o;
  const LayoutGraph& g = c.spec.graph;
  for (int i = 0; i < static_cast<int>(g.nodes.size()); ++i) {
    const auto expected = aos_testing::ExpectedJunctionStar(g, i, o);
    if (!expected) continue;
    const auto arms = aos_testing::Arms(g, i);
    const std::size_t k = *rc::gen::inRange<std::size_t>(0, arms.size());
    const auto& arm = arms[k];
    const Pose2 at{expected->at.x(), expected->at.y(), 0};
    const Aos complete = ExtractAos(c.world.truth, at, o);
    const Opportunity* before = testing::NearestByPsi(complete, std::atan2(arm.u.y(), arm.u.x()));
    RC_LOG() << "arm " << k << " at psi " << std::atan2(arm.u.y(), arm.u.x()) << "; complete star " << Signature(complete) << "\n";
    RC_ASSERT(before != nullptr);
    RC_ASSERT(before->type == OpportunityType::kObserved);
    const Psm cut = aos_testing::CutArm(c.world.truth, g.nodes[i].p, arm.u, arm.h, arm.mouth, arm.mouth + 2 * o.field_radius);
    RC_LOG() << "cut arm " << k << " of node " << g.nodes[i].id << "; the cut psm.json:\n" << DumpJson(ToJson(cut)) << "\n";
    const Aos aos = ExtractAos(cut, at, o);
    const Opportunity* after = testing::NearestByPsi(aos, before->gateway.psi);
    const bool ok = after && after->type == OpportunityType::kPotential &&
                    std::abs(std::remainder(after->gateway.psi - before->gateway.psi, 2 * kPi)) < 20 * kPi / 180;
    if (!ok) RC_FAIL("after cutting the arm at psi " + std::to_string(before->gateway.psi) + ": " + Signature(aos) + "\n" + Replay(at));
    RC_ASSERT(testing::ExpectAosInvariants(cut, at, aos, o));
  }
}

RC_GTEST_PROP(AosProperty, CuttingAnArmMakesItsOpportunityPotential, ()) {
  ForEachWorld(CheckCutArms);
}

// Seed figure 5, frame 20: with only the world ahead of a line across the
// corridor observed, a robot behind the line sees a beginning opportunity.
void CheckBeginnings(const Case& c) {
  const AosOptions o;
  const LayoutGraph& g = c.spec.graph;
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const auto mid = aos_testing::ExpectedCorridorStar(g, e, o);
    if (!mid) continue;
    const Vec2 a = g.FindNode(g.edges[e].a)->p, b = g.FindNode(g.edges[e].b)->p;
    const Vec2 u = (b - a).normalized();
    const double ahead = 0.5 + *rc::gen::inRange(0, 1000) * 2e-3;
    const Psm seen = aos_testing::KeepAhead(c.world.truth, mid->at + ahead * u, u);
    const Pose2 at{mid->at.x(), mid->at.y(), std::atan2(u.y(), u.x())};
    const Aos aos = ExtractAos(seen, at, o);
    bool beginning = false;
    for (const Opportunity& op : aos.opportunities)
      beginning = beginning || (op.type == OpportunityType::kBeginning && std::abs(std::remainder(op.gateway.psi - at.theta, 2 * kPi)) < 1e-6);
    if (!beginning) RC_FAIL("no beginning opportunity ahead: " + Signature(aos) + "\n" + Replay(at));
    RC_ASSERT(testing::ExpectAosInvariants(seen, at, aos, o));
  }
}

RC_GTEST_PROP(AosProperty, RobotBehindTheObservedRegionSeesABeginning, ()) {
  ForEachWorld(CheckBeginnings);
}

// The same properties over the rare ranges (kRareRanges: acute and mixed-width
// junctions, exact right angles at any rotation, jogs, connected turns), all
// run by default (issue 11, docs/aos.md "Known failures"). The cut arm was
// the last one enabled (2026-12-22, helper aos7): at a skew crossing of
// unequal widths the crossing corridor's wall line runs on through the wide
// corridor to the cut arm's farther corner, now indefinite (step 6's
// openings; rare network seed 0 node 4, rare plus seed 4); under incomplete
// knowledge a cut arm's frontier and the mouth beside it are one gap or two
// by where their ends lie (step 5; rare T seed 1490624410909543, rare Y
// seeds 443551874225765017 and 2196632); a frontier in a wall line that
// bends at the cut arm (step 2; rare Y seeds 214884570 and 215613); and
// NearestByPsi (tests/testing/aos_checks.h) takes the navigable one of a tie.
RC_GTEST_PROP(AosRareProperty, InvariantsHoldAnywhereInFreeSpace, ()) {
  ForEachWorld(CheckInvariantsInFreeSpace, kRareRanges);
}
RC_GTEST_PROP(AosRareProperty, SignatureMatchesTheGraphInEveryKind, ()) {
  ForEachWorld(CheckSignatures, kRareRanges);
}
RC_GTEST_PROP(AosRareProperty, RigidMotionRotatesTheStarAndMirrorReversesIt, ()) {
  ForEachWorld(CheckRigidMotionAndMirror, kRareRanges);
}
RC_GTEST_PROP(AosRareProperty, SameStarWithinAJunctionRegionAndADifferentOneAcrossItsBoundary, ()) {
  ForEachWorld(CheckRegions, kRareRanges);
}
RC_GTEST_PROP(AosRareProperty, CuttingAnArmMakesItsOpportunityPotential, ()) {
  ForEachWorld(CheckCutArms, kRareRanges);
}
RC_GTEST_PROP(AosRareProperty, RobotBehindTheObservedRegionSeesABeginning, ()) {
  ForEachWorld(CheckBeginnings, kRareRanges);
}

}  // namespace
}  // namespace hallway
