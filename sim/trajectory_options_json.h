#pragma once
// TrajectoryOptions as JSON: {"fps", "speed", "turn_rate", "acceleration",
// "turn_radius", "end_clearance", "margin", "max_frames"}, every option,
// through one field list (engine/core/option_fields.h).

#include "engine/core/json_reader.h"
#include "sim/trajectory.h"

namespace hallway {

Json ToJson(const TrajectoryOptions& options);
// Options left out keep their value in `defaults`; unknown keys, wrong
// types and invalid values are refused with an InputError naming the field.
TrajectoryOptions TrajectoryOptionsFromJson(const JsonReader& reader, TrajectoryOptions defaults = {});

}  // namespace hallway
