#include "engine/aos/aos_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kAosFields = [](auto& o, auto&& field) {
  field("field_radius", o.field_radius);
  field("robot_width", o.robot_width);
  field("similar_gateway_angle", o.similar_gateway_angle);
  field("similar_gateway_offset", o.similar_gateway_offset);
  field("exit_scan_step", o.exit_scan_step);
  field("min_exit_arc", o.min_exit_arc);
  field("path_similarity_threshold", o.path_similarity_threshold);
  field("perpendicular_tolerance", o.perpendicular_tolerance);
  field("max_gateway_length", o.max_gateway_length);
  field("corner_tolerance", o.corner_tolerance);
  field("epsilon", o.epsilon);
};

}  // namespace

Json ToJson(const AosOptions& options) { return FieldsToJson(options, kAosFields); }

AosOptions AosOptionsFromJson(const JsonReader& reader, AosOptions defaults) { return ValidFieldsFromJson(reader, defaults, kAosFields); }

}  // namespace hallway
