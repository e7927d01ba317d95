#pragma once
// The camera's horizontal field of view on the ground-plane map.
//
// ColumnDirection(K, T_world_camera, u) is the map direction of image column
// u: the direction of the ray through (u, v) at the row v where that ray is
// level (exact for an untilted camera; for a tilted one the level ray of
// the column). VisionCone samples the cone those directions sweep, from the
// image's left border (u = 0) to its right border (u = width).

#include <vector>

#include "engine/geometry/camera.h"

namespace hallway {

// The horizontal map direction (unit) of image column u.
Vec2 ColumnDirection(const PinholeIntrinsics& K, const Isometry3& T_world_camera, double u);

// The vision cone as a polygon: the camera's ground position, then
// `arc_points` (>= 2) points at `range` from it on the arc from the image's
// left border direction to its right border.
std::vector<Vec2> VisionCone(const PinholeIntrinsics& K, const Isometry3& T_world_camera, double range, int arc_points);

}  // namespace hallway
