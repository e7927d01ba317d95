#pragma once
// Helpers on a layout graph for planners and tests: corridor centrelines
// (between node centres, or trimmed to the junction mouths), the radius of a
// junction region, and the number of corridor openings the free space has
// around a point.

#include <vector>

#include "engine/geometry/line2.h"
#include "worlds/world.h"

namespace hallway {

// Centreline of graph.edges[edge]: node a's centre -> node b's centre.
Segment2 EdgeCentreline(const LayoutGraph& graph, std::size_t edge);

// Centrelines of every edge, in edge order. Untrimmed, they join the node
// centres (a route through a junction passes its centre). Trimmed, each runs
// from the mouth of the junction region at node a to the mouth at node b
// (a dead end's mouth is the node itself, on the end wall): the stretch of
// plain corridor between junction regions. Throws InputError for an
// invalid spec.
std::vector<Segment2> Centrelines(const WorldSpec& spec, bool trimmed);

// Distance from node `node_index`'s centre to the farthest vertex of its
// junction region (half the width for a dead end). A circle a little larger
// crosses each arm of the node once.
double JunctionRadius(const WorldSpec& spec, std::size_t node_index);

// Corridor openings of the free space around `centre`: the number of arcs of
// the circle of `radius` about it that lie in free space (sampled at
// `samples` points). For a node and a radius just beyond JunctionRadius it
// is the node's degree: plus 4, T and Y 3, L 2, deadend 1.
int CountOpenings(const FloorPlan& free_space, const Vec2& centre, double radius, int samples = 720);

}  // namespace hallway
