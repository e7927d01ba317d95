#pragma once
// A corridor world: its layout graph (the spec), the free space it encloses,
// the exact complete-knowledge Psm derived from that free space, and the
// textured mesh that renderers draw. A World is a pure function of its
// WorldSpec (GenerateWorld in worlds/generate.h). Layout kinds, the spec
// JSON, validation and the truth rules: docs/worlds.md. Corridor
// centrelines for planners (trimmed to the junction mouths or not):
// worlds/layout.h.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/psm.h"
#include "worlds/mesh.h"

namespace hallway {

// Junction kinds of the layout graph, implied by a node's edges (checked):
// deadend degree 1 (a corridor closed by an end wall through the node; the
// far end of every arm is one), L degree 2 not collinear, T degree 3 with
// one collinear pair, Y degree 3 with none, plus degree 4.
enum class NodeKind { kL, kT, kPlus, kY, kDeadEnd };

struct GraphNode {
  int id = 0;
  NodeKind kind = NodeKind::kDeadEnd;
  Vec2 p = Vec2::Zero();  // junction centre on the map
};

// A straight corridor between two nodes, with its width (metres).
struct GraphEdge {
  int a = 0;
  int b = 0;
  double width = 2.0;
};

struct LayoutGraph {
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;

  const GraphNode* FindNode(int id) const;
  // Ids of the nodes joined to `id`, in edge order.
  std::vector<int> Neighbours(int id) const;
};

// A simple polygon with holes; outer counter-clockwise, holes clockwise.
struct Polygon2 {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

// The free space: a union of disjoint polygons on the map.
struct FloorPlan {
  std::vector<Polygon2> regions;
  // Point-in-free-space (boundary counts as inside).
  bool Contains(const Vec2& p) const;
  // Distance from p to the nearest boundary edge.
  double DistanceToBoundary(const Vec2& p) const;
};

// Procedural materials: seeded from the world seed. richness 1 gives paint
// noise, baseboards, doors, posters and floor tiles; 0 gives bare uniform
// walls (where the seed's method is expected to fail).
struct MaterialSpec {
  double richness = 1.0;  // [0, 1]
};

// Everything that determines a world. Written to world.json by `hallway gen`;
// generating from it again gives byte-identical files.
struct WorldSpec {
  std::string layout = "corridor";  // corridor|L|T|plus|Y|deadend|network|floorplan|mesh
  std::uint64_t seed = 0;
  LayoutGraph graph;
  double ceiling_height = 2.5;  // metres
  MaterialSpec materials;
};

struct World {
  WorldSpec spec;
  FloorPlan free_space;
  Psm truth;                        // complete knowledge, derived from free_space
  Mesh mesh;
  std::vector<Material> materials;  // indexed by Mesh::materials
};

const char* ToString(NodeKind kind);
std::optional<NodeKind> NodeKindFromString(std::string_view name);

// One line for people: "T seed 3: junctions=1 (T=1 deadend=3) walls=7
// segments=8 endpoints: dihedral=12 occluding=4 indefinite=0".
std::string SummaryLine(const World& world);

}  // namespace hallway
