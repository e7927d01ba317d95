#pragma once
// A line on the ground-plane map in the seed's (alpha, d) form (eq. 2):
// the points p with n . p = d, n = (cos alpha, sin alpha), alpha in
// (-pi/2, pi/2]. d is the signed distance from the map origin.
// Every (angle, offset) pair names the same line as (angle + pi, -offset);
// Line2::FromNormal folds any normal into the canonical range.

#include <optional>
#include <vector>

#include "engine/geometry/pose2.h"

namespace hallway {

struct Line2 {
  double alpha = 0.0;  // (-pi/2, pi/2]
  double d = 0.0;

  Vec2 normal() const { return UnitVector(alpha); }
  // The canonical direction along the line: normal turned by +90 degrees.
  Vec2 direction() const { return Perp(normal()); }
  // Signed distance of p from the line (positive on the normal's side).
  double SignedDistance(const Vec2& p) const { return normal().dot(p) - d; }
  // Coordinate of p's projection along direction() (0 at the foot of the origin).
  double Coordinate(const Vec2& p) const { return direction().dot(p); }
  Vec2 PointAt(double s) const { return d * normal() + s * direction(); }

  // The line with normal at angle `normal_angle` (any value) and offset d
  // along that normal, folded into alpha in (-pi/2, pi/2].
  static Line2 FromNormal(double normal_angle, double d);
  // The line through a and b (a != b).
  static Line2 Through(const Vec2& a, const Vec2& b);
  // Total-least-squares fit to points (at least two, not all equal).
  static std::optional<Line2> Fit(const std::vector<Vec2>& points);
};

// Where two lines meet; nullopt when (nearly) parallel.
std::optional<Vec2> Intersect(const Line2& a, const Line2& b);

// A directed segment on the map.
struct Segment2 {
  Vec2 a;
  Vec2 b;
  double length() const { return (b - a).norm(); }
  Vec2 midpoint() const { return 0.5 * (a + b); }
};

// Distance from p to the closed segment s.
double DistanceToSegment(const Vec2& p, const Segment2& s);

// Ray p + t * dir (t >= 0, dir need not be unit) against segment s: the ray
// parameter t of the hit, or nullopt. A ray parallel to s (|dir x e| at most
// 1e-12 |dir| |e|) never hits it, so a ray along a wall's line does not meet
// the wall at a point chosen by rounding. The one ray/segment test: the
// PsmRayCaster, the AOS's rays and the checkers use it.
std::optional<double> RaySegmentHit(const Vec2& p, const Vec2& dir, const Segment2& s);

// Distance between the closed segments s and r (0 when they cross or touch).
double SegmentDistance(const Segment2& s, const Segment2& r);

// True when the open segments s and r cross at a point interior to both,
// farther than tol (metres) from each of their four ends: touching, ending
// on the other and (relative to their lengths) parallel segments do not
// cross. The AOS rule "a gateway crosses no wall" and its checker use this.
bool CrossProperly(const Segment2& s, const Segment2& r, double tol);

}  // namespace hallway
