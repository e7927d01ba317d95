#pragma once
// ScoreOptions as JSON: {"angle_tolerance", "offset_tolerance",
// "endpoint_tolerance", "psi_tolerance", "psi_tie"} (radians and metres), through one
// field list (engine/core/option_fields.h).

#include "engine/core/json_reader.h"
#include "sim/score.h"

namespace hallway {

Json ToJson(const ScoreOptions& options);
// Options left out keep their value in `defaults`; unknown keys, wrong
// types and invalid values are refused with an InputError naming the field.
ScoreOptions ScoreOptionsFromJson(const JsonReader& reader, ScoreOptions defaults = {});

}  // namespace hallway
