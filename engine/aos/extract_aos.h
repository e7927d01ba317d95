#pragma once
// Extracting the Action Opportunity Star from a Planar Semantic Model (seed
// section 3). ExtractAos is a pure function of (psm, robot, options):
//  1. gateways anchored at PSM endpoints near the robot, along the free
//     directions parallel and perpendicular to the endpoint's wall; p2 across
//     an opening of the same wall, or where the ray first meets a wall end or
//     a perpendicular wall (a first meeting with an oblique wall means the
//     gateway would cross it: not in free space); undetermined if nothing;
//     plus frontiers between indefinite endpoints facing each other;
//  2. narrow gateways, near-duplicates and rays that reach an observed
//     gateway before any wall removed; of the rest, those the
//     robot sees without crossing a wall or another gateway are kept (the
//     gateways that bound the robot's region of free space);
//  3. types from the anchor type, p2 and the robot's side;
//  4. exiting opportunities from the arcs of the field's circle that no
//     wall segment or gateway explains (computed exactly, not sampled);
//  5. paths by the similarity of eq. 6 (mutual single matches only), an
//     unnavigable opportunity opposite every lone one, CCW order by psi.
// docs/aos.md explains every choice and its default.
//
// Frames: psm, robot and the result are on the world map (psi is a world
// angle). The robot's heading does not change the star.

#include <string>

#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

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

  bool IsValid(std::string* why) const;
  bool operator==(const AosOptions&) const = default;
};

// The star at the robot's position in the model. Throws InputError when the
// options are invalid; the psm is assumed valid (ValidatePsm).
Aos ExtractAos(const Psm& psm, const Pose2& robot, const AosOptions& options = {});

}  // namespace hallway
