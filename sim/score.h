#pragma once
// Scoring an estimated Psm and Aos against the per-frame truth.
//
// PSM correct at a frame: both models are clipped to the frame's scoring
// region (sim/region.h); pieces shorter than `endpoint_tolerance` inside it
// are ignored. Then every truth wall must match exactly one estimated wall
// and vice versa: the same free side, the angle between their lines within
// `angle_tolerance`, the estimated line within `offset_tolerance` of the
// middle of the truth wall's clipped extent. Matched walls must have the
// same number of segments, each endpoint within `endpoint_tolerance` of its
// counterpart and of the same type (types are not compared at ends cut by
// the region, since those are artefacts of clipping).
//
// AOS correct: the same number of opportunities, and a rotation of the
// estimated (counter-clockwise) list under which every opportunity has the
// same type, a direction psi within `psi_tolerance`, and the same path
// pairing (ties within `psi_tie` ordered by type in both stars first) (two opportunities share a path in one star exactly when they do
// in the other, and then with opposite directions in both; path numbers
// and the +/- naming are free).

#include <string>
#include <vector>

#include "engine/core/json_reader.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

struct ScoreOptions {
  // Largest angle (rad) between matched wall lines: 5 degrees.
  double angle_tolerance = 5.0 * 3.14159265358979323846 / 180.0;
  // Largest offset (m) of the estimated line from the truth wall's middle.
  double offset_tolerance = 0.15;
  // Largest distance (m) between matched endpoints.
  double endpoint_tolerance = 0.30;
  // Largest difference (rad) of matched opportunity directions: 15 degrees.
  double psi_tolerance = 15.0 * 3.14159265358979323846 / 180.0;
  // Opportunities whose directions lie each within psi_tie (rad) of the
  // previous one's are one tie, in the truth and the estimate alike, and
  // are compared ordered by type, as ExtractAos orders exact ties: two
  // opportunities pointing the same way (an unnavigable opposite and an
  // opening along one wall) were ordered by the estimate's rounding.
  // 1 degree; 0 compares the stars as given.
  double psi_tie = 1.0 * 3.14159265358979323846 / 180.0;
  bool IsValid(std::string* why) const;
  bool operator==(const ScoreOptions&) const = default;
};

struct PsmScore {
  bool correct = false;
  std::vector<std::string> reasons;  // why not, one line each
  int truth_walls = 0;               // inside the region
  int estimate_walls = 0;
  int matched_walls = 0;
  std::vector<double> angle_errors;     // rad, per matched wall
  std::vector<double> offset_errors;    // m, per matched wall
  std::vector<double> endpoint_errors;  // m, per matched endpoint not cut by the region
};

struct AosScore {
  bool correct = false;
  std::vector<std::string> reasons;
  int truth_opportunities = 0;
  int estimate_opportunities = 0;
  std::vector<double> psi_errors;  // rad, under the best rotation (when the counts agree)
};

struct FrameScore {
  int frame = 0;
  PsmScore psm;
  AosScore aos;
};

struct SequenceScore {
  std::vector<FrameScore> frames;
  double psm_correct_fraction = 0.0;
  double aos_correct_fraction = 0.0;
  // Over all frames' matched walls, endpoints and opportunities.
  double mean_angle_error = 0.0, max_angle_error = 0.0;
  double mean_offset_error = 0.0, max_offset_error = 0.0;
  double mean_endpoint_error = 0.0, max_endpoint_error = 0.0;
  double mean_psi_error = 0.0, max_psi_error = 0.0;
};

PsmScore ScorePsm(const Psm& estimate, const Psm& truth, const std::vector<Vec2>& region, const ScoreOptions& options = {});

// How many of the truth's walls inside the region some wall of `candidates`
// matches (the same free side, angle and offset tolerances as ScorePsm; one
// candidate may match several): whether an engine's hypothesis set holds the
// truth's walls at all, whichever hypothesis it then picks.
struct Coverage {
  int truth_walls = 0;
  int covered = 0;
  bool complete() const { return covered == truth_walls; }
};
Coverage CoverTruthWalls(const Psm& candidates, const Psm& truth, const std::vector<Vec2>& region, const ScoreOptions& options = {});
AosScore ScoreAos(const Aos& estimate, const Aos& truth, const ScoreOptions& options = {});
// Fills the summary fields from the frames.
SequenceScore Summarize(std::vector<FrameScore> frames);

// score.json: {"schema": "hallway.score/1", "options", "summary", "frames": [...]}.
Json ToJson(const SequenceScore& score, const ScoreOptions& options);

}  // namespace hallway
