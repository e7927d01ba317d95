#pragma once
// AosOptions as JSON: {"field_radius": 4, "robot_width": 0.6, ...}, every
// option, written and read through one field list (engine/core/option_fields.h).

#include "engine/aos/extract_aos.h"
#include "engine/core/json_reader.h"

namespace hallway {

Json ToJson(const AosOptions& options);
// Options left out keep their value in `defaults`; unknown keys, wrong
// types and invalid values are refused with an InputError naming the field.
AosOptions AosOptionsFromJson(const JsonReader& reader, AosOptions defaults = {});

}  // namespace hallway
