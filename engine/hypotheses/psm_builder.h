#pragma once
// The PSM that a hypothesis describes: the boundary clusters it takes for
// walls (engine/hypotheses/boundary_map.h), each a wall whose segments are
// the cluster's evidence, with typed endpoints (seed section 2):
//  - DIHEDRAL where the evidence of two walls was seen ending (inside the
//    image) near their lines' intersection, in chain order (one wall's
//    second end, the other's first: free space on the right of both), at a
//    corner of the free space (a right turn from the first to the second);
//    both snapped to the intersection;
//  - OCCLUDING at such a meeting that is a reflex corner (a left turn: the
//    edge of an opening, the inside of an L, a fork's tip; both ends, as
//    the worlds' truth types them, docs/worlds.md), and where the evidence
//    ended inside the image at the foot of a
//    vertical edge (the wall's own vertical end) and, seen from the camera
//    that saw it end, the ray just past the end goes on behind it (meets a
//    wall farther away, or none well inside the range walls are seen
//    within): the wall's end seen against what lies behind it;
//  - INDEFINITE otherwise: seeing stopped there (the image border or lower
//    edge, the range, a nearer wall in front). An end that a nearer wall's
//    edge hid just past it from every camera that saw it end (occluder_reach)
//    is carried to that edge.
// Gaps in a wall's evidence narrower than opening_gap are bridged (a door's
// dark foot, a missed detection); wider ones split the wall into segments.
// Walls do not pass through each other: where two pieces cross, the one
// with the shorter part on the other's back side is cut at the crossing.
// A wall left without a piece is no part of the PSM, so the others are
// shaped again without it (no corner is made with it).
// Evidence the filter found seen through (sight lines to walls beyond
// crossed it: a floor line across an opening that continues a wall's foot)
// is cut out of a wall, after the bridging, so an opening stays open.
// Evidence it borrowed for a wall from another line of it (the top of its
// baseboard, past the foot's far end) joins the wall's own before that.

#include <map>
#include <string>
#include <vector>

#include "engine/hypotheses/boundary_map.h"
#include "engine/model/psm.h"

namespace hallway {

struct PsmBuilderOptions {
  // Evidence gaps narrower than this (m) are bridged; wider ones are openings
  // or unseen (a passage is at least 0.9 m wide).
  double opening_gap = 0.8;
  // Evidence pieces shorter than this (m) make no segment.
  double min_segment = 0.4;
  // Ends within this (m) of two walls' intersection meet there.
  double corner_snap = 0.6;
  // Walls meet at a corner only when their directions differ by this much (rad) ...
  double min_corner_angle = 0.35;
  // ... and, when this holds, only when both walls' evidence was seen ending
  // inside the image within corner_snap of the corner.
  bool corner_needs_seen_ends = true;
  // A piece of evidence ends where the wall's vertical edge was seen when
  // the end sightings (boundary_map.h) within end_reach (m) of where the
  // evidence ends agree on it: at least two, and at least half of them,
  // within end_agreement (m) of their median, seen from bearings at least
  // end_parallax (rad) apart. The floor line's own end drifts with LSD, and
  // the union of a line's sightings keeps its farthest overshoot; where a
  // nearer wall hides the line, the sightings move with the camera and do
  // not agree (seen from bearings end_parallax apart, an occlusion 2 m in
  // front of the line moves 0.14 m along it). A far sighting's union can
  // overshoot a wall's end by more than 0.6 m (3 rows of depth at 7.5 m, 482
  // wide), leaving the sightings of the real end out of reach: end_reach
  // 0.6 / 0.8 / 1.0 / 1.3 over the 9,141 frames at 482 (the defaults, 28
  // development and 14 rare worlds): PSM 22.3 / 22.2 / 23.8 / 23.5%, AOS
  // 74.6 / 76.0 / 76.2 / 75.0% (docs/engine.md).
  double end_reach = 1.0;
  double end_agreement = 0.15;
  double end_parallax = 0.07;
  // Seen at a grazing angle (the camera walking towards a wall's end), an
  // occlusion moves along the line by the parallax over the sine of the
  // angle between the line and the sight line, so end_parallax is scaled by
  // that sine (at least end_grazing_floor) for an end moved at most
  // end_grazing_reach (m): a far sighting's overshoot of a few rows is
  // trimmed, an end is not moved by a metre on scant parallax. Measured on
  // the 9,141 frames at 482 (PSM / AOS): unscaled 23.8 / 76.2%; floor 0.1
  // 25.5 / 76.5% but a sampled world at 965 fell 61.0% -> 0.0% PSM (an end
  // moved 0.96 m in to a door frame); floor 0.1 within 0.6 m 25.0 / 76.0%,
  // within 0.4 m 24.5 / 76.0% (docs/engine.md).
  double end_grazing_floor = 0.1;
  double end_grazing_reach = 0.6;
  // A sighting of evidence ending within this (m) of a segment's end is a sighting of that end.
  double end_sighting_tolerance = 0.3;
  // How far past an end (m) the "what lies behind" ray aims, and how much
  // farther (m) than the end a hit must be to lie behind it.
  double behind_probe = 0.1;
  double behind_margin = 0.25;
  // A ray that meets no wall says the space behind an end is open only as
  // far as walls are seen (range, m: the boundary stage's max_range, which
  // the estimator sets here): the end must lie at least behind_free (m)
  // inside the range from the camera that saw it end. Nearer the range's
  // edge, a wall going on past the range (a long corridor's side wall, its
  // evidence ending at a door frame 9.7 m away) is not seen to end. Over the
  // 9,141 frames at 482, PSM / AOS: no bound 36.3 / 86.1%; 0 (within the
  // range) 37.2 / 86.1%; 0.5 38.1 / 86.1%; 1 37.8 / 86.1%; 1.5 37.3 /
  // 86.0%; 2 36.8 / 86.0%.
  double behind_free = 0.5;
  double range = 10.0;
  // An end that a nearer wall's edge, within occluder_reach (m) past it
  // along its line, hid from every camera that saw it end was seen ending
  // where the nearer wall hid it: it is carried on to the farthest of those
  // cameras' sight lines past the nearer wall's edge, indefinite. A camera
  // whose rays past the end went on behind it for occluder_reach saw the
  // wall end there (a far camera may see a real end beside a near edge).
  // The far wall of a junction seen past its near corner: LSD stops its
  // boundary a few pixels short of the near wall's vertical edge, and the
  // rays through that gap went on behind, so the end was occluding, 0.6 m
  // short. 0 turns it off. Measured on 2026-12-25 (docs/engine.md), PSM /
  // AOS: the 9,141 frames at 482, 45.0 / 89.7% off, 47.1 / 89.7% at 0.5 m;
  // the 8,111 at 965, 47.6 / 89.3% off, 50.6 / 89.5%; the bench 59.1 /
  // 95.0% off, 62.1 / 95.3%. Carried when any camera (not every one) saw
  // it hidden: 47.8 / 89.8% at 482 but the bench 56.9 / 91.7% (network-29
  // 36.7 -> 14.0% PSM: a camera 9.7 m away saw a real end beside a near
  // wall's edge); at 0.7 / 1.0 m, 47.1 / 90.0% and 46.4 / 90.0% at 482.
  double occluder_reach = 0.5;
  bool IsValid(std::string* why) const;
};

// Stretches of a cluster's evidence (along its line, sorted, disjoint) that
// are no wall, by cluster id.
using Refutations = std::map<int, std::vector<Interval>>;

// Stretches of evidence a wall takes from other lines of it (along its
// line, sorted, disjoint), by cluster id: past the far end of a wall's foot,
// the top of its baseboard, where the image no longer told the two apart.
using BorrowedEvidence = std::map<int, std::vector<Interval>>;

// The PSM of the walls `wall_clusters` (cluster ids) of `map`, with the
// `borrowed` stretches, less the `refuted` ones. Wall ids are the cluster
// ids, so a wall keeps its id from frame to frame. The result passes
// ValidatePsm.
Psm BuildPsm(const BoundaryMap& map, const std::vector<int>& wall_clusters, const PsmBuilderOptions& options = {},
             const Refutations& refuted = {}, const BorrowedEvidence& borrowed = {});

}  // namespace hallway
