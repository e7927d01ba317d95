#pragma once
// Exact triangulation of a polygon with holes by ear clipping, holes bridged
// into the outer ring first (after mapbox's earcut). The triangles use only
// the polygon's own vertices, so they cover exactly the polygon: their areas
// sum to its area and no point is added or moved.

#include <array>
#include <vector>

#include "worlds/world.h"

namespace hallway {

// Triangles as indices into the polygon's vertices numbered outer ring first,
// then each hole in order. Every triangle is counter-clockwise (positive
// area) whatever the rings' orientation; triangles of (nearly) zero area,
// which collinear runs of vertices can produce, are dropped. Degenerate rings (fewer than three
// distinct points) give no triangles.
std::vector<std::array<int, 3>> TriangulatePolygon(const Polygon2& polygon);

// The polygon's vertices in the numbering TriangulatePolygon uses.
std::vector<Vec2> PolygonVertices(const Polygon2& polygon);

}  // namespace hallway
