#pragma once
// Steps 2 - 4 of the star (seed 3.1, docs/aos.md): the gateways anchored at
// the Psm's endpoints in the field, each with its far end p2 and its type.
//
//  2. At each endpoint, the directions across its wall and (at an occluding
//     or indefinite end) past its end along the wall line that leave the
//     corner into free space; plus frontiers between indefinite endpoints
//     of different walls that face each other across free space.
//  3. p2 where the gateway ray first meets a wall end or a perpendicular
//     wall (past the end: only the far end of an opening of the same wall);
//     an oblique wall first drops the gateway; nothing met leaves p2
//     undetermined. Gateways narrower than the robot are dropped.
//  4. The type from the anchor, p2 and the robot's side.

#include <optional>
#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/aos/aos_scene.h"

namespace hallway {

// Where a gateway is tried: the endpoint p of a wall, its type, the
// direction d to try, the direction e along its segment away from p and the
// wall's free normal n_wall; along_line for "past the end" (d = -e).
struct GatewayAnchor {
  Vec2 p;
  EndpointType type;
  Vec2 d, e, n_wall;
  bool along_line;
  int wall;  // AosSegment::wall
};

// Steps 2 and 3 for one anchor and direction: the gateway, untyped (type
// left kObserved, p1 the anchor), or nullopt when the direction is not free,
// the ray is blocked, a past-the-end ray finds no opening of its wall, or
// the gateway is too narrow.
std::optional<AosGateway> AnchoredGateway(const AosScene& scene, const GatewayAnchor& anchor);

// Step 2's extension of the seed: the frontier between two indefinite
// endpoints of different walls, at least one in the field, that face each
// other across free space with both walls on one side of the line between
// them (at least one by frontier_min_side), and no endpoint of full
// knowledge in the field on the other side within the frontier's span
// (there that side is observed): the gateway of an unobserved gap, untyped,
// p1 -> p2 oriented with the observed side on the right.
std::vector<AosGateway> FrontierGateways(const AosScene& scene);

// Step 4: the type (seed 3.1). Full knowledge (dihedral or occluding
// anchor): observed when p2 is determined, else partially observed.
// Indefinite anchor: potential when the robot's side is the observed one,
// beginning otherwise, and p1 -> p2 ordered with the observed side on the
// right (when p2 is determined). The robot's side is the near side, behind
// the travel direction psi_v: where the robot stands, for a gateway it
// sees, and where its trajectories come from, for one it reaches round a
// corner on the far side of the gateway's line (step 6 re-types those).
void TypeGateway(AosGateway& gateway);

// Steps 2 - 4: every anchored and frontier gateway, typed, in a fixed order
// (by segment, end, across before past the end; then the frontiers).
std::vector<AosGateway> AnchoredGateways(const AosScene& scene);

}  // namespace hallway
