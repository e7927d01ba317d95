#pragma once
// The AOS a layout graph implies, derived from the graph alone (node kind,
// edge directions and widths; the junction geometry of docs/worlds.md) and
// never from the extractor. Used by the AOS property tests.
//
//  - At a junction centre (the centroid of its region; complete knowledge,
//    every mouth at least 0.2 m away): one observed opportunity per
//    arm, psi along the arm, paired by eq. 6 evaluated on the arm mouths
//    (a world is ambiguous when a similarity lies within kSimilarityMargin
//    of the threshold). For a plus that pairs opposite arms, for a T the
//    through corridor, for an L nothing unless it is wider than about 150
//    degrees (a bend: on a path); a Y pairs only an unambiguous match.
//    Every lone opportunity gets an unnavigable one opposite.
//  - At a dead end (on the centreline, half a width from the end wall): the
//    way back (observed when the far junction's mouth is inside the field,
//    exiting when the far end lies beyond the field's circle by more than
//    robot_width, the pocket rule of step 7) and an unnavigable one into the end wall, on
//    one path: a place, the end of a path. None when that point is not at
//    least 0.2 m past the far junction's mouth (a stub shorter than its
//    half width: the point is in the junction).
//  - In the middle of a corridor whose plain stretch (from beyond the
//    mouths and every corner of the junctions at its ends) is longer than
//    2 R + 2 m: two exiting opportunities on one path (on a path).

#include <optional>
#include <string>
#include <vector>

#include "engine/aos/extract_aos.h"
#include "worlds/world.h"

namespace hallway::aos_testing {

inline constexpr double kSimilarityMargin = 0.05;
inline constexpr double kFieldMargin = 0.3;  // m: anchors this close to the field's circle are ambiguous

// One arm of a node, from the graph.
struct Arm {
  Vec2 u;             // unit direction away from the node
  double h = 0;       // half width
  double mouth = 0;   // distance of the mouth line from the node along u
  int edge = 0;
  int other = 0;      // index of the node at the far end
};
// Arms of nodes[node_index], sorted counter-clockwise by angle.
std::vector<Arm> Arms(const LayoutGraph& graph, int node_index);

// The junction region of nodes[node_index] (docs/worlds.md: for each arm its
// two mouth corners, then the corner of the gap to the next arm). Its area
// centroid (testing::PolygonCentroid) is a point well inside it, where the
// junction's star is evaluated (the node itself can lie on a mouth line).
std::vector<Vec2> JunctionPolygon(const LayoutGraph& graph, int node_index);
// False when two edges that are not neighbours cross properly.
bool IsSimple(const std::vector<Vec2>& polygon);
// True when p lies inside the polygon (even-odd rule).
bool Inside(const std::vector<Vec2>& polygon, const Vec2& p);
double DistanceToBoundary(const std::vector<Vec2>& polygon, const Vec2& p);

struct ExpectedOpportunity {
  double psi = 0;
  std::optional<OpportunityType> type;  // nullopt: either observed or exiting (too close to call)
  int group = 0;                        // opportunities of one group share a path
};

struct ExpectedStar {
  Vec2 at = Vec2::Zero();
  std::vector<ExpectedOpportunity> ops;  // counter-clockwise
  bool at_place = true;
  std::string what;                      // e.g. "T junction at node 3"
};

// nullopt when the node is not a junction or the world is ambiguous there.
std::optional<ExpectedStar> ExpectedJunctionStar(const LayoutGraph& graph, int node_index, const AosOptions& options);
std::optional<ExpectedStar> ExpectedDeadEndStar(const LayoutGraph& graph, int node_index, const AosOptions& options);
std::optional<ExpectedStar> ExpectedCorridorStar(const LayoutGraph& graph, int edge_index, const AosOptions& options);

// Empty when aos matches: same count, psi within 1e-6 rad, types, and the
// same pairing. Otherwise what differs.
std::string CompareStar(const Aos& aos, const ExpectedStar& expected);

// The signature of a star (types in CCW order and pairing) as text, for
// comparisons where psi changes (rigid motion) or geometry moves.
std::string Signature(const Aos& aos);

}  // namespace hallway::aos_testing
