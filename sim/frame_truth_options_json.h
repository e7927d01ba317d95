#pragma once
// The options of the per-frame truth as JSON, each through one field list:
// VisibilityOptions {"max_range", "bisection_steps"}, KnowledgeOptions
// {"endpoint_snap", "merge_gap", "min_length"}, RegionOptions {"margin",
// "arc_points", "circle_points"} and FrameTruthOptions {"visibility",
// "knowledge", "region", "aos"} (AosOptions: engine/aos/aos_options_json.h).
// Readers keep the value in `defaults` of what a document leaves out and
// refuse unknown keys, wrong types and invalid values, naming the field.

#include "engine/core/json_reader.h"
#include "sim/frame_truth.h"

namespace hallway {

Json ToJson(const VisibilityOptions& options);
VisibilityOptions VisibilityOptionsFromJson(const JsonReader& reader, VisibilityOptions defaults = {});
Json ToJson(const KnowledgeOptions& options);
KnowledgeOptions KnowledgeOptionsFromJson(const JsonReader& reader, KnowledgeOptions defaults = {});
Json ToJson(const RegionOptions& options);
RegionOptions RegionOptionsFromJson(const JsonReader& reader, RegionOptions defaults = {});
Json ToJson(const FrameTruthOptions& options);
FrameTruthOptions FrameTruthOptionsFromJson(const JsonReader& reader, FrameTruthOptions defaults = {});

}  // namespace hallway
