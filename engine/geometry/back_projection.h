#pragma once
// Back-projection of image points onto the planes of the PSM, for a camera
// whose pose is known (T_world_camera, world z up, ground z = 0).
//
// The ray through image point uv is r_world = R_world_camera K^-1 (u, v, 1),
// from the camera centre c. It meets the ground at c + lambda r with
// lambda = -c.z / r.z, when it descends (r.z < 0): the image's ground part
// lies below the horizon, the image of the ground's line at infinity.

#include <optional>

#include "engine/geometry/camera.h"
#include "engine/geometry/line2.h"

namespace hallway {

// The ground point (x, y) seen through uv, or nullopt when the ray does not
// descend by at least min_slope (rise over horizontal run; rays near the
// horizon meet the ground too far away to be of use).
std::optional<Vec2> BackProjectToGround(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv,
                                        double min_slope = 1e-6);

// The point on the vertical plane above `wall` seen through uv, or nullopt
// when the ray is parallel to the plane or meets it behind the camera.
std::optional<Vec3> BackProjectToWall(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv, const Line2& wall);

// The slope (rise over horizontal run) of the ray through uv: < 0 below the horizon.
double RaySlope(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv);

// The unit image direction in which the world's vertical runs at uv (the
// direction towards the vertical vanishing point, pointing down the image),
// so that vertical scene edges can be told from the rest.
Vec2 ImageVerticalAt(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv);

// Projects a world point; nullopt when it is not in front of the camera.
std::optional<Vec2> ProjectWorld(const PinholeIntrinsics& K, const Isometry3& T_camera_world, const Vec3& p_world);

}  // namespace hallway
