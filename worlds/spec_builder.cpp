#include "worlds/spec_builder.h"

namespace hallway {

int SpecBuilder::Node(const Vec2& p) {
  const int id = static_cast<int>(spec.graph.nodes.size());
  spec.graph.nodes.push_back({id, NodeKind::kDeadEnd, p});
  return id;
}

void SpecBuilder::Edge(int a, int b, double width) { spec.graph.edges.push_back({a, b, width}); }

int SpecBuilder::Arm(int from, double angle, double length, double width) {
  const int id = Node(spec.graph.nodes[static_cast<std::size_t>(from)].p + length * UnitVector(angle));
  Edge(from, id, width);
  return id;
}

}  // namespace hallway
