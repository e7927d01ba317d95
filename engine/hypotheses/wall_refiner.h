#pragma once
// Quantitative refinement of one wall by the tracks (the seed's "walls
// refined quantitatively"): the wall is moved along its normal and turned
// about the middle of its segments to where the tracked points' motion is
// best explained (the track log-likelihood of track_likelihood.h, the other
// walls held), by a grid over a bounded neighbourhood of where it is, then a
// pattern search that halves its steps around the best.
//
// The boundary fit (boundary_map.h) places a wall to millimetres where its
// foot is seen near; the tracks can place it where the foot is seen far,
// hidden, or misread (the top of a baseboard taken for the foot).

#include <string>
#include <vector>

#include "engine/hypotheses/track_likelihood.h"

namespace hallway {

struct RefinerOptions {
  // Searched either side of the wall's line: along its normal (m) and turned (rad).
  double max_shift = 0.4;
  double max_turn = 0.04;
  // The grid's steps, and the pattern search's last step (m; turns scale with it).
  double shift_step = 0.02;
  double turn_step = 0.01;
  double min_shift_step = 0.0025;
  bool IsValid(std::string* why) const;
};

struct RefinedWall {
  Psm psm;             // the input with the wall moved
  double shift = 0.0;  // m along the wall's free normal (> 0: into free space)
  double turn = 0.0;   // rad, counter-clockwise
  double gain = 0.0;   // log-likelihood gained over the wall as it was
};

// `psm` with wall `wall` (an index) moved to where `pairs` (one set per
// frame of a window) are best explained. The wall's endpoints are carried
// onto its new line (perpendicularly); nothing else changes.
RefinedWall RefineWall(const Psm& psm, std::size_t wall, const PinholeIntrinsics& K, const std::vector<TrackPairs>& pairs,
                       const LikelihoodOptions& likelihood = {}, const RefinerOptions& options = {});

// Wall `wall` of `psm` moved by `shift` along its free normal and turned by
// `turn` about the middle of its endpoints.
Psm MoveWall(const Psm& psm, std::size_t wall, double shift, double turn);

}  // namespace hallway
