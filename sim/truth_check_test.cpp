// sim/truth_check: SameAos is the identity of stars up to rotation of the
// list and path naming, within a tolerance; AosContradiction says why not.
#include <gtest/gtest.h>

#include "sim/truth_check.h"

namespace hallway {
namespace {

Opportunity Op(int path, PathDirection d, OpportunityType type, double psi, Vec2 p1, std::optional<Vec2> p2) {
  Opportunity o;
  o.path = path;
  o.direction = d;
  o.type = type;
  o.gateway = {p1, p2, psi};
  return o;
}

Aos Star() {
  Aos a;
  a.paths = 2;
  a.opportunities = {Op(0, PathDirection::kPlus, OpportunityType::kObserved, -2.0, {1, 0}, Vec2(1, 1)),
                     Op(1, PathDirection::kPlus, OpportunityType::kPotential, 0.5, {0, 2}, std::nullopt),
                     Op(0, PathDirection::kMinus, OpportunityType::kObserved, 1.1, {-1, 0}, Vec2(-1, -1)),
                     Op(1, PathDirection::kMinus, OpportunityType::kUnnavigable, 3.0, {0, -2}, std::nullopt)};
  return a;
}

TEST(SimTruthCheck, SameAosUpToRotationAndPathNames) {
  const Aos a = Star();
  EXPECT_TRUE(SameAos(a, a));
  Aos b = a;
  std::rotate(b.opportunities.begin(), b.opportunities.begin() + 1, b.opportunities.end());
  EXPECT_TRUE(SameAos(a, b));
  for (Opportunity& o : b.opportunities) o.path = 1 - o.path, o.direction = Opposite(o.direction);
  EXPECT_TRUE(SameAos(a, b));
  b = a;
  b.opportunities[1].gateway.p1.x() += 1e-9;  // pose.txt's rounding
  EXPECT_TRUE(SameAos(a, b));
}

TEST(SimTruthCheck, AnyDifferenceIsAnotherStar) {
  const Aos a = Star();
  const auto differs = [&](auto change) {
    Aos b = a;
    change(b);
    return !SameAos(a, b);
  };
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[0].type = OpportunityType::kPartiallyObserved; }));
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[1].gateway.psi += 1e-3; }));
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[2].gateway.p1.y() += 1e-3; }));
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[2].gateway.p2.reset(); }));
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[1].gateway.p2 = Vec2(0, 3); }));
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[3].path = 0; }));           // three on one path
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities[2].direction = PathDirection::kPlus; }));  // both + on path 0
  EXPECT_TRUE(differs([](Aos& b) { b.opportunities.pop_back(); }));
  EXPECT_TRUE(differs([](Aos& b) { b.paths = 3; }));
}

TEST(SimTruthCheck, AContradictionSaysWhere) {
  // An empty PSM gives an empty star... unless the robot is in no field at all: compare with what ExtractAos says.
  FrameTruth t;
  t.aos = ExtractAos(t.psm, {0, 0, 0});
  EXPECT_EQ(AosContradiction(t, {0, 0, 0}, {}), std::nullopt);
  t.aos = Star();
  const std::optional<std::string> why = AosContradiction(t, {0, 0, 0}, {});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("opportunities there, the file's aos 4"), std::string::npos) << *why;
}

}  // namespace
}  // namespace hallway
