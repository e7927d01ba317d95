#pragma once
// Extracting the Action Opportunity Star from a Planar Semantic Model (seed
// section 3): gateways anchored at PSM endpoints, exiting opportunities from
// a circular scan of the field of interest, then paths by the similarity of
// eq. 6. ExtractAos is a pure function of (psm, robot, options).
//
// Frames: psm and robot are both on the world map; the returned gateways are
// on the world map too (psi is a world angle). The robot's heading does not
// change the star: the AOS is a property of the position in the model.

#include <string>

#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

struct AosOptions {
  // Radius (m) of the circular field of interest around the robot. Gateways
  // anchored outside it are dropped and the exiting scan runs on its circle.
  // 4 m sees a whole junction of our corridors (1.5 - 3 m wide) from its
  // centre while the corridor between two junctions (>= 10 m apart) lies
  // beyond it: there the robot is "in the middle of a long corridor".
  double field_radius = 4.0;

  // The robot's width (m): gateways narrower than this are not passable.
  double robot_width = 0.6;

  // Two gateways are "too similar" when their travel directions differ by
  // less than this (rad) AND their lines lie closer than
  // similar_gateway_offset (m) along psi AND they overlap along the gateway
  // line. The later-found (or the one with an undetermined p2) is removed.
  double similar_gateway_angle = 0.35;
  double similar_gateway_offset = 0.75;

  // Angular resolution (rad) of the circular scan that finds exiting
  // opportunities; 1 degree resolves a 0.6 m opening at the 4 m circle
  // (about 8 samples) while keeping the scan cheap.
  double exit_scan_step = 0.0174532925199432957;

  // Minimum angular width (rad) of an unexplained arc of the scan that makes
  // an exiting opportunity; narrower arcs are slivers between explained rays.
  double min_exit_arc = 0.06;

  // Paths (eq. 6): opportunity j is a candidate continuation of i when the
  // similarity s_ij >= path_similarity_threshold; two opportunities share a
  // path only when each is the other's single candidate.
  double path_similarity_threshold = 0.5;

  // Geometric tolerance (m) for "on a wall", "touching" and coincident points.
  double epsilon = 1e-6;

  bool IsValid(std::string* why) const;
};

// The star at the robot's position in the model (seed section 3). Throws
// InputError when options are invalid; the psm is assumed valid (ValidatePsm).
Aos ExtractAos(const Psm& psm, const Pose2& robot, const AosOptions& options = {});

}  // namespace hallway
