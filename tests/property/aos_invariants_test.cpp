// The star's invariants (tests/testing/invariants.h) on the cases that
// showed where a rule was wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/aos/extract_aos.h"
#include "tests/property/aos_psm_edit.h"
#include "tests/testing/invariants.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

bool Has(const std::vector<testing::Violation>& violations, const std::string& rule) {
  for (const testing::Violation& v : violations)
    if (v.rule == rule) return true;
  return false;
}

// Rare network seed 31165384 (AosRareProperty.RobotBehindTheObservedRegionSeesABeginning,
// RC seed 2 at 2000 cases): a 0.56 m block separates a corridor from the
// room beside it, and the edge of what is seen cuts both across. A robot
// behind that edge sees two beginnings on one line, 0.56 m apart: two ways
// with the block between them, not one found twice.
TEST(AosInvariants, TwoBeginningsOnEitherSideOfAThinBlockAreNotFoundTwice) {
  const World world = GenerateLayout(SampleSpec("network", 31165384, kRareRanges));
  const Pose2 at{3.766618, -8.061117, -0.556125};
  const Vec2 u{std::cos(at.theta), std::sin(at.theta)};
  const Psm seen = aos_testing::KeepAhead(world.truth, at.position() + 0.825 * u, u);
  const Aos aos = ExtractAos(seen, at);
  int beginnings = 0;
  for (const Opportunity& o : aos.opportunities)
    beginnings += o.type == OpportunityType::kBeginning && std::abs(std::remainder(o.gateway.psi - at.theta, 2 * 3.141592653589793)) < 1e-6;
  ASSERT_EQ(beginnings, 2);
  const auto violations = testing::AosInvariantViolations(seen, at, aos);
  for (const testing::Violation& v : violations) ADD_FAILURE() << v.rule << ": " << v.detail;
}

// Two observed gateways on one line 0.2 m apart with nothing between the
// ways beyond them are one way found twice.
TEST(AosInvariants, TwoGatewaysSideBySideWithNoWallBetweenAreFoundTwice) {
  Aos aos;
  for (const double y : {-0.9, 0.0}) {
    Opportunity o;
    o.type = OpportunityType::kObserved;
    o.gateway.p1 = {2, y};
    o.gateway.p2 = Vec2{2, y + 0.7};
    o.gateway.psi = 0;
    o.path = static_cast<int>(aos.opportunities.size());
    aos.opportunities.push_back(o);
  }
  aos.paths = 2;
  EXPECT_TRUE(Has(testing::AosInvariantViolations(Psm{}, {0, 0, 0}, aos), "found-twice"));
  // A wall between the ways beyond them: two openings side by side.
  Psm wall;
  wall.walls.push_back(MakeWall(0, {WallSegment{{{2.2, -0.15}, EndpointType::kIndefinite}, {{6, -0.15}, EndpointType::kDihedral}}}));
  EXPECT_FALSE(Has(testing::AosInvariantViolations(wall, {0, 0, 0}, aos), "found-twice"));
}

}  // namespace
}  // namespace hallway
