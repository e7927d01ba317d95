#pragma once
// Hand-built worlds for the mesh, materials and assimp tests: a free space
// and a Psm with one wall per boundary edge (free space on the right of each
// segment), independent of the layout generator. Header-only: test code, not
// part of the library.

#include <vector>

#include "engine/model/psm.h"
#include "worlds/world.h"

namespace hallway::testing {
namespace detail {

inline void AddRing(const std::vector<Vec2>& ring, Psm& psm) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[(k + 1) % ring.size()];
    // Free space is on the left of a -> b (outer CCW, holes CW), so the
    // segment runs b -> a to keep it on the right.
    WallSegment s;
    s.first = {b, EndpointType::kDihedral};
    s.second = {a, EndpointType::kDihedral};
    psm.walls.push_back(MakeWall(static_cast<int>(psm.walls.size()), {s}));
  }
}

}  // namespace detail

// One wall per boundary edge of every ring; wall ids 0, 1, ... in ring order.
inline Psm EdgeWalls(const FloorPlan& free_space) {
  Psm psm;
  for (const Polygon2& region : free_space.regions) {
    detail::AddRing(region.outer, psm);
    for (const auto& hole : region.holes) detail::AddRing(hole, psm);
  }
  return psm;
}

// A world (spec, free space, truth) without mesh or materials.
inline World HandWorld(FloorPlan free_space, std::uint64_t seed = 7, double richness = 1.0, double ceiling = 2.6) {
  World world;
  world.spec.layout = "floorplan";
  world.spec.seed = seed;
  world.spec.ceiling_height = ceiling;
  world.spec.materials.richness = richness;
  world.truth = EdgeWalls(free_space);
  world.free_space = std::move(free_space);
  return world;
}

// A 2 x 12 m corridor.
inline FloorPlan CorridorPlan() {
  FloorPlan plan;
  plan.regions.push_back({{{0, 0}, {12, 0}, {12, 2}, {0, 2}}, {}});
  return plan;
}

// An L of two 2 m wide corridors.
inline FloorPlan LPlan() {
  FloorPlan plan;
  plan.regions.push_back({{{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {0, 2}}, {}});
  return plan;
}

// A 12 x 10 m loop around an 8 x 6 m block (a polygon with a hole).
inline FloorPlan LoopPlan() {
  FloorPlan plan;
  plan.regions.push_back({{{0, 0}, {12, 0}, {12, 10}, {0, 10}}, {{{2, 2}, {2, 8}, {10, 8}, {10, 2}}}});
  return plan;
}

}  // namespace hallway::testing
