#pragma once
// The Planar Semantic Model (seed section 2, equations 1 to 3).
//
// M = {G, W_1 .. W_n}: the ground plane G (the world's z = 0 plane; with
// known camera height it has no free parameter, so it is implicit) and
// walls perpendicular to it. A wall is a line (alpha, d) on the ground-plane
// map and an ordered list of disjoint segments, each bounded by two typed
// endpoints.
//
// Ordering (eq. 2): each segment runs from its first to its second endpoint
// "left to right in the canonical view": seen from the free space, facing
// the wall. Equivalently, free space lies on the RIGHT of the direction
// first -> second, and segments are sorted along that direction. All
// segments of one wall run the same way, so one wall bounds free space on
// one side only (two collinear pieces with free space on opposite sides are
// two walls with the same line).

#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/line2.h"

namespace hallway {

enum class EndpointType {
  kDihedral,    // two visible walls meet here; full knowledge of the bound
  kOccluding,   // the wall ends here, seen against what lies behind it
  kIndefinite,  // the furthest point seen; the true bound is unknown
};

struct Endpoint {
  Vec2 p = Vec2::Zero();
  EndpointType type = EndpointType::kIndefinite;
};

struct WallSegment {
  Endpoint first;   // left, seen from free space
  Endpoint second;  // right, seen from free space

  Segment2 segment() const { return {first.p, second.p}; }
  // Unit direction first -> second; free space is on its right.
  Vec2 direction() const { return (second.p - first.p).normalized(); }
  // Unit normal pointing into free space.
  Vec2 free_normal() const { return -Perp(direction()); }
  double length() const { return (second.p - first.p).norm(); }
};

struct Wall {
  int id = 0;  // unique within a Psm; stable across frames where possible
  Line2 line;  // (alpha, d)
  std::vector<WallSegment> segments;
};

struct Psm {
  std::vector<Wall> walls;

  const Wall* FindWall(int id) const;
  std::size_t SegmentCount() const;
};

// Tolerances of the validity check.
struct PsmValidationOptions {
  // An endpoint may lie this far (metres) from its wall's line.
  double on_line_tolerance = 1e-6;
  // Segments must be at least this long, and gaps between consecutive
  // segments of a wall at least this wide (metres).
  double min_length = 1e-6;
};

// Checks the invariants of eq. 1 to 3: alpha in (-pi/2, pi/2], finite
// numbers, unique wall ids, endpoints on the wall line, all segments of a wall
// running one way, sorted along it and disjoint. On failure returns the
// message naming the field, e.g. "walls[1].segments[0].second: 0.2 m off the
// wall line".
std::optional<std::string> ValidatePsm(const Psm& psm, const PsmValidationOptions& options = {});

// Builds a wall from segments by fitting (alpha, d) to their endpoints and
// projecting the endpoints onto the line; sorts the segments along the wall.
// Precondition: the segments are (nearly) collinear and run the same way.
Wall MakeWall(int id, std::vector<WallSegment> segments);

// The same model under a rigid motion of the map.
Psm Transform(const Psm& psm, const Rigid2& T_new_old);
// The model mirrored in the x axis (y -> -y). Mirroring reverses
// orientation, so each segment's endpoints are swapped to keep free space on
// the right.
Psm MirrorY(const Psm& psm);

const char* ToString(EndpointType type);
std::optional<EndpointType> EndpointTypeFromString(std::string_view name);

}  // namespace hallway
