#include "worlds/world_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kLayoutFields = [](auto& o, auto&& field) {
  field("min_branch_angle", o.min_branch_angle);
  field("collinear_tolerance", o.collinear_tolerance);
  field("min_turn", o.min_turn);
  field("min_corridor_length", o.min_corridor_length);
  field("angle_tolerance", o.angle_tolerance);
  field("length_tolerance", o.length_tolerance);
  field("min_wall_thickness", o.min_wall_thickness);
  field("max_size", o.max_size);
  field("min_width", o.min_width);
  field("max_coordinate", o.max_coordinate);
  field("vertex_snap_tolerance", o.vertex_snap_tolerance);
};

constexpr auto kFloorPlanFields = [](auto& o, auto&& field) {
  field("collinear_tolerance", o.collinear_tolerance);
  field("duplicate_tolerance", o.duplicate_tolerance);
  field("min_ring_area", o.min_ring_area);
};

constexpr auto kTruthFields = [](auto& o, auto&& field) {
  field("collinear_angle", o.collinear_angle);
  field("collinear_offset", o.collinear_offset);
};

}  // namespace

Json ToJson(const LayoutOptions& options) { return FieldsToJson(options, kLayoutFields); }
LayoutOptions LayoutOptionsFromJson(const JsonReader& reader, LayoutOptions defaults) { return ValidFieldsFromJson(reader, defaults, kLayoutFields); }

Json ToJson(const FloorPlanOptions& options) { return FieldsToJson(options, kFloorPlanFields); }
FloorPlanOptions FloorPlanOptionsFromJson(const JsonReader& reader, FloorPlanOptions defaults) {
  return ValidFieldsFromJson(reader, defaults, kFloorPlanFields);
}

Json ToJson(const TruthOptions& options) { return FieldsToJson(options, kTruthFields); }
TruthOptions TruthOptionsFromJson(const JsonReader& reader, TruthOptions defaults) { return ValidFieldsFromJson(reader, defaults, kTruthFields); }

}  // namespace hallway
