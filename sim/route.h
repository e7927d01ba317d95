#pragma once
// A route: the sequence of layout-graph nodes a robot drives through, each
// consecutive pair joined by a corridor (a graph edge). Repeating a node
// after its neighbour (..., 3, 7, 3, ...) is a U-turn at node 7.
//
// Routes come from text ("0,3,2": junction ids as in world.json's graph) or
// from a seed (`--route auto`: a walk that visits every node of the graph,
// see AutoRoute).

#include <cstdint>
#include <string>
#include <vector>

#include "worlds/world.h"

namespace hallway {

struct Route {
  std::vector<int> nodes;  // at least two; consecutive nodes are adjacent
  std::string ToString() const;  // "0,3,2"
};

// Parses "0,3,2" and checks it against the graph. Throws InputError naming
// `where` (e.g. "--route") for a malformed list, an unknown node id, fewer
// than two nodes, or two consecutive nodes not joined by a corridor.
Route ParseRoute(const std::string& text, const LayoutGraph& graph, const std::string& where = "route");

// Throws InputError (as ParseRoute) unless `route` is a valid walk on `graph`.
void ValidateRoute(const Route& route, const LayoutGraph& graph, const std::string& where = "route");

// A seeded tour (Rng stream kRoute): starts at a dead end chosen from the
// seed (any node if there is none), then repeatedly walks the shortest path
// to the nearest node not yet visited (ties broken by the seed) until every
// node has been visited. Passing through a dead end is a U-turn there.
// Throws InputError for a graph with fewer than two nodes or not connected.
Route AutoRoute(const LayoutGraph& graph, std::uint64_t seed);

// "auto" gives AutoRoute(graph, seed); anything else goes to ParseRoute.
Route RouteFromText(const std::string& text, const LayoutGraph& graph, std::uint64_t seed, const std::string& where = "route");

}  // namespace hallway
