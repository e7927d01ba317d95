#include "tests/testing/aos_checks.h"

#include <gtest/gtest.h>

#include "tests/testing/invariants.h"

#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

namespace hallway::testing {

bool ExpectAosInvariants(const Psm& psm, const Pose2& robot, const Aos& aos, const AosOptions& options) {
  const std::vector<Violation> violations = AosInvariantViolations(psm, robot, aos, options);
  for (const Violation& v : violations) ADD_FAILURE() << v.detail;
  return violations.empty();
}

Psm PsmFromPolygon(const std::vector<Vec2>& outer_ccw, int first_id) {
  struct Group {
    Line2 line;
    Vec2 n;
    std::vector<WallSegment> segments;
  };
  std::vector<Group> groups;
  const std::size_t n = outer_ccw.size();
  // As in generated truth: a convex corner of the free space is dihedral, a
  // reflex one (a right turn of the counter-clockwise boundary: the edge of
  // a side opening, the inside of an L) occluding.
  const auto corner = [&](std::size_t i) {
    const Vec2 in = outer_ccw[i] - outer_ccw[(i + n - 1) % n], out = outer_ccw[(i + 1) % n] - outer_ccw[i];
    return in.x() * out.y() - in.y() * out.x() < 0.0 ? EndpointType::kOccluding : EndpointType::kDihedral;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = outer_ccw[i], b = outer_ccw[(i + 1) % n];
    // CCW: free space on the left of a -> b, so the segment runs b -> a.
    WallSegment s{{b, corner((i + 1) % n)}, {a, corner(i)}};
    const Line2 line = Line2::Through(a, b);
    const Vec2 fn = s.free_normal();
    Group* g = nullptr;
    for (Group& c : groups)
      if (std::abs(c.line.SignedDistance(a)) < 1e-9 && std::abs(c.line.SignedDistance(b)) < 1e-9 && c.n.dot(fn) > 0.5) g = &c;
    if (!g) {
      groups.push_back({line, fn, {}});
      g = &groups.back();
    }
    g->segments.push_back(s);
  }
  Psm psm;
  int id = first_id;
  for (Group& g : groups) psm.walls.push_back(MakeWall(id++, g.segments));
  return psm;
}

Vec2 PolygonCentroid(const std::vector<Vec2>& polygon) {
  double area = 0;
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const double w = Cross(a, b);
    area += w;
    c += w * (a + b);
  }
  return std::abs(area) > 1e-12 ? Vec2(c / (3 * area)) : polygon.front();
}

const Opportunity* NearestByPsi(const Aos& aos, double psi) {
  const Opportunity* best = nullptr;
  double best_d = 0;
  for (const Opportunity& op : aos.opportunities) {
    const double d = std::abs(std::remainder(op.gateway.psi - psi, 2 * std::numbers::pi));
    const bool tie = best && std::abs(d - best_d) <= kAosTieAngle;
    if (!best || (!tie && d < best_d) || (tie && !IsNavigable(best->type) && IsNavigable(op.type))) {
      best = &op;
      best_d = d;
    }
  }
  return best;
}

}  // namespace hallway::testing
