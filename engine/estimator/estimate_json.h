#pragma once
// The per-frame output of the engine, "hallway.estimate/1":
//   {"schema", "frame", "t", "state", "message", "psm": Psm, "aos": Aos,
//    "posterior": {"slots", "alternatives", "hypotheses",
//    "map_probability", "top": [{"flipped_cluster", "log_posterior",
//    "probability", "walls": [ids]}], "hypothesis_set": Psm (every wall
//    some hypothesis near the camera may pick)},
//    "features": {"tracks", "segments", "boundary_candidates", "clusters"}}
// The same input gives the same bytes. Stage times, which do not repeat,
// are apart: TimesToJson, {"tracking", "lines", "boundaries", "filter",
// "aos", "total"} in milliseconds (the run's summary.json holds them per frame).

#include <optional>

#include "engine/core/json_reader.h"
#include "engine/estimator/psm_estimator.h"

namespace hallway {

inline constexpr std::string_view kEstimateSchema = "hallway.estimate/1";

Json ToJson(const Estimate& estimate);
Json TimesToJson(const StageTimes& times);
// Reads the psm and aos back (the rest is informational); validates the PSM.
struct EstimateModels {
  int frame = 0;
  Psm psm;
  Aos aos;
  std::optional<Psm> hypothesis_set;  // when the estimate holds one
};
EstimateModels EstimateModelsFromJson(const JsonReader& reader);
EstimateModels ReadEstimateFile(const std::filesystem::path& file);

}  // namespace hallway
