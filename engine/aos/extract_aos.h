#pragma once
// Extracting the Action Opportunity Star from a Planar Semantic Model (seed
// section 3). ExtractAos is a pure function of (psm, robot, options), a
// sequence of the steps below, each a function of its own under engine/aos/
// with the number docs/aos.md gives it:
//  1. the field of interest and the walls (aos_scene.h);
//  2. gateways anchored at the Psm's endpoints in the field, along the free
//     directions across and past the end of each endpoint's wall, plus
//     frontiers between indefinite endpoints facing each other;
//  3. p2 where the gateway ray first meets a wall end or a perpendicular
//     wall (undetermined when it meets nothing), narrow gateways dropped;
//  4. types from the anchor type, p2 and the robot's side
//     (anchored_gateways.h);
//  5. one way found twice keeps one gateway; rays through a region whose
//     whole boundary is known are dropped (similar_gateways.h);
//  6. crossing gateways, then the gateways the robot reaches without
//     crossing a wall or another gateway: the boundary of its region of
//     free space (robot_region.h, region_paths.h);
//  7. exiting opportunities from the arcs of the field's circle that no
//     wall segment or gateway explains, computed exactly
//     (exiting_gateways.h);
//  8. paths by eq. 6 (the unambiguous match), an unnavigable opportunity
//     opposite every lone one;
//  9. the counter-clockwise order by psi (aos_paths.h).
// docs/aos.md explains every choice and its default.
//
// Frames: psm, robot and the result are on the world map (psi is a world
// angle). The robot's heading does not change the star.

#include <string>

#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

// The star's order (step 9): counter-clockwise by psi; opportunities whose
// psi lie within kAosTieAngle of their neighbour in that order are a tie
// (an unnavigable opportunity opposite an unpaired one, pointing the way of
// another a rounding apart) and are ordered by type (OpportunityType's
// order), so a mirrored or rotated world gives the same order of the tie.
// Far below any real difference between two ways (a degree is 1.7e-2 rad).
inline constexpr double kAosTieAngle = 1e-9;

// True when `next` may follow `prev` in a star: counter-clockwise, or a tie
// (psi within kAosTieAngle) in type order.
inline bool InStarOrder(const Opportunity& prev, const Opportunity& next) {
  const double d = next.gateway.psi - prev.gateway.psi;
  if (d >= -kAosTieAngle && d <= kAosTieAngle) return static_cast<int>(prev.type) <= static_cast<int>(next.type);
  return d > 0;
}

struct AosOptions {
  // Radius (m) of the circular field of interest around the robot. Only
  // endpoints within it anchor gateways, and the exiting scan runs on its
  // circle. 4 m holds a whole junction of our corridors (1.2 - 3 m wide)
  // seen from its centre, so no exiting opportunity appears there, while a
  // corridor longer than 8 m between junctions has a middle ("on a path").
  double field_radius = 4.0;

  // The robot's width (m): gateways with both ends determined that are
  // narrower than this are not passable and are dropped.
  double robot_width = 0.6;

  // Two gateways are "too similar" (one opportunity found twice) when their
  // travel directions differ by less than similar_gateway_angle (rad) and the
  // two segments come closer than similar_gateway_offset (m). Found twice
  // are: the same mouth from its two corners; a skew side branch cut along
  // the main wall and across the branch (both share a corner, 30 - 50 deg
  // apart). Of the two, the determined, full-knowledge, shorter one stays.
  double similar_gateway_angle = 0.87;  // 50 degrees
  double similar_gateway_offset = 0.5;

  // Angular resolution (rad) of the exiting scan. 0: exact (the arcs that
  // the elements clipped to the field leave uncovered). > 0: the seed's
  // sampled scan, rays from the robot heading every exit_scan_step rad; an
  // arc must then hold a sampled ray to be seen.
  double exit_scan_step = 0.0;

  // Unexplained arcs narrower than this (rad) are slivers, not passages.
  double min_exit_arc = 0.05;

  // Eq. 6: j is a candidate continuation of i when sim(g_i, g_j) is at least
  // this; two opportunities share a path only when each is the other's only
  // candidate. 0.7 needs the directions within about 40 degrees of opposite,
  // so a T's through corridor pairs and a 120-degree Y does not.
  double path_similarity_threshold = 0.7;

  // A ray meets a wall "perpendicular" to it within this angle (rad).
  double perpendicular_tolerance = 0.05;

  // Longest gateway (m): a ray whose first wall is farther runs along a
  // corridor rather than across a passage, and makes no gateway. p2 is
  // undetermined only when the ray meets no wall at all.
  double max_gateway_length = 8.0;

  // Endpoints closer than this (m) are one corner.
  double corner_tolerance = 1e-4;

  // Geometric tolerance (m) for "on", "touching" and parallel tests.
  double epsilon = 1e-6;

  // Step 2: a frontier between two indefinite endpoints needs at least one
  // of their walls to leave its line by this much (the sine of the angle,
  // 0.05: about 3 degrees): a wall along the line says nothing about which
  // side is observed, and estimated walls are a few degrees off.
  double frontier_min_side = 0.05;

  // Step 6: the robot within this distance (m) of a gateway's line, past
  // its end, sees it edge-on: the sight line only grazes the corner it hangs
  // on, and it bounds no region of the robot's. 1 mm: ten corner
  // tolerances, far below any gateway's width.
  double edge_on_tolerance = 1e-3;

  // Step 7: an exiting gateway leaves its element into the arc; when the
  // cosine between its direction and the circle's tangent into the arc is
  // below this (0.1: within about 6 degrees of pointing at the robot), the
  // element points at the robot and gives no way out.
  double exit_min_tangent = 0.1;

  // Step 7: a pocket (an end wall just beyond an exiting gateway) is tested
  // by rays from the gateway's centre and from its ends moved this far (m)
  // inwards, so a ray from an end does not start on the wall it hangs on.
  // 1 mm: ten corner tolerances.
  double pocket_inset = 1e-3;

  // Step 6: a gateway the robot does not see is still the boundary of its
  // region when a trajectory round the wall corners reaches it; that
  // trajectory ends this far (m) before the gateway's centre on the robot's
  // side, so at a corner the gateway hangs on it comes in on the robot's
  // side of it. 1 mm: ten corner tolerances.
  double reach_inset = 1e-3;

  bool IsValid(std::string* why) const;
  bool operator==(const AosOptions&) const = default;
};

// The star at the robot's position in the model. Throws InputError when the
// options are invalid; the psm is assumed valid (ValidatePsm).
Aos ExtractAos(const Psm& psm, const Pose2& robot, const AosOptions& options = {});

}  // namespace hallway
