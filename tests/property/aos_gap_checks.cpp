#include "tests/property/aos_gap_checks.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "engine/geometry/line2.h"
#include "tests/testing/free_space_reach.h"
#include "tests/testing/invariants.h"

namespace hallway::aos_testing {
namespace {

constexpr double kSameAngle = std::numbers::pi / 180.0;
constexpr double kSameGap = 0.5;
constexpr double kReachRadius = 12.0;     // m: the corners a trajectory may bend at (field 4 m + longest gateway 8 m)

bool Navigable(const Opportunity& o) { return o.type != OpportunityType::kUnnavigable; }

double GapDistance(const Gateway& a, const Gateway& b) {
  const Vec2 a2 = a.p2.value_or(a.p1), b2 = b.p2.value_or(b.p1);
  return std::min({DistanceToSegment(a.p1, {b.p1, b2}), DistanceToSegment(a2, {b.p1, b2}), DistanceToSegment(b.p1, {a.p1, a2}),
                   DistanceToSegment(b2, {a.p1, a2})});
}

std::string Describe(const char* what, const Opportunity& o) {
  std::ostringstream s;
  s.precision(6);
  s << what << ": " << ToString(o.type) << " psi " << o.gateway.psi << " p1 " << o.gateway.p1.transpose();
  if (o.gateway.p2) s << " p2 " << o.gateway.p2->transpose();
  return s.str();
}

}  // namespace

void GapViolations::Add(const GapViolations& o) {
  wall_crossings += o.wall_crossings;
  unreached += o.unreached;
  duplicates += o.duplicates;
  same_direction += o.same_direction;
  if (first.empty()) first = o.first;
  if (first_same.empty()) first_same = o.first_same;
}

GapViolations CheckGaps(const Psm& knowledge, const Pose2& robot, const Aos& aos) {
  GapViolations v;
  const Vec2 r = robot.position();
  const auto& ops = aos.opportunities;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Opportunity& o = ops[i];
    if (!Navigable(o)) continue;
    const Gateway& g = o.gateway;
    if (g.p2 && testing::CrossesAWall(knowledge, g.p1, *g.p2)) {
      ++v.wall_crossings;
      if (v.first.empty()) v.first = Describe("crosses an observed wall", o);
    }
    // An undetermined gateway stands for both sides of its anchor.
    const Vec2 along = 0.3 * UnitVector(g.psi + std::numbers::pi / 2);
    const bool reached = g.p2 ? testing::ReachedThroughFreeSpace(knowledge, r, testing::GatewayPoint(knowledge, r, g), kReachRadius)
                              : testing::ReachedThroughFreeSpace(knowledge, r, g.p1 + along, kReachRadius) ||
                                    testing::ReachedThroughFreeSpace(knowledge, r, g.p1 - along, kReachRadius);
    if (!reached) {
      ++v.unreached;
      if (v.first.empty()) v.first = Describe("not reached through free space (behind an observed wall)", o);
    }
    for (std::size_t j = i + 1; j < ops.size(); ++j) {
      const Opportunity& p = ops[j];
      if (!Navigable(p) || p.path == o.path) continue;
      if (std::abs(WrapAngle(p.gateway.psi - g.psi)) >= kSameAngle) continue;
      if (testing::WaysSeparatedByAWall(knowledge, r, g, p.gateway)) continue;
      ++v.same_direction;
      if (v.first_same.empty()) v.first_same = Describe("same direction", o) + " / " + Describe("and", p);
      if (GapDistance(g, p.gateway) <= kSameGap) {
        ++v.duplicates;
        if (v.first.empty()) v.first = Describe("duplicate", o) + " / " + Describe("and", p);
      }
    }
  }
  return v;
}

}  // namespace hallway::aos_testing
