#pragma once
// NoiseOptions as JSON: {"image_sigma", "blur_samples", "shutter",
// "odometry_sigma_xy", "odometry_sigma_theta"}, through one field list.

#include "engine/core/json_reader.h"
#include "sim/rig.h"

namespace hallway {

Json ToJson(const NoiseOptions& options);
// Options left out keep their value in `defaults`; unknown keys, wrong
// types and invalid values are refused with an InputError naming the field.
NoiseOptions NoiseOptionsFromJson(const JsonReader& reader, NoiseOptions defaults = {});

}  // namespace hallway
