#pragma once
// Which pieces of the truth walls one camera frame sees, by ray casting on
// the ground-plane map against the complete-knowledge Psm.
//
// For every image column u (at u = 0, 1, ..., width, so the image's edges
// are sampled too) the column's ray is cast on the map from the camera's
// ground position in the horizontal direction of that column
// (ColumnDirection, engine/geometry/vision_cone.h). The
// first wall segment it hits is observed at the hit point p when
//  - the ground-wall boundary at p (the point (p, z = 0)) projects inside
//    the image (so walls whose bottom falls below the lower edge are not
//    seen: at 1 m height without tilt the ground shows from about 2.8 m),
//  - p is within `max_range` of the camera on the map.
// Occlusion is exact: only the first hit counts. Between neighbouring
// columns whose state (segment hit, observed) differs, the transition is
// found by bisection on u, so observed pieces end where seeing really stops
// (a corner, an occluding edge, the range, the image border).
//
// Each observed piece carries, for each of its two ends, whether the ray
// just beyond it passed BEHIND that end (nothing hit, or a hit farther
// away): the end was seen against what lies behind it. That is the
// evidence for an occluding endpoint (see sim/knowledge.h).

#include <string>
#include <vector>

#include "engine/geometry/camera.h"
#include "engine/geometry/psm_ray_caster.h"
#include "engine/model/psm.h"

namespace hallway {

struct VisibilityOptions {
  // Largest distance (m, on the map from the camera) at which a wall is observed.
  double max_range = 10.0;
  // Bisection steps that locate a transition between two columns (2^-n px).
  int bisection_steps = 24;
  bool IsValid(std::string* why) const;
  bool operator==(const VisibilityOptions&) const = default;
};

// The segments of a complete-knowledge Psm, flattened, with their corner
// partners: partner[k] is the index of the other segment whose endpoint
// coincides with this segment's end k (0 first, 1 second), or -1.
struct TruthSegments {
  struct Item {
    std::size_t wall = 0;     // index into psm.walls
    std::size_t segment = 0;  // index into psm.walls[wall].segments
    Segment2 seg;             // first -> second
    double length = 0.0;
    EndpointType type[2] = {EndpointType::kIndefinite, EndpointType::kIndefinite};
    int partner[2] = {-1, -1};
    int partner_end[2] = {0, 0};
  };
  // Throws InputError when `truth` is not a valid Psm (ValidatePsm).
  explicit TruthSegments(const Psm& truth, double corner_tolerance = 1e-6);
  const Psm& psm() const { return psm_; }
  // The map rays of the frames are cast against the same segments.
  const PsmRayCaster& caster() const { return caster_; }
  // The index into `items` of psm.walls[wall].segments[segment].
  int ItemIndex(int wall, int segment) const { return wall_first_item_[static_cast<std::size_t>(wall)] + segment; }
  std::vector<Item> items;

 private:
  Psm psm_;
  PsmRayCaster caster_;
  std::vector<int> wall_first_item_;
};

// An observed piece of truth segment `item`: [s0, s1] metres from its
// first endpoint (s0 < s1); behind[k]: end k was seen against what lies
// behind it.
struct ObservedPiece {
  int item = 0;
  double s0 = 0.0;
  double s1 = 0.0;
  bool behind[2] = {false, false};
};

// The pieces seen by one frame.
std::vector<ObservedPiece> ObserveFrame(const TruthSegments& truth, const PinholeIntrinsics& K, const Isometry3& T_world_camera,
                                        const VisibilityOptions& options);

}  // namespace hallway
