#pragma once
// The Action Opportunity Star (seed section 3, equations 4 and 5).
//
// S = {A_1 .. A_k}, circularly ordered counter-clockwise by the travel
// direction psi of their gateways. A_i = <pi_i, rho_i, tau_i, g_i>: the path
// it is on, the direction along that path, its type, and its gateway.
//
// Place or path: the robot is ON A PATH when the star holds exactly two
// navigable opportunities (observed, partially observed, potential,
// beginning or exiting), both on one path in opposite directions, and
// nothing else; otherwise it is AT A PLACE. Unnavigable opportunities are
// not navigable, so a dead end (one navigable opportunity plus the
// unnavigable one opposite) is a place: the end of a path.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/geometry/pose2.h"

namespace hallway {

enum class OpportunityType {
  kObserved,           // navigable, both gateway ends determined
  kPartiallyObserved,  // navigable, one gateway end undetermined
  kUnnavigable,        // the opposite side of a path with one opportunity
  kPotential,          // leads into unobserved space; navigability unknown
  kBeginning,          // leads from unobserved into observed space (start of an episode)
  kExiting,            // leads out of the field of interest
};

// A gateway: the segment p1 -> p2 that trajectories of an opportunity cross,
// from the robot's side to the far side. p2 is undetermined when no wall
// bounds it (partially observed opportunities). psi is the unit normal of
// the gateway line pointing away from the robot, as an angle CCW from +x.
struct Gateway {
  Vec2 p1 = Vec2::Zero();
  std::optional<Vec2> p2;
  double psi = 0.0;  // (-pi, pi]
};

enum class PathDirection { kPlus, kMinus };

struct Opportunity {
  int path = 0;  // 0 .. paths-1
  PathDirection direction = PathDirection::kPlus;
  OpportunityType type = OpportunityType::kObserved;
  Gateway gateway;
};

struct Aos {
  std::vector<Opportunity> opportunities;  // counter-clockwise by gateway.psi
  int paths = 0;

  // True when the robot is at a place (see the header comment).
  bool AtPlace() const;
};

bool IsNavigable(OpportunityType type);
PathDirection Opposite(PathDirection d);

const char* ToString(OpportunityType type);
std::optional<OpportunityType> OpportunityTypeFromString(std::string_view name);
const char* ToString(PathDirection d);  // "+" or "-"

}  // namespace hallway
