#pragma once
// Every option of the engine, stage by stage, in one validated struct. The
// run records it whole (ToJson) beside its estimates.

#include <string>

#include "engine/aos/extract_aos.h"
#include "engine/core/json_reader.h"
#include "engine/hypotheses/boundary_map.h"
#include "engine/hypotheses/hypothesis_filter.h"
#include "engine/hypotheses/psm_builder.h"
#include "engine/hypotheses/track_likelihood.h"
#include "engine/vision/boundary_evidence.h"
#include "engine/vision/line_segments.h"
#include "engine/vision/point_tracker.h"

namespace hallway {

// What the engine makes of a frame before its stages see it.
struct InputOptions {
  // Frames wider than this (pixels) are reduced by area averaging (and
  // the intrinsics with them) before every stage. 482 is half the seed's
  // 965: on the default T sequence at 965 x 400, full-size frames took
  // LSD alone 86-93 ms (three times a frame's budget) and were right on
  // 8.3% of frames; reduced to 482, the whole engine took 32 ms a frame
  // and was right on 20.7% (`hallway bench engine`).
  int max_width = 482;
  bool IsValid(std::string* why) const;
};

struct EngineOptions {
  InputOptions input;              // 0. the frame as the stages see it
  TrackerOptions tracker;          // 1. point tracks
  LineOptions lines;               // 1. line segments
  BoundaryOptions boundary;        // 2. boundary evidence of a frame
  BoundaryMapOptions boundary_map; // 2. evidence merged across frames
  PsmBuilderOptions builder;       // 3. the PSM of a hypothesis
  LikelihoodOptions likelihood;    // 4. track likelihood
  FilterOptions filter;            // 5. the filter
  AosOptions aos;                  // 6. the star at the robot
  bool IsValid(std::string* why) const;
};

// {"tracker": {...}, "lines": {...}, ..., "aos": {...}}: every option.
Json ToJson(const EngineOptions& options);
// Reads a document of that form in which any option may be left out (it
// keeps its value in `defaults`); unknown sections and options, wrong types
// and invalid values are refused with an InputError naming the field.
EngineOptions EngineOptionsFromJson(const JsonReader& reader, EngineOptions defaults = {});

}  // namespace hallway
