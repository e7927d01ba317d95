#pragma once
// The worlds' tolerance options as JSON, each through one field list
// (engine/core/option_fields.h): LayoutOptions (worlds/layout_geometry.h),
// FloorPlanOptions (worlds/floorplan.h) and TruthOptions (worlds/truth.h).
// Readers keep the value in `defaults` of what a document leaves out and
// refuse unknown keys, wrong types and invalid values, naming the field.

#include "engine/core/json_reader.h"
#include "worlds/floorplan.h"
#include "worlds/layout_geometry.h"
#include "worlds/truth.h"

namespace hallway {

Json ToJson(const LayoutOptions& options);
LayoutOptions LayoutOptionsFromJson(const JsonReader& reader, LayoutOptions defaults = {});
Json ToJson(const FloorPlanOptions& options);
FloorPlanOptions FloorPlanOptionsFromJson(const JsonReader& reader, FloorPlanOptions defaults = {});
Json ToJson(const TruthOptions& options);
TruthOptions TruthOptionsFromJson(const JsonReader& reader, TruthOptions defaults = {});

}  // namespace hallway
