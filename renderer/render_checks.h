#pragma once
// Input checks shared by both backends: a world must have a consistent,
// non-empty mesh, and a camera must have valid intrinsics, a finite rigid
// pose, and its centre inside the world's free space, between the ground and
// the ceiling, not within kMinWallClearance of a wall. Each throws
// InputError naming what is wrong.

#include "engine/geometry/camera.h"
#include "worlds/world.h"

namespace hallway::render_detail {

// The camera centre must be at least this far (metres) from every wall, the
// ground and the ceiling (a camera "inside a wall" fails this).
inline constexpr double kMinWallClearance = 0.02;

// Where a camera may stand: the part of a World the per-view checks need (a
// renderer keeps this rather than a World with its mesh left out).
struct CameraSpace {
  FloorPlan free_space;
  double ceiling_height = 0.0;  // metres
  static CameraSpace Of(const World& world) { return {world.free_space, world.spec.ceiling_height}; }
};

void CheckWorldForRendering(const World& world);
void CheckCamera(const CameraSpace& space, const PinholeIntrinsics& K, const Isometry3& T_world_camera);

}  // namespace hallway::render_detail
