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

Vec2 JunctionCorner(const std::vector<double>& angles, const std::vector<double>& half_widths, int i) {
  const int n = static_cast<int>(angles.size());
  i = (i % n + n) % n;
  const int j = (i + 1) % n;
  const Vec2 ui = UnitVector(angles[i]), uj = UnitVector(angles[j]);
  const Vec2 pi = half_widths[i] * Perp(ui), pj = -half_widths[j] * Perp(uj);
  const double t = Cross(pj - pi, uj) / Cross(ui, uj);
  return pi + t * ui;
}

double JunctionMouth(const std::vector<double>& angles, const std::vector<double>& half_widths, int i) {
  const Vec2 u = UnitVector(angles[i]);
  return std::max(u.dot(JunctionCorner(angles, half_widths, i - 1)), u.dot(JunctionCorner(angles, half_widths, i)));
}

Vec2 JunctionCentre(const std::vector<double>& angles, const std::vector<double>& half_widths) {
  std::vector<Vec2> poly;
  for (int i = 0; i < static_cast<int>(angles.size()); ++i) {
    const Vec2 u = UnitVector(angles[i]);
    const double s = JunctionMouth(angles, half_widths, i);
    poly.push_back(s * u - half_widths[i] * Perp(u));
    poly.push_back(s * u + half_widths[i] * Perp(u));
    poly.push_back(JunctionCorner(angles, half_widths, i));
  }
  return PolygonCentroid(poly);
}

Psm CutArmBeyond(const Psm& psm, const Vec2& u, double h, double s0) {
  constexpr double kSlack = 1e-6;
  const Vec2 v = Perp(u);
  std::vector<Vec2> removed_ends;
  Psm out;
  for (const Wall& w : psm.walls) {
    std::vector<WallSegment> keep;
    for (const WallSegment& s : w.segments) {
      // The parameter interval [t0, t1] of the segment inside the half strip.
      double t0 = 0, t1 = 1;
      const auto clip = [&](const Vec2& n, double lo, double hi) {
        const double fa = n.dot(s.first.p), df = n.dot(s.second.p) - fa;
        if (std::abs(df) < 1e-15) {
          if (fa < lo || fa > hi) t1 = -1;
          return;
        }
        const double ta = (lo - fa) / df, tb = (hi - fa) / df;
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
      };
      clip(u, s0 - kSlack, 1e18);
      clip(v, -h - kSlack, h + kSlack);
      if (t1 <= t0) {
        keep.push_back(s);
        continue;
      }
      const Vec2 a = s.first.p, b = s.second.p;
      const double len = s.length();
      const bool keep_first = t0 * len > 1e-3, keep_second = (1 - t1) * len > 1e-3;
      removed_ends.push_back(keep_first ? Vec2(a + t0 * (b - a)) : a);
      removed_ends.push_back(keep_second ? Vec2(a + t1 * (b - a)) : b);
      if (keep_first) keep.push_back({s.first, {a + t0 * (b - a), EndpointType::kIndefinite}});
      if (keep_second) keep.push_back({{a + t1 * (b - a), EndpointType::kIndefinite}, s.second});
    }
    if (!keep.empty()) out.walls.push_back(MakeWall(w.id, keep));
  }
  for (const Vec2& q : removed_ends)
    for (Wall& w : out.walls)
      for (WallSegment& s : w.segments)
        for (Endpoint* e : {&s.first, &s.second})
          if ((e->p - q).norm() < kSlack) e->type = EndpointType::kIndefinite;
  return out;
}

Psm Junction(const std::vector<double>& angles, const std::vector<double>& half_widths) {
  const int n = static_cast<int>(angles.size());
  auto corner = [&](int i) { return JunctionCorner(angles, half_widths, i); };
  std::vector<Vec2> poly;
  for (int i = 0; i < n; ++i) {
    const Vec2 u = UnitVector(angles[i]);
    poly.push_back(corner((i + n - 1) % n));
    poly.push_back(L * u - half_widths[i] * Perp(u));
    poly.push_back(L * u + half_widths[i] * Perp(u));
  }
  return PsmFromPolygon(poly);
}

SkewTee MakeSkewTee(double through, double H, double stem, double w) {
  const Vec2 v = UnitVector(stem);
  Vec2 u = UnitVector(through);
  if (Cross(u, v) < 0) u = -u;  // the stem on the left, through the wall at +H n
  const Vec2 n = Perp(u), pv = Perp(v);
  const auto on_wall = [&](const Vec2& p0) { return Vec2(p0 + (H - n.dot(p0)) / n.dot(v) * v); };
  const Vec2 c1 = on_wall(-w * pv), c2 = on_wall(w * pv);  // c1 on the +u side of the stem
  SkewTee t;
  t.psm = PsmFromPolygon({-L * u - H * n, L * u - H * n, L * u + H * n, c1, c1 + L * v, c2 + L * v, c2, -L * u + H * n});
  t.mouth = std::max(v.dot(c1), v.dot(c2));
  const auto foot = [&](const Vec2& c) { return Vec2(c - 2 * H * n); };
  t.centre = 0.25 * (c1 + c2 + foot(c1) + foot(c2));
  return t;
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
