#pragma once
// What every step of the star's extraction (engine/aos/extract_aos.h) reads:
// the robot, the options and the Psm's wall segments flattened for the inner
// loops, with the geometric questions the steps ask of them ("is this
// direction free at that corner", "what does a gateway ray meet first",
// "where is the first wall along this ray"). Built once per ExtractAos call;
// it holds a reference to the options, which must outlive it.

#include <limits>
#include <optional>
#include <vector>

#include "engine/aos/extract_aos.h"
#include "engine/geometry/psm_ray_caster.h"

namespace hallway {

// A wall segment flattened for the inner loops.
struct AosSegment {
  Vec2 a, b;  // first, second
  Vec2 u;     // unit a -> b
  Vec2 n;     // unit normal into free space
  double len = 0.0;
  EndpointType ta = EndpointType::kDihedral, tb = EndpointType::kDihedral;
  int wall = 0;  // 1-based index of its Wall in the Psm
};

// What a gateway ray meets first (seed 3.1: p2 is where it meets a wall).
struct GatewayRayHit {
  enum class Kind {
    kNone,     // nothing: unobserved space, p2 undetermined
    kValid,    // a wall end or a perpendicular wall within max_gateway_length: p2
    kBlocked,  // an oblique wall first (the gateway would cross it), or a valid one too far
  };
  Kind kind = Kind::kNone;
  double t = 0.0;           // distance along the (unit) ray
  int same_line_wall = -1;  // the wall whose collinear segment the ray reached (an opening's far end)
};

class AosScene {
 public:
  AosScene(const Psm& psm, const Pose2& robot, const AosOptions& options);

  const AosOptions& options() const { return o_; }
  const Vec2& robot() const { return r_; }
  double heading() const { return heading_; }
  const std::vector<AosSegment>& segments() const { return segs_; }

  // Step 1: p lies in the field of interest (the disc of field_radius).
  bool InField(const Vec2& p) const { return (p - r_).squaredNorm() <= o_.field_radius * o_.field_radius; }

  // The narrow-gateway rule (seed 3.1, "too narrow for the robot to pass
  // through"), the one test every gateway with a determined width passes.
  bool TooNarrow(double width) const { return width < o_.robot_width; }

  // True when the unit direction d leaves corner p into free space: it lies
  // in a free sector between the wall segments that end at p (within
  // corner_tolerance), and not along one of them (within
  // perpendicular_tolerance).
  bool FreeDirection(const Vec2& p, const Vec2& d) const;
  // The same without the tolerance: d leaves p into a free sector however
  // close it runs to a wall there (a trajectory along a wall on its free
  // side, step 6; a gateway that close to a wall runs along it).
  bool FreeSector(const Vec2& p, const Vec2& d) const;

  // The first wall the ray p + t d (t > 0, d unit) meets, classified for a
  // gateway: an end within corner_tolerance of the ray's line is met there,
  // whatever the angle (a wall nearly collinear with the ray is met at its
  // end, not crossed a millimetre short of it).
  GatewayRayHit CastGatewayRay(const Vec2& p, const Vec2& d) const;

  // Distance along p + t d (t > corner_tolerance) to the first wall segment;
  // infinity when none.
  double FirstWall(const Vec2& p, const Vec2& d) const;

  // True when x and y both lie on one wall segment (within corner_tolerance).
  bool OnOneSegment(const Vec2& x, const Vec2& y) const;

  // True when the sight line from the robot to q properly crosses a wall.
  bool SightCrossesWall(const Vec2& q) const;

  // The openings of the walls, where a corridor crosses another and the
  // crossing corridor's wall line runs on through it:
  // - the gap between two consecutive segments of one wall, from the end of
  //   the first to the start of the next, where both ends are of full
  //   knowledge (dihedral or occluding) and the gap crosses no other wall
  //   (two walls on one line with solid space between are not an opening);
  // - from a wall end of full knowledge, along its wall's line into free
  //   space, to the first wall met, when what it meets there is an
  //   indefinite endpoint (of the same wall or another) lying on the line
  //   within corner_tolerance (EndMetAlong): the crossing's far corner may
  //   be indefinite (its arm not seen beyond the mouth), but the strip
  //   between the crossing's two cross-sections is the junction's all the
  //   same.
  std::vector<Segment2> WallOpenings() const;

  // The wall endpoint that the ray p + t d (t > corner_tolerance, d unit)
  // meets first, when the first wall it meets is met at an endpoint lying
  // on the ray's line (within corner_tolerance); none when it meets a
  // wall's middle first, starts inside a wall, or meets nothing.
  std::optional<Endpoint> EndMetAlong(const Vec2& p, const Vec2& d) const;

  // |cos| below which a wall is perpendicular to a ray; cos above which a
  // direction runs along a wall; cos of similar_gateway_angle.
  double cos_perpendicular() const { return cos_perp_; }
  double cos_along() const { return cos_along_; }
  double cos_similar() const { return cos_similar_; }

 private:
  bool LeavesIntoFreeSpace(const Vec2& p, const Vec2& d, double cos_along) const;

  const AosOptions& o_;
  Vec2 r_;
  double heading_;
  double cos_perp_, cos_along_, cos_similar_;
  std::vector<AosSegment> segs_;
  PsmRayCaster caster_;
};

}  // namespace hallway
