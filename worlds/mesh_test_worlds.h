#pragma once
// Hand-built worlds for the mesh, materials and assimp tests: a free space
// and a Psm with one wall per boundary edge (free space on the right of each
// segment), independent of the layout generator. Header-only: test code, not
// part of the library.

#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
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

// The first violated mesh invariant of a world with mesh and materials, or
// nullopt: array sizes agree; indices and materials in range; no degenerate
// triangle; winding normal agrees with the unit vertex normals (so triangles
// are counter-clockwise seen from free space, normals face it); ground at
// z = 0 facing up, ceiling at the ceiling height facing down; every wall
// triangle carries the label of an existing truth wall and lies on its plane
// within 0 <= z <= height; floor and ceiling areas equal the free space's;
// each wall's triangles cover its segments times the height.
inline std::optional<std::string> MeshViolation(const World& world) {
  const Mesh& m = world.mesh;
  std::ostringstream why;
  if (m.positions.size() != m.normals.size() || m.positions.size() != m.uvs.size() ||
      m.triangles.size() != m.labels.size() || m.triangles.size() != m.materials.size()) {
    return "array sizes differ";
  }
  if (m.triangles.empty()) return "no triangles";
  const double h = world.spec.ceiling_height;
  double floor_area = 0.0, ceiling_area = 0.0;
  std::map<int, double> wall_area;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (std::uint32_t i : m.triangles[t]) {
      if (i >= m.positions.size()) return "triangle " + std::to_string(t) + ": index out of range";
    }
    if (m.materials[t] >= world.materials.size()) return "triangle " + std::to_string(t) + ": material out of range";
    const auto& tri = m.triangles[t];
    const Vec3 p0 = m.positions[tri[0]].cast<double>(), p1 = m.positions[tri[1]].cast<double>(),
               p2 = m.positions[tri[2]].cast<double>();
    const Vec3 n = (p1 - p0).cross(p2 - p0);
    const double area = 0.5 * n.norm();
    if (!(area > 0.0)) return "triangle " + std::to_string(t) + ": degenerate";
    for (std::uint32_t i : tri) {
      if (std::abs(m.normals[i].norm() - 1.0f) > 1e-5f) return "vertex " + std::to_string(i) + ": normal not unit";
      if (n.normalized().dot(m.normals[i].cast<double>()) < 0.999) {
        return "triangle " + std::to_string(t) + ": winding disagrees with the vertex normal";
      }
    }
    const std::uint16_t label = m.labels[t];
    if (label == kLabelGround) {
      for (std::uint32_t i : tri) {
        if (m.positions[i].z() != 0.0f) return "ground triangle " + std::to_string(t) + " off z = 0";
      }
      if (!(n.z() > 0)) return "ground triangle " + std::to_string(t) + " faces down";
      floor_area += area;
    } else if (label == kLabelCeiling) {
      for (std::uint32_t i : tri) {
        if (std::abs(m.positions[i].z() - h) > 1e-5) return "ceiling triangle " + std::to_string(t) + " off the ceiling";
      }
      if (!(n.z() < 0)) return "ceiling triangle " + std::to_string(t) + " faces up";
      ceiling_area += area;
    } else {
      if (!IsWallLabel(label)) return "triangle " + std::to_string(t) + ": label " + std::to_string(label);
      const Wall* wall = world.truth.FindWall(WallIdOfLabel(label));
      if (wall == nullptr) return "triangle " + std::to_string(t) + ": no wall with label " + std::to_string(label);
      for (std::uint32_t i : tri) {
        const Vec3 p = m.positions[i].cast<double>();
        const double tol = 1e-5 * std::max(1.0, p.head<2>().norm());
        const double off = wall->line.SignedDistance(p.head<2>());
        if (std::abs(off) > tol) {
          why << "wall " << wall->id << " triangle " << t << ": " << off << " m off the wall's plane";
          return why.str();
        }
        if (p.z() < -1e-6 || p.z() > h + 1e-5) return "wall triangle " + std::to_string(t) + " outside 0 <= z <= h";
      }
      wall_area[wall->id] += area;
    }
  }
  double free_area = 0.0;
  for (const Polygon2& r : world.free_space.regions) {
    auto ring_area = [](const std::vector<Vec2>& ring) {
      double twice = 0.0;
      for (std::size_t k = 0; k < ring.size(); ++k) twice += Cross(ring[k], ring[(k + 1) % ring.size()]);
      return std::abs(0.5 * twice);
    };
    free_area += ring_area(r.outer);
    for (const auto& hole : r.holes) free_area -= ring_area(hole);
  }
  if (std::abs(floor_area - free_area) > 1e-5 * free_area) {
    why << "floor area " << floor_area << " != free space area " << free_area;
    return why.str();
  }
  if (std::abs(ceiling_area - free_area) > 1e-5 * free_area) {
    why << "ceiling area " << ceiling_area << " != free space area " << free_area;
    return why.str();
  }
  for (const Wall& wall : world.truth.walls) {
    double length = 0.0;
    for (const auto& s : wall.segments) length += s.length();
    if (std::abs(wall_area[wall.id] - length * h) > 1e-5 * length * h) {
      why << "wall " << wall.id << ": area " << wall_area[wall.id] << " != length x height " << length * h;
      return why.str();
    }
  }
  return std::nullopt;
}

}  // namespace hallway::testing
