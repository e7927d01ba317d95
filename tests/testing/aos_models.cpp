#include "tests/testing/aos_models.h"

#include <algorithm>
#include <cmath>

#include "tests/testing/aos_checks.h"

namespace hallway::testing::aos_models {
namespace {
constexpr double h = kHalfWidth;
constexpr double L = kArmLength;
}  // namespace

Psm Plus() {
  return PsmFromPolygon({{h, -h}, {L, -h}, {L, h}, {h, h}, {h, L}, {-h, L}, {-h, h}, {-L, h}, {-L, -h}, {-h, -h}, {-h, -L}, {h, -L}});
}
Psm Tee() { return PsmFromPolygon({{h, -h}, {L, -h}, {L, h}, {-L, h}, {-L, -h}, {-h, -h}, {-h, -L}, {h, -L}}); }
Psm Ell() { return PsmFromPolygon({{h, -h}, {h, L}, {-h, L}, {-h, h}, {-L, h}, {-L, -h}}); }
Psm Corridor(double x0, double x1) { return PsmFromPolygon({{x0, -h}, {x1, -h}, {x1, h}, {x0, h}}); }

Psm Junction(const std::vector<double>& angles) { return Junction(angles, std::vector<double>(angles.size(), h)); }

Psm Junction(const std::vector<double>& angles, const std::vector<double>& half_widths) {
  const int n = static_cast<int>(angles.size());
  auto corner = [&](int i) {  // left wall of branch i meets right wall of branch i+1
    const int j = (i + 1) % n;
    const Vec2 ui = UnitVector(angles[i]), uj = UnitVector(angles[j]);
    const Vec2 pi = half_widths[i] * Perp(ui), pj = -half_widths[j] * Perp(uj);
    const double t = Cross(pj - pi, uj) / Cross(ui, uj);
    return Vec2(pi + t * ui);
  };
  std::vector<Vec2> poly;
  for (int i = 0; i < n; ++i) {
    const Vec2 u = UnitVector(angles[i]);
    poly.push_back(corner((i + n - 1) % n));
    poly.push_back(L * u - half_widths[i] * Perp(u));
    poly.push_back(L * u + half_widths[i] * Perp(u));
  }
  return PsmFromPolygon(poly);
}

void SetTypeAt(Psm& psm, const Vec2& p, EndpointType t) {
  for (Wall& w : psm.walls)
    for (WallSegment& s : w.segments)
      for (Endpoint* e : {&s.first, &s.second})
        if ((e->p - p).norm() < 1e-9) e->type = t;
}

AosGateway MakeGateway(const Vec2& p1, const Vec2& p2, const Vec2& robot) {
  AosGateway c;
  c.p1 = p1;
  c.p2 = p2;
  c.has_p2 = true;
  c.length = (p2 - p1).norm();
  c.g = (p2 - p1) / c.length;
  c.anchor = p1;
  c.psi_v = TravelDirection(c, robot, 0.6);
  return c;
}

AosGateway MakeRay(const Vec2& p1, const Vec2& g, const Vec2& robot) {
  AosGateway c;
  c.p1 = p1;
  c.g = g;
  c.anchor = p1;
  c.type = OpportunityType::kPartiallyObserved;
  c.psi_v = TravelDirection(c, robot, 0.6);
  return c;
}

bool InEastArm(const WallSegment& s) {
  return std::min(s.first.p.x(), s.second.p.x()) > h - 1e-9 && std::max(std::abs(s.first.p.y()), std::abs(s.second.p.y())) < h + 1e-9;
}

}  // namespace hallway::testing::aos_models
