#pragma once
// Test helpers of hallway::worlds: hand-written specs from node and edge lists.

#include <tuple>
#include <vector>

#include "worlds/world.h"

namespace hallway::testing {

struct NodeIn {
  int id;
  NodeKind kind;
  double x, y;
};

inline WorldSpec MakeSpec(const std::string& layout, const std::vector<NodeIn>& nodes,
                          const std::vector<std::tuple<int, int, double>>& edges) {
  WorldSpec spec;
  spec.layout = layout;
  spec.seed = 7;
  spec.ceiling_height = 2.5;
  for (const NodeIn& n : nodes) spec.graph.nodes.push_back({n.id, n.kind, {n.x, n.y}});
  for (const auto& [a, b, w] : edges) spec.graph.edges.push_back({a, b, w});
  return spec;
}

}  // namespace hallway::testing
