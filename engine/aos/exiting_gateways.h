#pragma once
// Step 7 of the star (seed 3.1, "the second step extracts exiting
// opportunities ... through a circular scan around the field of interest";
// docs/aos.md): the arcs of the field's circle that no wall segment or kept
// gateway explains, and the exiting gateway of each arc that is a way out.

#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/aos/aos_scene.h"

namespace hallway {

// An element (wall segment or gateway) clipped to the field, seen from the
// robot as the CCW angular interval [start, start + width].
struct FieldInterval {
  double start = 0.0, width = 0.0;
  Vec2 q_start, q_end;  // clipped ends at the start and end angles
  bool start_on_circle = false, end_on_circle = false;
  Vec2 u;     // the element's unit direction
  Vec2 a, b;  // the element's unclipped ends
  bool wall = false;  // a wall segment (not a gateway)
};

// An arc of the field's circle that no interval covers, with the intervals
// that bound it clockwise and counter-clockwise.
struct UnexplainedArc {
  double start = 0.0, end = 0.0;  // CCW, end > start
  int cw = -1, ccw = -1;          // indices into the intervals
};

// The element a-b clipped to the field as seen from the robot, or nothing
// when it misses the field or the robot stands on it.
void AddFieldInterval(const AosScene& scene, const Vec2& a, const Vec2& b, bool wall, std::vector<FieldInterval>& out);

// The arcs (at least min_exit_arc wide, and with exit_scan_step > 0 holding
// a ray of the sampled scan) that the intervals leave uncovered; sorts the
// intervals by start.
std::vector<UnexplainedArc> UnexplainedArcs(const AosScene& scene, std::vector<FieldInterval>& intervals);

// The exiting gateways of the unexplained arcs, given the kept anchored
// gateways: for each arc, perpendicular to an element bounding it where it
// crosses the circle, the side whose p2 stays nearer the robot; dropped when
// the arc looks into a corner, behind a wall, at a pocket, into space the
// robot does not see, or the way was found already.
std::vector<AosGateway> ExitingGateways(const AosScene& scene, const std::vector<AosGateway>& kept);

}  // namespace hallway
