#include "sim/route.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/random.h"

namespace hallway {
namespace {

bool Adjacent(const LayoutGraph& graph, int a, int b) {
  for (const GraphEdge& e : graph.edges)
    if ((e.a == a && e.b == b) || (e.a == b && e.b == a)) return true;
  return false;
}

std::vector<int> NeighboursOf(const LayoutGraph& graph, int id) {
  std::vector<int> out;
  for (const GraphEdge& e : graph.edges) {
    if (e.a == id) out.push_back(e.b);
    if (e.b == id) out.push_back(e.a);
  }
  return out;
}

const GraphNode* Find(const LayoutGraph& graph, int id) {
  for (const GraphNode& n : graph.nodes)
    if (n.id == id) return &n;
  return nullptr;
}

// Dijkstra over corridor lengths from `from`: distance and predecessor per node id.
void ShortestPaths(const LayoutGraph& graph, int from, std::map<int, double>* dist, std::map<int, int>* prev) {
  dist->clear();
  prev->clear();
  for (const GraphNode& n : graph.nodes) (*dist)[n.id] = std::numeric_limits<double>::infinity();
  (*dist)[from] = 0.0;
  std::vector<int> open;
  for (const GraphNode& n : graph.nodes) open.push_back(n.id);
  while (!open.empty()) {
    auto best = std::min_element(open.begin(), open.end(), [&](int a, int b) { return (*dist)[a] < (*dist)[b]; });
    const int u = *best;
    open.erase(best);
    if (!std::isfinite((*dist)[u])) break;
    for (int v : NeighboursOf(graph, u)) {
      const double len = (Find(graph, u)->p - Find(graph, v)->p).norm();
      if ((*dist)[u] + len < (*dist)[v] - 1e-12) {
        (*dist)[v] = (*dist)[u] + len;
        (*prev)[v] = u;
      }
    }
  }
}

}  // namespace

std::string Route::ToString() const {
  std::ostringstream s;
  for (std::size_t i = 0; i < nodes.size(); ++i) s << (i ? "," : "") << nodes[i];
  return s.str();
}

void ValidateRoute(const Route& route, const LayoutGraph& graph, const std::string& where) {
  if (route.nodes.size() < 2) ThrowInputError(where, "a route needs at least two nodes (got " + std::to_string(route.nodes.size()) + ")");
  for (std::size_t i = 0; i < route.nodes.size(); ++i) {
    if (!Find(graph, route.nodes[i]))
      ThrowInputError(where, "node " + std::to_string(route.nodes[i]) + " (position " + std::to_string(i) + ") is not in the layout graph");
    if (i > 0 && !Adjacent(graph, route.nodes[i - 1], route.nodes[i]))
      ThrowInputError(where, "nodes " + std::to_string(route.nodes[i - 1]) + " and " + std::to_string(route.nodes[i]) +
                                 " are not joined by a corridor (no graph edge between them)");
  }
}

Route ParseRoute(const std::string& text, const LayoutGraph& graph, const std::string& where) {
  Route route;
  // getline drops a last empty entry: "0,1," is refused like ",0,1".
  if (!text.empty() && text.back() == ',') ThrowInputError(where, "empty entry in " + Quoted(text) + " (expected node ids like 0,3,2)");
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) ThrowInputError(where, "empty entry in " + Quoted(text) + " (expected node ids like 0,3,2)");
    item = item.substr(b, e - b + 1);
    std::size_t used = 0;
    int id = 0;
    try {
      id = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) ThrowInputError(where, Quoted(item) + " is not a node id (expected \"auto\" or ids like 0,3,2)");
    route.nodes.push_back(id);
  }
  ValidateRoute(route, graph, where);
  return route;
}

Route AutoRoute(const LayoutGraph& graph, std::uint64_t seed) {
  if (graph.nodes.size() < 2) ThrowInputError("route auto", "the layout graph needs at least two nodes");
  Rng rng(seed, Stream::kRoute);
  std::vector<int> dead_ends;
  for (const GraphNode& n : graph.nodes)
    if (n.kind == NodeKind::kDeadEnd) dead_ends.push_back(n.id);
  std::vector<int> starts = dead_ends;
  if (starts.empty())
    for (const GraphNode& n : graph.nodes) starts.push_back(n.id);
  int current = starts[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(starts.size()) - 1))];
  Route route;
  route.nodes.push_back(current);
  std::map<int, bool> visited;
  visited[current] = true;
  std::map<int, double> dist;
  std::map<int, int> prev;
  while (visited.size() < graph.nodes.size()) {
    ShortestPaths(graph, current, &dist, &prev);
    double best = std::numeric_limits<double>::infinity();
    std::vector<int> candidates;
    for (const GraphNode& n : graph.nodes) {
      if (visited.count(n.id)) continue;
      const double d = dist[n.id];
      if (d < best - 1e-9) {
        best = d;
        candidates = {n.id};
      } else if (std::abs(d - best) <= 1e-9) {
        candidates.push_back(n.id);
      }
    }
    if (!std::isfinite(best)) ThrowInputError("route auto", "the layout graph is not connected");
    const int target = candidates[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(candidates.size()) - 1))];
    std::vector<int> path;
    for (int v = target; v != current; v = prev[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    for (int v : path) {
      route.nodes.push_back(v);
      visited[v] = true;
    }
    current = target;
  }
  ValidateRoute(route, graph, "route auto");
  return route;
}

Route RouteFromText(const std::string& text, const LayoutGraph& graph, std::uint64_t seed, const std::string& where) {
  if (text == "auto") return AutoRoute(graph, seed);
  return ParseRoute(text, graph, where);
}

}  // namespace hallway
