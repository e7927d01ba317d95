#pragma once
// The scoring region of a frame (the seed's footnote 2: "the geometric
// structure within 4 meters of the vision cone"). Our reading: the vision
// cone is the camera's horizontal field of view on the map, a circular
// sector from the camera's ground position between the directions of the
// image's left and right borders, out to the visibility range (VisionCone,
// engine/geometry/vision_cone.h); the region
// is that sector dilated by `margin` (a Minkowski sum with a disk, as a
// convex polygon). Occlusion does not shrink it: structure hidden behind a
// near wall but within the cone still counts (the truth Psm simply has
// nothing there that has not been seen).

#include <string>
#include <vector>

#include "engine/geometry/camera.h"

namespace hallway {

struct RegionOptions {
  // Dilation of the vision cone (m), 4 m after the seed.
  double margin = 4.0;
  // Points on the cone's far arc.
  int arc_points = 9;
  // Points on each dilation circle.
  int circle_points = 32;
  bool IsValid(std::string* why) const;
  bool operator==(const RegionOptions&) const = default;
};

// The scoring region: a convex polygon, counter-clockwise.
std::vector<Vec2> ScoringRegion(const PinholeIntrinsics& K, const Isometry3& T_world_camera, double range, const RegionOptions& options = {});

}  // namespace hallway
