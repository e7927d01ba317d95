#pragma once
// Checks of a star against the knowledge it was extracted from (issue 11),
// counted rather than asserted so that one sweep can report every kind:
//  - wall_crossings: a navigable gateway with both ends that properly crosses
//    an observed wall segment (a gateway lies in free space);
//  - unreached: a navigable gateway whose centre the robot does not reach
//    through the free space the knowledge allows (ReachedThroughFreeSpace:
//    in sight or round wall corners, crossing no observed wall and never
//    passing behind one at its end): an exiting gateway in solid space
//    behind a wall that has been observed. Reached, not seen: a junction
//    region need not be convex (an acute tip between two narrow arms hides
//    the next mouth, which still bounds the robot's region);
//  - duplicates: two navigable opportunities on different paths whose
//    directions are within 1 degree and whose gateways come within 0.5 m:
//    one way through one gap given twice;
//  - same_direction: two navigable opportunities on different paths within
//    1 degree of each other, however far apart, that are not two openings
//    side by side (an observed wall between the points 1 m beyond each
//    gateway along psi: two parallel openings separated by a wall rightly
//    point the same way). Otherwise they lead the same way through one gap,
//    crossed twice in series or found twice.
#include <string>

#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway::aos_testing {

struct GapViolations {
  long wall_crossings = 0;
  long unreached = 0;
  long duplicates = 0;
  long same_direction = 0;
  std::string first;       // a description of the first violation (not same_direction)
  std::string first_same;  // and of the first same_direction pair
  long Properties() const { return wall_crossings + unreached + duplicates + same_direction; }
  void Add(const GapViolations& o);
};

GapViolations CheckGaps(const Psm& knowledge, const Pose2& robot, const Aos& aos);

}  // namespace hallway::aos_testing
