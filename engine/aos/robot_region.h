#pragma once
// Step 6 of the star (docs/aos.md): gateways bound regions of free space,
// and the star describes the region the robot is in (seed figure 2). Two
// gateways that cross cannot both be boundaries; of the rest, those the
// robot reaches without crossing a wall or another gateway are the boundary
// of its region.

#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/aos/aos_scene.h"

namespace hallway {

// True when the sight line from the robot to q properly crosses no wall
// segment and no gateway of `gateways` other than `self`.
bool RobotSees(const AosScene& scene, const std::vector<AosGateway>& gateways, const Vec2& q, const AosGateway* self);

// Greedily by length (determined first, ties in order), drops every gateway
// that properly crosses one already kept: the longer one is a ray along a
// corridor or a slanted cut through a junction.
void RemoveCrossingGateways(const AosScene& scene, std::vector<AosGateway>& gateways);

// Keeps the gateways whose centre the robot reaches (RegionPaths: in a
// straight line, or round wall corners, crossing no wall and no other of
// them) and that it does not see edge-on (the robot within
// edge_on_tolerance of the gateway's line, past its end, seeing that end:
// the sight line only grazes the corner the gateway hangs on). A gateway
// whose trajectories all come round a corner on the far side of its line
// from the robot (the robot beyond an acute tip, across the line of the
// mouth the tip hides) travels the way they cross it, and is typed from
// that side (RegionPaths::Reach, TypeGateway).
void KeepRobotRegion(const AosScene& scene, std::vector<AosGateway>& gateways);

// Drops an undetermined gateway when straight ahead of it (from its centre
// along its travel direction) another gateway of similar direction (within
// similar_gateway_angle) lies before any wall: one way crossed twice in
// series, where the passage's far side is not seen and then where it is (a
// corner's partly observed cross-section before an arm's mouth), or at two
// indefinite ends along one unobserved arm.
void RemoveWaysInSeries(const AosScene& scene, std::vector<AosGateway>& gateways);

}  // namespace hallway
