#include "worlds/world.h"

namespace hallway {

const GraphNode* LayoutGraph::FindNode(int id) const {
  for (const GraphNode& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

std::vector<int> LayoutGraph::Neighbours(int id) const {
  std::vector<int> out;
  for (const GraphEdge& e : edges) {
    if (e.a == id) out.push_back(e.b);
    else if (e.b == id) out.push_back(e.a);
  }
  return out;
}

const char* ToString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kL: return "L";
    case NodeKind::kT: return "T";
    case NodeKind::kPlus: return "plus";
    case NodeKind::kY: return "Y";
    case NodeKind::kDeadEnd: return "deadend";
  }
  return "?";
}

std::optional<NodeKind> NodeKindFromString(std::string_view name) {
  if (name == "L") return NodeKind::kL;
  if (name == "T") return NodeKind::kT;
  if (name == "plus") return NodeKind::kPlus;
  if (name == "Y") return NodeKind::kY;
  if (name == "deadend") return NodeKind::kDeadEnd;
  return std::nullopt;
}

}  // namespace hallway
