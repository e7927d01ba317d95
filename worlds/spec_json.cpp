#include "worlds/spec_json.h"

#include "engine/core/error.h"
#include "worlds/layout_geometry.h"

namespace hallway {

Json ToJson(const WorldSpec& spec) {
  Json nodes = Json::array();
  for (const GraphNode& n : spec.graph.nodes)
    nodes.push_back({{"id", n.id}, {"kind", ToString(n.kind)}, {"x", n.p.x()}, {"y", n.p.y()}});
  Json edges = Json::array();
  for (const GraphEdge& e : spec.graph.edges) edges.push_back({{"a", e.a}, {"b", e.b}, {"width", e.width}});
  return {{"schema", kWorldSchema},
          {"layout", spec.layout},
          {"seed", spec.seed},
          {"ceiling_height", spec.ceiling_height},
          {"materials", {{"richness", spec.materials.richness}}},
          {"graph", {{"nodes", std::move(nodes)}, {"edges", std::move(edges)}}}};
}

WorldSpec WorldSpecFromJson(const JsonReader& r) {
  r.AllowOnly({"schema", "layout", "seed", "ceiling_height", "materials", "graph"});
  r.ExpectSchema(kWorldSchema);
  WorldSpec spec;
  spec.layout = r.At("layout").String();
  spec.seed = r.At("seed").UInt();
  spec.ceiling_height = r.At("ceiling_height").NumberAbove(0.0);
  if (auto m = r.Find("materials")) {
    m->AllowOnly({"richness"});
    if (auto rich = m->Find("richness")) spec.materials.richness = rich->NumberIn(0.0, 1.0);
  }
  const JsonReader graph = r.At("graph");
  graph.AllowOnly({"nodes", "edges"});
  const JsonReader nodes = graph.At("nodes");
  for (std::size_t i = 0; i < nodes.ArraySize(); ++i) {
    const JsonReader n = nodes.At(i);
    n.AllowOnly({"id", "kind", "x", "y"});
    GraphNode node;
    const std::int64_t id = n.At("id").Int();
    if (id < 0 || id > 1000000) n.At("id").Fail("must be in [0, 1000000] (got " + std::to_string(id) + ")");
    node.id = static_cast<int>(id);
    const JsonReader kind = n.At("kind");
    const auto k = NodeKindFromString(kind.String());
    if (!k) kind.Fail("must be one of L, T, plus, Y, deadend (got " + Quoted(kind.String()) + ")");
    node.kind = *k;
    node.p = {n.At("x").Number(), n.At("y").Number()};
    spec.graph.nodes.push_back(node);
  }
  const JsonReader edges = graph.At("edges");
  for (std::size_t i = 0; i < edges.ArraySize(); ++i) {
    const JsonReader e = edges.At(i);
    e.AllowOnly({"a", "b", "width"});
    GraphEdge edge;
    for (const char* key : {"a", "b"}) {
      const std::int64_t v = e.At(key).Int();
      if (v < 0 || v > 1000000) e.At(key).Fail("must be a node id in [0, 1000000] (got " + std::to_string(v) + ")");
      (key[0] == 'a' ? edge.a : edge.b) = static_cast<int>(v);
    }
    edge.width = e.At("width").NumberAbove(0.0);
    spec.graph.edges.push_back(edge);
  }
  // The geometric rules (kinds, angles, crossings) name their fields too.
  (void)ComputeLayoutGeometry(spec);
  return spec;
}

WorldSpec ReadWorldSpecFile(const std::filesystem::path& file) {
  const Json doc = ReadJsonFile(file);
  return WithFileContext(file, [&] { return WorldSpecFromJson(JsonReader(doc, "")); });
}

}  // namespace hallway
