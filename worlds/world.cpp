#include "worlds/world.h"

#include <cstdio>
#include <map>
#include <string>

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

std::string SummaryLine(const World& world) {
  std::map<std::string, int> kinds;
  int junctions = 0;
  for (const GraphNode& n : world.spec.graph.nodes) {
    kinds[ToString(n.kind)]++;
    if (n.kind != NodeKind::kDeadEnd) ++junctions;
  }
  std::string by_kind;
  for (const auto& [kind, count] : kinds) by_kind += (by_kind.empty() ? "" : " ") + kind + "=" + std::to_string(count);
  int by_type[3] = {0, 0, 0};
  for (const Wall& w : world.truth.walls)
    for (const WallSegment& s : w.segments) {
      by_type[static_cast<int>(s.first.type)]++;
      by_type[static_cast<int>(s.second.type)]++;
    }
  char line[512];
  std::snprintf(line, sizeof line,
                "%s seed %llu: junctions=%d (%s) walls=%zu segments=%zu endpoints: dihedral=%d occluding=%d indefinite=%d",
                world.spec.layout.c_str(), static_cast<unsigned long long>(world.spec.seed), junctions, by_kind.c_str(),
                world.truth.walls.size(), world.truth.SegmentCount(), by_type[0], by_type[1], by_type[2]);
  return line;
}

}  // namespace hallway
