#pragma once
// Convex polygons on the ground-plane map: the hull of a point set, the
// point-in-polygon test and the clipping of a segment (the scoring region
// of sim/region.h is one; the engine's fields of view are others).
// Polygons are counter-clockwise with no repeated point.

#include <optional>
#include <utility>
#include <vector>

#include "engine/geometry/pose2.h"

namespace hallway {

// Convex hull (Andrew's monotone chain), counter-clockwise, no repeated
// point (points closer than 1e-12 m count as one). Fewer than three distinct
// points come back as they are (sorted by x, then y).
std::vector<Vec2> ConvexHull(std::vector<Vec2> points);

// p inside or on the boundary of a counter-clockwise convex polygon (false
// for fewer than three vertices).
bool InConvexPolygon(const Vec2& p, const std::vector<Vec2>& polygon);

// The parameter range [t0, t1] within [0, 1] of segment a + t (b - a)
// inside a counter-clockwise convex polygon, or nullopt (Cyrus-Beck).
std::optional<std::pair<double, double>> ClipToConvex(const Vec2& a, const Vec2& b, const std::vector<Vec2>& polygon);

}  // namespace hallway
