#pragma once
// Hand-made boundary evidence for the hypotheses' unit tests.

#include "engine/vision/boundary_evidence.h"

namespace hallway::testing_scenes {

// The boundary y = y from x = x0 to x1 seen from the camera at the origin
// (free space below it).
inline BoundaryCandidate Candidate(double y, double x0, double x1) {
  BoundaryCandidate c;
  c.map = {{x0, y}, {x1, y}};
  c.range = y;
  c.metres_per_pixel = 0.01;
  return c;
}

}  // namespace hallway::testing_scenes
