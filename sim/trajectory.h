#pragma once
// A trajectory: the robot's exact poses over time along a Route, sampled at
// a frame rate. Straight runs follow corridor centrelines (node to node);
// turns through junctions are circular arcs tangent to both corridors; a
// U-turn (a route that goes back the way it came) is a rotation in place,
// at a dead end stopped short of the end wall by `end_clearance`. Speed
// ramps up and down with a bounded acceleration (from rest at the start,
// to rest before U-turns and at the end) and is limited on arcs so that the
// yaw rate never exceeds `turn_rate`.

#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/geometry/pose2.h"
#include "sim/route.h"
#include "worlds/world.h"

namespace hallway {

struct TrajectoryOptions {
  // Frames per second of the sampled sequence.
  double fps = 10.0;
  // Cruise speed on straight runs (m/s); 0.08 m per frame at 10 fps.
  double speed = 0.8;
  // Largest yaw rate (rad/s), on arcs and U-turns; 0.06 rad per frame at 10 fps.
  double turn_rate = 0.6;
  // Acceleration and deceleration (m/s^2) at starts and stops.
  double acceleration = 0.5;
  // Radius of the arc through a junction turn (m); shrunk where corridors are short.
  double turn_radius = 1.0;
  // Distance (m) kept from a dead-end node's centre where the route starts,
  // ends or turns around (the node sits on the end wall).
  double end_clearance = 1.0;
  // Every pose must be at least this far (m) from the free-space boundary.
  double margin = 0.25;
  // Upper bound on the number of frames (0: the whole route).
  int max_frames = 0;

  bool IsValid(std::string* why) const;
  bool operator==(const TrajectoryOptions&) const = default;
};

struct TimedPose {
  double t = 0.0;  // seconds from the start
  Pose2 pose;      // T_world_robot
  int leg = 0;     // index i of the route leg nodes[i] -> nodes[i+1]
};

class Trajectory {
 public:
  Trajectory() = default;
  // `dense`: poses finely spaced along the path, strictly increasing in t.
  Trajectory(std::vector<TimedPose> dense, double fps, int max_frames);

  // The frames: poses at t = k / fps.
  const std::vector<TimedPose>& frames() const { return frames_; }
  // The fine samples the frames were interpolated from.
  const std::vector<TimedPose>& dense() const { return dense_; }
  double duration() const { return dense_.empty() ? 0.0 : dense_.back().t; }
  double fps() const { return fps_; }
  // The pose at any time in [0, duration] (clamped), interpolated (for
  // motion blur's sub-frame poses).
  Pose2 PoseAt(double t) const;

 private:
  std::vector<TimedPose> dense_;
  std::vector<TimedPose> frames_;
  double fps_ = 10.0;
};

// A route no trajectory can drive keeping the margin (a corridor narrower
// than twice the margin, or a turn whose tightest arc comes closer).
class NoRouteError : public InputError {
 public:
  using InputError::InputError;
};

// Plans the trajectory of `route` over `graph`. Each turn is an arc of
// `turn_radius`, or where that would come closer than the margin to the
// inner corner of the junction, the largest arc that keeps it (fitted to the
// free space the graph describes). Throws InputError for invalid options or
// route, NoRouteError when no trajectory keeps the margin, in one line:
// "route 0,1,2: no route keeps the margin through node 1: the tightest turn
// passes 0.21 m from a wall (margin 0.25 m)".
Trajectory PlanTrajectory(const LayoutGraph& graph, const Route& route, const TrajectoryOptions& options);

// "0.21 m from a wall (margin 0.25 m)": two decimals, more where two would
// print a clearance below the margin as equal to it.
std::string ClearanceText(double clearance, double margin);

// Where a trajectory first comes closer than `margin` to the free space's
// boundary (or leaves it): the dense sample's time, leg and place, and the
// message CheckInFreeSpace throws.
struct FreeSpaceViolation {
  double t = 0.0;
  int leg = 0;
  Vec2 p = Vec2::Zero();
  bool inside = true;     // false: outside the free space
  double distance = 0.0;  // to the boundary (0 when outside)
  std::string message;    // "route 0,1,2: leg 1 -> 2 leaves free space at ..."
};
std::optional<FreeSpaceViolation> FindFreeSpaceViolation(const Trajectory& trajectory, const FloorPlan& free_space, const Route& route,
                                                         double margin);

// Throws InputError unless every pose of the trajectory lies in free space
// at least `margin` from its boundary; the message names the route leg and
// the place, e.g. "route 0,1,2: leg 1 -> 2 leaves free space at (3.10, 0.95):
// 0.05 m from a wall (margin 0.25 m)".
void CheckInFreeSpace(const Trajectory& trajectory, const FloorPlan& free_space, const Route& route, double margin);

}  // namespace hallway
