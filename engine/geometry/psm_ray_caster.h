#pragma once
// One caster of rays against the walls of a Psm, for everything that asks
// "what does this ray meet first": the truth's visibility, the AOS's
// gateway rays and the engine's track likelihood.
//
//  - On the map: the first wall segment along p + t dir (t > min_t).
//  - In an image: which surface (ground, a wall, nothing) the pixel (u, v)
//    of a camera at T_world_camera sees under the model, and where. Walls
//    are vertical planes of unbounded height (the Psm has no ceiling), the
//    ground is z = 0.
//
// The caster copies the segments once; each Cast is linear in their number
// (a Psm of a local scene holds tens of segments).

#include <limits>
#include <optional>
#include <vector>

#include "engine/geometry/camera.h"
#include "engine/geometry/line2.h"
#include "engine/model/psm.h"

namespace hallway {

// The first wall segment met by a map ray.
struct MapRayHit {
  int wall = -1;     // index into psm.walls
  int segment = -1;  // index into psm.walls[wall].segments
  double t = 0.0;    // ray parameter of the hit (the distance for a unit dir)
  Vec2 p = Vec2::Zero();
  double s = 0.0;    // distance of p along the segment from its first endpoint
};

// What a pixel sees under a Psm.
struct PixelSurface {
  enum class Kind { kNothing, kGround, kWall };
  Kind kind = Kind::kNothing;
  int wall = -1;                // index into psm.walls (kWall)
  Vec3 p_world = Vec3::Zero();  // the point seen (kGround, kWall)
  double range = 0.0;           // distance on the map from the camera to p_world
};

class PsmRayCaster {
 public:
  explicit PsmRayCaster(const Psm& psm);

  // The first segment hit by origin + t dir with min_t < t <= max_t
  // (dir need not be unit; t is in units of |dir|), or nullopt.
  std::optional<MapRayHit> Cast(const Vec2& origin, const Vec2& dir, double min_t = 1e-9,
                                double max_t = std::numeric_limits<double>::infinity()) const;

  // The surface seen through image point (u, v) (pixel centres at col + 0.5)
  // by a camera above the ground. Walls end nothing upward, so a ray rising
  // towards a wall meets it at any height; callers that know better cap it.
  PixelSurface SurfaceAt(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv) const;

  std::size_t size() const { return items_.size(); }

 private:
  struct Item {
    int wall = 0;
    int segment = 0;
    Segment2 seg;
  };
  std::vector<Item> items_;
};

}  // namespace hallway
