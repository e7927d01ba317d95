#pragma once
// Step 6 of the star (docs/aos.md): which points the robot reaches within
// its region of free space. A gateway is the boundary that "all trajectories
// that cross it from the side closer to the robot" pass (seed section 3), so
// a gateway bounds the robot's region when a trajectory from the robot
// reaches its near side without crossing a wall or another gateway, not only
// when the robot sees it: the region is not always convex (two narrow arms
// meeting at an acute tip inside a junction hide the next mouth from the
// robot, rare Y seeds 154, 92, 1648).
//
// A trajectory here is the straight line from the robot, or a line that
// bends once, at a wall endpoint in the field of interest that the robot
// sees, going round it through free space: the way in and the way out lie
// in one sector of that corner, between the walls and gateways that end
// there (a gateway hanging on a corner splits its free space). One bend
// round a corner is what a junction region bounded by its mouths needs (the
// tip between two acute arms); more bends let a trajectory slip round the
// ends of crossing corridors' openings under partial knowledge (a sampled
// sequence gave 33 same-direction pairs with unlimited bends, 0 with one).
// Bending only at wall corners, never at a gateway's loose end, keeps an
// undetermined gateway (drawn robot_width long) a boundary. Built once per
// step-6 call; the corners are listed on the first gateway the robot does
// not see directly.

#include <optional>
#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/aos/aos_scene.h"

namespace hallway {

class RegionPaths {
 public:
  // `gateways` are the region's candidate boundaries; both references must
  // outlive this object.
  RegionPaths(const AosScene& scene, const std::vector<AosGateway>& gateways);

  // True when a trajectory from the robot reaches gateway c's centre
  // crossing no wall and no other gateway: in a straight line (RobotSees),
  // or round one wall corner in the field up to the point reach_inset before
  // the centre on the robot's side (so that the way in at a corner c hangs
  // on lies on the robot's side of c).
  bool Reaches(const AosGateway& c) { return Reach(c).has_value(); }

  // The way a trajectory that reaches c's centre crosses it, or none when
  // no trajectory does: c's travel direction (psi_v, away from the robot)
  // when the robot sees the centre or comes round a corner on the robot's
  // side of c's line (or on that line: a corner c hangs on), else the
  // reverse of it when a corner on the other side of the line reaches it.
  // A trajectory crosses a gateway "from the side closer to the robot to
  // the side farther from the robot" (seed section 3); when the robot
  // stands beyond an acute tip, on the far side of the line of a mouth the
  // tip hides, the side the robot stands on is not the side its
  // trajectories come from (rare Y seeds 4507561325404332 and
  // 8125726058407671).
  std::optional<Vec2> Reach(const AosGateway& c);

 private:
  // A wall endpoint in the field, with the directions (angles, sorted) of
  // the walls and gateways that end at it or pass through it. For the end
  // of a single wall the direction behind it (-n) is added, so that a
  // sector never holds both free and solid directions between two free ones.
  struct Corner {
    Vec2 p;
    std::vector<double> spokes;
  };
  // The sector of corner c that direction d lies in, or -1 when d runs
  // along a spoke or does not leave c into free space.
  int Sector(const Corner& c, const Vec2& d) const;
  // True when the segment a -> b properly crosses no wall and no gateway
  // other than `self`, and passes through no wall endpoint (within
  // edge_on_tolerance) on the way.
  bool Clear(const Vec2& a, const Vec2& b, const AosGateway* self) const;
  void Expand();

  const AosScene& scene_;
  const std::vector<AosGateway>& gateways_;
  std::vector<Corner> corners_;
  struct State {
    int corner, sector;
  };
  std::vector<State> reached_;  // the corners the robot sees, and the sector it comes in through
  bool expanded_ = false;
};

}  // namespace hallway
