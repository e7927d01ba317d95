#include "tests/property/aos_psm_edit.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace hallway::aos_testing {
namespace {

constexpr double kEps = 1e-6;

// Removes the part of every segment whose parameter lies in `inside(s)`
// (an interval [t0, t1] of the segment in 0..1, or none).
using Clip = std::function<std::optional<std::pair<double, double>>(const WallSegment&)>;

Psm Remove(const Psm& psm, const Clip& clip) {
  std::vector<Vec2> removed_ends;
  Psm out;
  for (const Wall& w : psm.walls) {
    Wall nw{w.id, w.line, {}};
    for (const WallSegment& s : w.segments) {
      const auto cut = clip(s);
      if (!cut || cut->second - cut->first <= 0) {
        nw.segments.push_back(s);
        continue;
      }
      const Vec2 a = s.first.p, b = s.second.p;
      const double len = s.length();
      // A leftover shorter than a millimetre goes too; the end it hung on is
      // then the one exposed.
      const bool keep_first = cut->first * len > 1e-3, keep_second = (1 - cut->second) * len > 1e-3;
      removed_ends.push_back(keep_first ? Vec2(a + cut->first * (b - a)) : a);
      removed_ends.push_back(keep_second ? Vec2(a + cut->second * (b - a)) : b);
      if (keep_first) nw.segments.push_back({s.first, {a + cut->first * (b - a), EndpointType::kIndefinite}});
      if (keep_second) nw.segments.push_back({{a + cut->second * (b - a), EndpointType::kIndefinite}, s.second});
    }
    if (!nw.segments.empty()) out.walls.push_back(nw);
  }
  for (Wall& w : out.walls)
    for (WallSegment& s : w.segments)
      for (Endpoint* e : {&s.first, &s.second})
        for (const Vec2& r : removed_ends)
          if ((e->p - r).norm() < kEps) e->type = EndpointType::kIndefinite;
  return out;
}

// The interval of a + t (b - a), t in [0, 1], with lo <= n . x - c <= hi.
void ClipSlab(const Vec2& a, const Vec2& b, const Vec2& n, double lo, double hi, double& t0, double& t1) {
  const double fa = n.dot(a), fb = n.dot(b), df = fb - fa;
  if (std::abs(df) < 1e-15) {
    if (fa < lo || fa > hi) t1 = -1;
    return;
  }
  double ta = (lo - fa) / df, tb = (hi - fa) / df;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
}

}  // namespace

Psm CutArm(const Psm& psm, const Vec2& node, const Vec2& u, double h, double s0, double s1) {
  const Vec2 v = Perp(u);
  return Remove(psm, [&](const WallSegment& s) -> std::optional<std::pair<double, double>> {
    double t0 = 0, t1 = 1;
    ClipSlab(s.first.p, s.second.p, u, u.dot(node) + s0 - kEps, u.dot(node) + s1, t0, t1);
    ClipSlab(s.first.p, s.second.p, v, v.dot(node) - h - kEps, v.dot(node) + h + kEps, t0, t1);
    if (t1 <= t0) return std::nullopt;
    return std::pair{t0, t1};
  });
}

Psm KeepAhead(const Psm& psm, const Vec2& p, const Vec2& u) {
  return Remove(psm, [&](const WallSegment& s) -> std::optional<std::pair<double, double>> {
    double t0 = 0, t1 = 1;
    ClipSlab(s.first.p, s.second.p, u, -1e18, u.dot(p), t0, t1);
    if (t1 <= t0) return std::nullopt;
    return std::pair{t0, t1};
  });
}

}  // namespace hallway::aos_testing
