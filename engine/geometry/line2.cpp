#include "engine/geometry/line2.h"

#include <cmath>
#include <algorithm>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace hallway {

Line2 Line2::FromNormal(double normal_angle, double d) {
  double a = WrapAngle(normal_angle);  // (-pi, pi]
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  if (a > kHalfPi) {
    a -= std::numbers::pi;
    d = -d;
  } else if (a <= -kHalfPi) {
    a += std::numbers::pi;
    d = -d;
  }
  return {a, d};
}

Line2 Line2::Through(const Vec2& a, const Vec2& b) {
  const Vec2 n = Perp((b - a).normalized());
  return FromNormal(std::atan2(n.y(), n.x()), n.dot(a));
}

std::optional<Line2> Line2::Fit(const std::vector<Vec2>& points) {
  if (points.size() < 2) return std::nullopt;
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Vec2& p : points) scatter += (p - mean) * (p - mean).transpose();
  if (scatter.trace() <= 1e-18) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Vec2 n = solver.eigenvectors().col(0);  // smallest eigenvalue: the normal
  return FromNormal(std::atan2(n.y(), n.x()), n.dot(mean));
}

std::optional<Vec2> Intersect(const Line2& a, const Line2& b) {
  const Vec2 na = a.normal(), nb = b.normal();
  const double det = Cross(na, nb);
  if (std::abs(det) < 1e-12) return std::nullopt;
  return Vec2{(a.d * nb.y() - b.d * na.y()) / det, (na.x() * b.d - nb.x() * a.d) / det};
}

double DistanceToSegment(const Vec2& p, const Segment2& s) {
  const Vec2 ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return (p - s.a).norm();
  const double t = std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0);
  return (p - (s.a + t * ab)).norm();
}

std::optional<double> RaySegmentHit(const Vec2& p, const Vec2& dir, const Segment2& s) {
  const Vec2 e = s.b - s.a;
  const double denom = Cross(dir, e);
  if (std::abs(denom) <= 1e-12 * dir.norm() * e.norm()) return std::nullopt;  // parallel, relative to the lengths
  const Vec2 w = s.a - p;
  const double t = Cross(w, e) / denom;
  const double u = Cross(w, dir) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

double SegmentDistance(const Segment2& s, const Segment2& r) {
  const Vec2 d = s.b - s.a, e = r.b - r.a;
  const double den = Cross(d, e);
  if (std::abs(den) > 1e-15) {
    const double t = Cross(r.a - s.a, e) / den, u = Cross(r.a - s.a, d) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return 0.0;
  }
  return std::min({DistanceToSegment(s.a, r), DistanceToSegment(s.b, r), DistanceToSegment(r.a, s), DistanceToSegment(r.b, s)});
}

bool CrossProperly(const Segment2& s, const Segment2& r, double tol) {
  const Vec2 d = s.b - s.a, e = r.b - r.a;
  const double den = Cross(d, e);
  const double dl = d.norm(), el = e.norm();
  if (std::abs(den) <= 1e-12 * dl * el) return false;  // parallel: touching at most
  const double t = Cross(r.a - s.a, e) / den;
  const double u = Cross(r.a - s.a, d) / den;
  return t * dl > tol && (1 - t) * dl > tol && u * el > tol && (1 - u) * el > tol;
}

}  // namespace hallway
