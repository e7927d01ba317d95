#pragma once
// AosOptions as JSON: {"field_radius": 4, "robot_width": 0.6, ...}, every
// option, written and read through one field list (engine/core/option_fields.h).

#include "engine/aos/extract_aos.h"
#include "engine/core/json_reader.h"

namespace hallway {

// Every field of AosOptions once, by name (engine/core/option_fields.h): the
// list that this file's JSON and the engine's options both walk.
inline constexpr auto kAosOptionFields = [](auto& o, auto&& field) {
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
  field("frontier_min_side", o.frontier_min_side);
  field("edge_on_tolerance", o.edge_on_tolerance);
  field("exit_min_tangent", o.exit_min_tangent);
  field("pocket_inset", o.pocket_inset);
  field("reach_inset", o.reach_inset);
};

Json ToJson(const AosOptions& options);
// Options left out keep their value in `defaults`; unknown keys, wrong
// types and invalid values are refused with an InputError naming the field.
AosOptions AosOptionsFromJson(const JsonReader& reader, AosOptions defaults = {});

}  // namespace hallway
