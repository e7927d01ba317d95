#pragma once
// The polygons a layout graph describes, and the validation of the graph
// (docs/worlds.md, "Geometry" and "Validation"). Per node: its arms (the
// incident edges) in counter-clockwise order, each with its mouth distance,
// and for a junction the junction polygon that fills the corner region. Per
// edge: the corridor rectangle between the mouths at its two ends. The free
// space is the union of these polygons (BuildFloorPlan in worlds/floorplan.h).

#include <array>
#include <string>
#include <vector>

#include "engine/geometry/line2.h"
#include "worlds/world.h"

namespace hallway {

struct LayoutOptions {
  // Consecutive arms of a node must be at least this far apart (radians);
  // closer branches overlap.
  double min_branch_angle = 30.0 * 3.14159265358979323846 / 180.0;
  // Two arms whose directions differ from straight (pi) by at most this are
  // collinear (radians).
  double collinear_tolerance = 1e-6;
  // Arms that are not collinear must turn by at least this from straight
  // (radians); in between, the kind of the node would be ambiguous.
  double min_turn = 10.0 * 3.14159265358979323846 / 180.0;
  // At least this much plain corridor must remain between a junction region
  // and the dead end at the other end of its edge (metres). Between two
  // junctions none need remain: their mouths may meet (a jog), but not pass.
  double min_corridor_length = 0.5;
  // The angle limits above (min_branch_angle, min_turn) and the lengths
  // (min_corridor_length, and mouths meeting) hold within these tolerances:
  // a Y built at exactly 30 degrees computes its gap as 29.999999999999996.
  double angle_tolerance = 1e-9;   // radians
  double length_tolerance = 1e-9;  // metres
  // Pieces of the layout that share no node must stay this far apart, so
  // every wall between them is at least this thick (metres).
  double min_wall_thickness = 0.1;
  // Widths and ceiling heights above this are rejected (metres).
  double max_size = 50.0;
  // Ceilings lower than this are rejected (metres): the sweep's lower bound,
  // and the default camera's height (a 5e-324 m ceiling made every render
  // refuse every pose).
  double min_ceiling_height = 1.0;
  // Resource limits (issue 15): a 461-byte spec with 20 km sides made a
  // 374 MB mesh in 2.1 GB, and 30,000 walls took 6 s per AOS. A spec may
  // have at most this many nodes and edges, and this much corridor in all
  // (the sum of its edges' lengths, metres). The largest sampled networks
  // (6 x 6) have about 100 edges and 1 km; the longest test chain 720 edges.
  int max_nodes = 1000;
  int max_edges = 1000;
  double max_total_length = 10000.0;
  // Corridors narrower than this are rejected (metres): a robot cannot use
  // them and their floor plans degenerate.
  double min_width = 0.2;
  // Node coordinates beyond +-this are rejected (metres), keeping the
  // polygon union well inside double precision.
  double max_coordinate = 1e4;
  // Polygon vertices of one node closer than this are one vertex, shared bit
  // for bit by the junction polygon and the corridor rectangles (metres).
  double vertex_snap_tolerance = 1e-9;
  bool IsValid(std::string* why) const;
  bool operator==(const LayoutOptions&) const = default;
};

// One incident edge of a node, seen from the node.
struct ArmGeometry {
  int edge = 0;          // index into graph.edges
  int other = 0;         // index into graph.nodes of the far node
  Vec2 u = Vec2::UnitX();  // unit direction from the node along the edge
  double half_width = 1.0;
  double mouth = 0.0;    // distance along u where the corridor rectangle starts
  Vec2 mouth_right = Vec2::Zero();  // node + mouth * u - half_width * Perp(u)
  Vec2 mouth_left = Vec2::Zero();   // node + mouth * u + half_width * Perp(u)
};

struct NodeGeometry {
  std::vector<ArmGeometry> arms;  // counter-clockwise by direction
  NodeKind kind = NodeKind::kDeadEnd;  // the kind its arms imply
  std::vector<Vec2> junction;     // counter-clockwise; empty for a dead end
};

struct LayoutGeometry {
  std::vector<NodeGeometry> nodes;         // by index into graph.nodes
  std::vector<std::array<Vec2, 4>> corridors;  // by edge: counter-clockwise rectangle
  std::vector<Segment2> trimmed_centrelines;   // by edge: mouth at a -> mouth at b
};

// Validates the spec (every rule of docs/worlds.md, "Validation") and
// computes its pieces. Throws InputError naming the field, e.g.
// "graph.edges[2].width: must be > 0 (got -1)".
LayoutGeometry ComputeLayoutGeometry(const WorldSpec& spec, const LayoutOptions& options = {});

// The kind a node's arms imply (degree and collinear pairs), without the
// other checks. Throws InputError for a degree outside 1..4 or a nearly but
// not exactly collinear pair. Used by the samplers to label their nodes.
NodeKind InferNodeKind(const LayoutGraph& graph, std::size_t node_index, const LayoutOptions& options = {});

}  // namespace hallway
