#include "worlds/layout.h"

#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "worlds/floorplan.h"
#include "worlds/generate.h"
#include "worlds/layout_geometry.h"
#include "worlds/truth.h"

namespace hallway {

World GenerateLayout(const WorldSpec& spec) {
  const LayoutGeometry geometry = ComputeLayoutGeometry(spec);
  World world;
  world.spec = spec;
  world.free_space = BuildFloorPlan(spec, geometry);
  world.truth = DerivePsm(world.free_space);
  return world;
}

Segment2 EdgeCentreline(const LayoutGraph& graph, std::size_t edge) {
  const GraphEdge& e = graph.edges.at(edge);
  const GraphNode* a = graph.FindNode(e.a);
  const GraphNode* b = graph.FindNode(e.b);
  if (!a || !b) ThrowInputError("graph.edges[" + std::to_string(edge) + "]", "refers to a missing node");
  return {a->p, b->p};
}

std::vector<Segment2> Centrelines(const WorldSpec& spec, bool trimmed) {
  if (trimmed) return ComputeLayoutGeometry(spec).trimmed_centrelines;
  std::vector<Segment2> out;
  for (std::size_t e = 0; e < spec.graph.edges.size(); ++e) out.push_back(EdgeCentreline(spec.graph, e));
  return out;
}

double JunctionRadius(const WorldSpec& spec, std::size_t node_index) {
  const LayoutGeometry geometry = ComputeLayoutGeometry(spec);
  const NodeGeometry& node = geometry.nodes.at(node_index);
  const Vec2 c = spec.graph.nodes.at(node_index).p;
  double r = 0;
  for (const Vec2& v : node.junction) r = std::max(r, (v - c).norm());
  for (const ArmGeometry& a : node.arms) r = std::max({r, (a.mouth_left - c).norm(), (a.mouth_right - c).norm()});
  return r;
}

int CountOpenings(const FloorPlan& free_space, const Vec2& centre, double radius, int samples) {
  HALLWAY_CHECK(samples >= 3 && radius > 0) << "CountOpenings needs samples >= 3 and radius > 0";
  std::vector<bool> in(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.5) / samples;
    in[static_cast<std::size_t>(k)] = free_space.Contains(centre + radius * UnitVector(a));
  }
  int runs = 0;
  for (std::size_t k = 0; k < in.size(); ++k)
    if (in[k] && !in[(k + in.size() - 1) % in.size()]) ++runs;
  return runs;
}

}  // namespace hallway
