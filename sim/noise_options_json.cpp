#include "sim/noise_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kNoiseFields = [](auto& o, auto&& field) {
  field("image_sigma", o.image_sigma);
  field("blur_samples", o.blur_samples);
  field("shutter", o.shutter);
  field("odometry_sigma_xy", o.odometry_sigma_xy);
  field("odometry_sigma_theta", o.odometry_sigma_theta);
};

}  // namespace

Json ToJson(const NoiseOptions& options) { return FieldsToJson(options, kNoiseFields); }

NoiseOptions NoiseOptionsFromJson(const JsonReader& reader, NoiseOptions defaults) { return ValidFieldsFromJson(reader, defaults, kNoiseFields); }

}  // namespace hallway
