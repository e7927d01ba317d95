#pragma once
// Private to hallway::worlds: the Boost.Geometry types the floor plan is
// computed with, and conversions from hallway's Vec2 rings.

#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include "engine/geometry/pose2.h"

namespace hallway::detail {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
// Counter-clockwise outer rings, clockwise holes, closed (first == last).
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BMultiPolygon = bg::model::multi_polygon<BPolygon>;

// A polygon from a counter-clockwise ring of at least three points.
inline BPolygon ToBoost(const std::vector<Vec2>& ring) {
  BPolygon poly;
  for (const Vec2& p : ring) bg::append(poly.outer(), BPoint(p.x(), p.y()));
  bg::append(poly.outer(), BPoint(ring.front().x(), ring.front().y()));
  bg::correct(poly);
  return poly;
}

}  // namespace hallway::detail
