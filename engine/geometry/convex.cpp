#include "engine/geometry/convex.h"

#include <algorithm>
#include <cmath>

namespace hallway {

std::vector<Vec2> ConvexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-12; }), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool InConvexPolygon(const Vec2& p, const std::vector<Vec2>& poly) {
  if (poly.size() < 3) return false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    if (Cross(b - a, p - a) < -1e-12) return false;
  }
  return true;
}

std::optional<std::pair<double, double>> ClipToConvex(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly) {
  if (poly.size() < 3) return std::nullopt;
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    // Inside: Cross(q - p, x - p) >= 0, linear in t.
    const double f0 = Cross(q - p, a - p);
    const double df = Cross(q - p, d);
    if (std::abs(df) < 1e-15) {
      if (f0 < 0) return std::nullopt;
      continue;
    }
    const double t = -f0 / df;
    if (df > 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return std::nullopt;
  }
  return std::make_pair(t0, t1);
}

}  // namespace hallway
