#pragma once
// The free space of a layout: the union (Boost.Geometry) of its corridor
// rectangles and junction polygons, cleaned (collinear vertices merged,
// slivers dropped) and put in a canonical order so that everything derived
// from it (wall ids) is invariant under rigid motions of the spec.

#include <string>
#include <vector>

#include "worlds/layout_geometry.h"
#include "worlds/world.h"

namespace hallway {

struct FloorPlanOptions {
  // A vertex closer than this to the line through its neighbours is dropped
  // (metres).
  double collinear_tolerance = 1e-7;
  // Vertices closer than this are one vertex (metres).
  double duplicate_tolerance = 1e-9;
  // Rings (regions or holes) with less area than this are dropped (m^2).
  double min_ring_area = 1e-4;
  bool IsValid(std::string* why) const;
  bool operator==(const FloorPlanOptions&) const = default;
};

// Union of the pieces. Rings are rotated to start at their canonical vertex
// (the lexicographically smallest in the frame of the first edge of the
// graph), holes and regions sorted by it.
FloorPlan BuildFloorPlan(const WorldSpec& spec, const LayoutGeometry& geometry, const FloorPlanOptions& options = {});

// Union of arbitrary counter-clockwise polygons, cleaned as above but in the
// map frame; for tests and hand-written floor plans.
FloorPlan UnionOfPolygons(const std::vector<std::vector<Vec2>>& polygons, const FloorPlanOptions& options = {});

// Signed area of a ring (positive when counter-clockwise).
double SignedArea(const std::vector<Vec2>& ring);
// Area of the free space (outer areas minus holes).
double Area(const FloorPlan& plan);
// Total number of ring vertices.
std::size_t VertexCount(const FloorPlan& plan);

}  // namespace hallway
