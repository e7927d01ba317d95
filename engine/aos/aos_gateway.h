#pragma once
// A gateway while the star is being built (seed 3.1): its ends, its travel
// direction, its type and what it was anchored at. The steps of
// engine/aos/extract_aos.h make, type, compare and drop these; the last one
// turns the survivors into the star's opportunities.

#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

struct AosGateway {
  Vec2 p1 = Vec2::Zero(), p2 = Vec2::Zero();
  bool has_p2 = false;
  Vec2 g = Vec2::Zero();      // unit p1 -> p2 (or the ray when p2 is undetermined)
  Vec2 psi_v = Vec2::Zero();  // unit travel direction, away from the robot
  OpportunityType type = OpportunityType::kObserved;
  bool full_knowledge = true;  // anchored at a dihedral or occluding endpoint
  bool across = true;          // across its anchor's wall (not past its end)
  double length = 0.0;         // |p2 - p1| or 0
  int path = -1;               // step 8

  // For typing (step 4): the anchor's endpoint type and point, and for a
  // gateway at an indefinite endpoint the normal that points into the
  // observed side of its line.
  EndpointType anchor_type = EndpointType::kDihedral;
  Vec2 anchor = Vec2::Zero();
  Vec2 observed_normal = Vec2::Zero();

  // The point that stands for the gateway (its centre; for an undetermined
  // gateway a point `nominal` / 2 past p1 along it).
  Vec2 Centre(double nominal) const { return has_p2 ? Vec2(0.5 * (p1 + p2)) : Vec2(p1 + 0.5 * nominal * g); }
  // p2, or the point `nominal` past p1 along it.
  Vec2 FarEnd(double nominal) const { return has_p2 ? p2 : Vec2(p1 + nominal * g); }
};

// The travel direction of a gateway along g: its normal, turned to point
// away from the robot r as seen from the gateway's centre.
inline Vec2 TravelDirection(const AosGateway& c, const Vec2& r, double nominal) {
  Vec2 psi_v = Perp(c.g);
  if ((c.Centre(nominal) - r).dot(psi_v) < 0) psi_v = -psi_v;
  return psi_v;
}

}  // namespace hallway
