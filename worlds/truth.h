#pragma once
// The complete-knowledge Psm of a free space, derived from its boundary and
// never hand-entered: each boundary edge lies on a wall line; collinear edges
// with free space on the same side share one Wall (the two sides of a side
// opening are one wall with two segments); an endpoint is dihedral where two
// walls meet and occluding at a free wall end.

#include "worlds/world.h"

namespace hallway {

struct TruthOptions {
  // Boundary edges whose lines differ by less than this are one wall
  // (radians and metres).
  double collinear_angle = 1e-6;
  double collinear_offset = 1e-6;
  bool IsValid(std::string* why) const;
  bool operator==(const TruthOptions&) const = default;
};

Psm DerivePsm(const FloorPlan& free_space, const TruthOptions& options = {});

}  // namespace hallway
