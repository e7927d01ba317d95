#pragma once
// The Psm a perfect observer holds after a sequence of frames: the pieces
// of the truth walls seen so far (sim/visibility.h), accumulated over
// frames, with endpoints typed as section 2 of the seed defines them.
//
// Each knowledge segment is an observed interval of one truth segment
// (overlapping intervals merge). Its ends are typed:
//  - an end that is not at the true segment's end is INDEFINITE: seeing
//    stopped there (occlusion, the image border, the range, the image's
//    lower edge);
//  - at a true corner (truth endpoint dihedral) it is DIHEDRAL once the
//    other wall at that corner has also been observed up to the corner;
//    OCCLUDING if only this wall reaches the corner and, in some frame, the
//    ray just past the corner went on behind it (the wall's end was seen
//    against what lies behind it: the convex corner of a side opening seen
//    from the main corridor); INDEFINITE otherwise (the corner reached only
//    at the image border);
//  - at a true free end (truth endpoint occluding) it is OCCLUDING.
// Positions are exact: reached ends are the truth endpoints, other ends lie
// on the truth wall. Wall ids and lines are those of the truth.

#include <array>
#include <string>
#include <vector>

#include "sim/visibility.h"

namespace hallway {

struct KnowledgeOptions {
  // An observed interval within this distance (m) of a true endpoint reaches it.
  double endpoint_snap = 1e-3;
  // Observed intervals closer than this (m) merge into one.
  double merge_gap = 1e-3;
  // Knowledge segments shorter than this (m) are left out of the Psm.
  double min_length = 0.05;
  bool IsValid(std::string* why) const;
  bool operator==(const KnowledgeOptions&) const = default;
};

class KnowledgeAccumulator {
 public:
  KnowledgeAccumulator(const Psm& truth, const KnowledgeOptions& options = {});

  // Adds one frame's observations.
  void Add(const std::vector<ObservedPiece>& pieces);
  // Casts one frame (ObserveFrame) and adds it.
  void Observe(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const VisibilityOptions& visibility);

  // The knowledge Psm after the frames added so far.
  Psm KnowledgePsm() const;

  struct Interval {
    double lo = 0.0;
    double hi = 0.0;
  };
  // Observed intervals of truth segment `item` (see TruthSegments), sorted.
  const std::vector<Interval>& Observed(std::size_t item) const { return observed_[item]; }
  const TruthSegments& truth() const { return truth_; }
  // Total observed wall length (m).
  double ObservedLength() const;
  // Truth walls with at least one knowledge segment.
  int ObservedWallCount() const;

 private:
  bool Reaches(std::size_t item, int end) const;
  EndpointType TypeAt(std::size_t item, int end, double s) const;

  TruthSegments truth_;
  KnowledgeOptions options_;
  std::vector<std::vector<Interval>> observed_;
  std::vector<std::array<bool, 2>> behind_;  // an end seen against what lies behind it
};

}  // namespace hallway
